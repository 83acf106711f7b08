"""The inverse of the paper's 2-DOF renaming (``derive.model.twst2.RENAMING``):
each 6-DOF parameter that a 2-DOF parameter stands for, as a function of that
2-DOF parameter and the other 6-DOF parameters, solved with SymPy.

RENAMING gives every 2-DOF parameter as an expression of the 6-DOF ones
(m1_corner = m1 L1 / (2 (L1 + L2)): the body's static share over one rear
strut).  Its inverse maps a corner back to the vehicle (Table 1's corner
masses to body masses, for the 6-DOF stability study).  In the inverse
expressions a 2-DOF parameter is written with the prefix ``PREFIX``
(``twst2_m1``), so that it cannot be taken for the 6-DOF symbol of the same
name.  The unknown of each entry is the one 6-DOF parameter of its
expression with the 2-DOF parameter's unit.
"""
from __future__ import annotations

import sympy as sp

from ..model import twst2, twst6

PREFIX = "twst2_"


def inverse_renaming() -> list:
    """[(6-DOF parameter, expression over PREFIX + 2-DOF parameters and 6-DOF
    parameters)], in the order of RENAMING."""
    six = {p.symbol.name: p for p in twst6.PARAMETERS}
    two = {p.symbol.name: p for p in twst2.PARAMETERS}
    out = []
    for name, expr, _ in twst2.RENAMING:
        if name not in two:
            continue  # a coordinate or road input
        e = sp.sympify(expr, locals={n: p.symbol for n, p in six.items()})
        unknowns = [s for s in e.free_symbols if six[s.name].unit == two[name].unit]
        if len(unknowns) != 1:
            raise ValueError(f"renaming of {name}: cannot tell which of {sorted(map(str, e.free_symbols))} it stands for")
        corner = sp.Symbol(PREFIX + name, positive=True)
        sol = sp.solve(sp.Eq(corner, e), unknowns[0], dict=True)
        if len(sol) != 1:
            raise ValueError(f"renaming of {name}: {len(sol)} solutions for {unknowns[0]}")
        out.append((unknowns[0].name, sp.factor(sol[0][unknowns[0]])))
    return out
