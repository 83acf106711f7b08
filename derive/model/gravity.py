"""The field every vehicle model stands in: gravity, as data, written once.

The linear models measure their coordinates from the static equilibrium, so
gravity leaves their equations of motion; it still sets their static loads
(``derive.derivation.statics``: tyre loads, strut loads, sags).  The
nonlinear companions carry it in their equations.  Both take it from the
model data (``Model.gravity``), which takes it from here.
"""
import sympy as sp

g = sp.Symbol("g", positive=True)
# ISO 80000-3 standard acceleration of gravity, exactly 9.80665 m/s^2
STANDARD_GRAVITY = sp.Rational(980665, 100000)
