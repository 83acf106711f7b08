"""Build-time symbolic pipeline of twst: model data -> energies -> Lagrange's
equations -> verification against the paper -> generated C and CasADi code.

This package imports SymPy; the installed runtime ``twst`` never does.
"""
