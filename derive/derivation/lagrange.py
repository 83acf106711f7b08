"""Lagrange's equations  d/dt dL/dq' - dL/dq + dD/dq' = 0  for a model, and the
matrices of the linear system  M q'' + C q' + K q = B y + Bd y'.

The equations are formed with the coordinates as functions of time, exactly as
the formula reads; M, C, K, B are then read off as Jacobians of the equations.
``hessian_matrices`` gives the same matrices the other way (Hessians of T, D,
V), and the tests check that both routes agree.
"""
from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from ..model import MODELS
from ..model.spec import Model
from .energies import Energies, accel_symbol, energies, rate_symbol

t = sp.Symbol("t", real=True)


@dataclass(frozen=True)
class Derived:
    model: Model
    energies: Energies
    equations: tuple  # one expression per coordinate, "= 0"
    M: sp.Matrix
    C: sp.Matrix
    K: sp.Matrix
    B: sp.Matrix
    Bd: sp.Matrix

    @property
    def q(self):
        return self.model.q

    @property
    def qd(self):
        return [rate_symbol(c.name) for c in self.model.coordinates]

    @property
    def qdd(self):
        return [accel_symbol(c.name) for c in self.model.coordinates]


def _time_functions(model: Model):
    names = [c.name for c in model.coordinates] + [r.name for r in model.road_inputs]
    funcs = {n: sp.Function(n, real=True)(t) for n in names}
    to_time = {}
    for n, f in funcs.items():
        to_time[sp.Symbol(n, real=True)] = f
        to_time[rate_symbol(n)] = sp.diff(f, t)
    from_time = {}
    for n, f in funcs.items():
        from_time[sp.diff(f, t, 2)] = accel_symbol(n)
        from_time[sp.diff(f, t)] = rate_symbol(n)
        from_time[f] = sp.Symbol(n, real=True)
    return funcs, to_time, from_time


def _from_time(expr, from_time):
    # highest derivatives first so that x(t) inside x''(t) is not replaced early
    for k in sorted(from_time, key=lambda e: -sp.count_ops(e)):
        expr = expr.subs(k, from_time[k])
    return expr


def lagrange_equations(model: Model, en: Energies) -> list:
    funcs, to_time, from_time = _time_functions(model)
    L = (en.T - en.V).subs(to_time)
    D = en.D.subs(to_time)
    eqs = []
    for c in model.coordinates:
        qf = funcs[c.name]
        qfd = sp.diff(qf, t)
        eq = sp.diff(sp.diff(L, qfd), t) - sp.diff(L, qf) + sp.diff(D, qfd)
        eqs.append(sp.expand(_from_time(eq, from_time)))
    return eqs


@lru_cache(maxsize=None)
def derive(model_name: str) -> Derived:
    model = MODELS[model_name]
    en = energies(model)
    eqs = lagrange_equations(model, en)
    E = sp.Matrix(eqs)
    qdd = [accel_symbol(c.name) for c in model.coordinates]
    qd = [rate_symbol(c.name) for c in model.coordinates]
    y = model.y
    yd = [rate_symbol(r.name) for r in model.road_inputs]
    M, C, K = E.jacobian(qdd), E.jacobian(qd), E.jacobian(model.q)
    B, Bd = -E.jacobian(y), -E.jacobian(yd)
    rest = sp.expand(E - M * sp.Matrix(qdd) - C * sp.Matrix(qd) - K * sp.Matrix(model.q)
                     + B * sp.Matrix(y) + Bd * sp.Matrix(yd))
    if rest != sp.zeros(*rest.shape):
        raise ValueError(f"model {model_name}: equations are not linear in q, q', q'', y")
    return Derived(model, en, tuple(eqs), M, C, K, B, Bd)


def hessian_matrices(d: Derived):
    """M, C, K as Hessians of T, D, V: the second route to the same matrices."""
    M = sp.hessian(d.energies.T, d.qd)
    C = sp.hessian(d.energies.D, d.qd)
    K = sp.hessian(d.energies.V, d.q)
    return M, C, K
