"""The static equilibrium of a vehicle under gravity, from the model data.

Coordinates are measured from the static equilibrium, so a model's strut
forces and tyre loads there are preloads: F0 per strut (compression +) and
N0 per tyre.  They are the unknowns of the static equations

    dV/dq_i = sum_t N0_t dx_wt/dq_i   at q = 0,
    V = g (sum_bodies m x_heave + sum_wheels m x_w) - sum_struts F0 delta,

(delta: the strut deflection, extension +; x_wt: the coordinate of tyre t's
wheel), solved exactly.  A support that does not fix them (statically
indeterminate) is refused.  Only the deflections' first derivatives at q = 0
enter, so the linear kinematics (``energies.elements``) and the exact ones of
a nonlinear companion (``nonlinear``) give the same preloads; the tests check
that symbolically.

For a linear model this is what the runtime needs of its statics
(``static_equilibrium``): each tyre's static load, each strut's static load,
and each strut's static compression under it, F0 / k (the sag).  Gravity is
the model's (``Model.gravity``), substituted by its value when code is
generated.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from ..model import MODELS
from ..model.spec import Model
from .energies import elements


def preload_symbol(kind: str, name: str) -> sp.Symbol:
    return sp.Symbol(f"F0_{kind}_{name}", real=True)


def gravity_potential(model: Model) -> sp.Expr:
    """g times the height of every body's and wheel's mass (coordinates up)."""
    if model.gravity is None:
        raise ValueError(f"model {model.name}: no gravity in the model data")
    g = model.gravity
    V = sp.Integer(0)
    for b in model.bodies:
        V += b.mass * g * model.coordinate(b.heave).symbol
    for w in model.wheels:
        V += w.mass * g * model.coordinate(w.coordinate).symbol
    return V


def static_preloads(model: Model, deflections: dict) -> tuple:
    """The strut preloads F0 and tyre loads N0 that make q = 0 the static
    equilibrium, for the strut deflections ``deflections`` (strut name ->
    expression in q): ({strut: F0}, {tyre: N0}), exact."""
    q = model.q
    g = model.gravity
    F0 = {s.name: preload_symbol("strut", s.name) for s in model.struts}
    N0 = {t.name: preload_symbol("tyre", t.name) for t in model.tyres}
    V = gravity_potential(model) + sum(-F0[s.name] * deflections[s.name] for s in model.struts)
    at_zero = {qi: 0 for qi in q}
    eqs = []
    for qi in q:
        Q = sum(N0[t.name] * sp.diff(model.coordinate(model.wheel(t.wheel).coordinate).symbol, qi)
                for t in model.tyres)
        eqs.append(sp.expand(sp.diff(V, qi).subs(at_zero) - Q))
    unknowns = list(F0.values()) + list(N0.values())
    sol = sp.solve(eqs, unknowns, dict=True)
    if len(sol) != 1 or set(sol[0]) != set(unknowns):
        raise ValueError(f"model {model.name}: the static preloads are not determined by the equilibrium "
                         f"(statically indeterminate support?): {sol}")
    sol = {k: sp.factor(v) for k, v in sol[0].items()}
    if g not in set().union(*(v.free_symbols for v in sol.values())):
        raise ValueError(f"model {model.name}: preloads without gravity")
    return {n: sol[s] for n, s in F0.items()}, {n: sol[s] for n, s in N0.items()}


def linear_deflections(model: Model) -> dict:
    """Each strut's deflection (extension +), linear in q, from the element form."""
    q = model.q
    return {e.name: sum(gi * qi for gi, qi in zip(e.g, q)) for e in elements(model) if e.kind == "strut"}


@dataclass(frozen=True)
class Static:
    """The static equilibrium of a linear model, in the model's order of
    struts and tyres; expressions over the parameters and the symbol g."""

    model: Model
    strut_force: tuple  # static strut loads, compression + [N]
    tyre_force: tuple  # static tyre loads [N]
    sag: tuple  # static compression of each strut's spring, F0 / k [m]

    def numeric(self, expr) -> sp.Expr:
        """An expression with gravity's value substituted (what code is generated from)."""
        return sp.sympify(expr).xreplace({self.model.gravity: self.model.gravity_value})


def equilibrium(model: Model) -> Static:
    F0, N0 = static_preloads(model, linear_deflections(model))
    return Static(model, tuple(F0[s.name] for s in model.struts), tuple(N0[t.name] for t in model.tyres),
                  tuple(sp.factor(F0[s.name] / s.stiffness) for s in model.struts))


@lru_cache(maxsize=None)
def static_equilibrium(name: str) -> Static:
    """The static equilibrium of the linear model ``name`` (``derive.model.MODELS``)."""
    return equilibrium(MODELS[name])
