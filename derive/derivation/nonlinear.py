"""Lagrange's equations of a nonlinear companion model (``derive.model.spec.NonlinearModel``).

Coordinates are measured from the static equilibrium under gravity, as in the
linear model, but nothing is expanded about it:

* each strut top moves with the EXACT body rotation
  (``kinematics.exact_vertical_displacement``), and the strut deflection
  delta = top - wheel (extension +) is a nonlinear function of q;
* the strut force is vertical, between the strut top and the wheel, with a
  preload F0 (compression +):  F = F0 - k delta - c delta';
* every tyre is preloaded by its static load N0:  N = max(0, N0 + k_t (y - x_w))
  -- a tyre can push, never pull.  It enters as a generalized force on the
  wheel coordinate (it has no potential, being one-sided);
* the preloads are the unknowns of the static equations dV/dq = Q at q = 0,
  solved symbolically (``statics.static_preloads``, shared with the linear
  model's statics): q = 0 is the static equilibrium by construction;
* V = g (m1 x1 + sum m_w x_w) + sum_struts (-F0 delta + k delta^2 / 2),
  D = sum_struts c delta'^2 / 2 with delta' = (d delta / dq) q',
  T with the exact angular velocity of the body (``exact_angular_velocity``)
  and its inertia about the model's rotation axes.

The equations are formed by the same Lagrange machinery as the linear model
(``lagrange.lagrange_equations``), with each tyre's generalized force added:
    d/dt dL/dq' - dL/dq + dD/dq' = Q_tyres.
They are linear in q'': M(q) q'' = F(q, q', y, contact), where ``contact``
holds one flag per tyre (1: on the road, force N0 + k_t (y - x_w); 0: in the
air, no force).  A simulation keeps the flags fixed between contact changes
and locates each change as a root of the tyre's compression.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from ..model import NONLINEAR
from ..model.spec import NonlinearModel
from .energies import Energies, accel_symbol, rate_symbol
from .kinematics import exact_angular_velocity, exact_vertical_displacement
from .lagrange import lagrange_equations
from .statics import gravity_potential, static_preloads


def contact_symbol(tyre: str) -> sp.Symbol:
    return sp.Symbol(f"contact_{tyre}", real=True)


@dataclass(frozen=True)
class Strut:
    name: str
    stiffness: sp.Expr
    damping: sp.Expr
    deflection: sp.Expr  # exact, extension +
    rate: sp.Expr  # d deflection / dt
    preload: sp.Expr  # static compression force, solved
    force: sp.Expr  # total force, compression +: F0 - k delta - c delta'


@dataclass(frozen=True)
class TyreForce:
    name: str
    wheel_coordinate: str
    road_input: str
    stiffness: sp.Expr
    static_load: sp.Expr  # N0, solved
    compression: sp.Expr  # N0/k_t + y - x_w [m]: positive on the road
    contact_force: sp.Expr  # N0 + k_t (y - x_w), the force while in contact (may be negative past lift-off)
    normal_force: sp.Expr  # max(0, contact_force)


@dataclass(frozen=True)
class NonlinearDerived:
    model: NonlinearModel
    energies: Energies
    equations: tuple  # E(q, q', q'', y, contact) = 0, one per coordinate, tyre forces included
    M: sp.Matrix  # configuration-dependent mass matrix
    forcing: sp.Matrix  # F with M q'' = F
    accelerations: tuple  # q'' = M^-1 F
    struts: tuple  # Strut
    tyres: tuple  # TyreForce
    g_value: sp.Expr

    @property
    def q(self):
        return self.model.base.q

    @property
    def qd(self):
        return [rate_symbol(c.name) for c in self.model.coordinates]

    @property
    def qdd(self):
        return [accel_symbol(c.name) for c in self.model.coordinates]

    @property
    def y(self):
        return self.model.base.y

    @property
    def x(self):
        """The first-order state (q, q')."""
        return list(self.q) + list(self.qd)

    @property
    def contact(self):
        return [contact_symbol(t.name) for t in self.tyres]

    @property
    def rhs(self) -> list:
        """x' = f(x, y, contact): (q', M^-1 F)."""
        return list(self.qd) + list(self.accelerations)

    def numeric(self, expr):
        """An expression with gravity's value substituted (what code is generated from)."""
        return sp.sympify(expr).xreplace({self.model.gravity: self.g_value})


def _rates(expr, q, qd) -> sp.Expr:
    return sum(sp.diff(expr, qi) * vi for qi, vi in zip(q, qd))


def _kinetic(model: NonlinearModel, qd: dict) -> sp.Expr:
    base = model.base
    T = sp.Integer(0)
    for body in base.bodies:
        T += body.mass * qd[body.heave] ** 2 / 2
        if body.rotations:
            w = exact_angular_velocity(base, body.name, qd)
            inertia = sp.zeros(3, 3)
            for rot in body.rotations:  # body axes: at equilibrium the model's rotation axes
                a = sp.Matrix(rot.axis)
                inertia += rot.inertia * (a * a.T)
            T += (w.T * inertia * w)[0, 0] / 2
    for wheel in base.wheels:
        T += wheel.mass * qd[wheel.coordinate] ** 2 / 2
    return T


@lru_cache(maxsize=None)
def derive_nonlinear(name: str) -> NonlinearDerived:
    model = NONLINEAR[name]
    base = model.base
    q = base.q
    qd_map = {c.name: rate_symbol(c.name) for c in base.coordinates}
    qd = [qd_map[c.name] for c in base.coordinates]

    deflections = {}
    for s in base.struts:
        top = exact_vertical_displacement(base, s.top)
        deflections[s.name] = top - base.coordinate(base.wheel(s.wheel).coordinate).symbol
    F0, N0 = static_preloads(base, deflections)

    V = gravity_potential(base)
    D = sp.Integer(0)
    struts = []
    for s in base.struts:
        delta = deflections[s.name]
        rate = _rates(delta, q, qd)
        V += -F0[s.name] * delta + s.stiffness * delta ** 2 / 2
        D += s.damping * rate ** 2 / 2
        struts.append(Strut(s.name, s.stiffness, s.damping, delta, rate, F0[s.name],
                            F0[s.name] - s.stiffness * delta - s.damping * rate))
    T = _kinetic(model, qd_map)
    en = Energies(T, V, D)

    tyres = []
    Q = [sp.Integer(0)] * len(q)
    for t in base.tyres:
        if t.damping != 0:
            raise NotImplementedError(f"model {name}: tyre damping")
        wc = base.coordinate(base.wheel(t.wheel).coordinate).symbol
        y = next(r.symbol for r in base.road_inputs if r.name == t.road_input)
        contact_force = N0[t.name] + t.stiffness * (y - wc)
        tyres.append(TyreForce(t.name, wc.name, t.road_input, t.stiffness, N0[t.name],
                               N0[t.name] / t.stiffness + y - wc, contact_force, sp.Max(0, contact_force)))
        Q = [Qi + contact_symbol(t.name) * contact_force * sp.diff(wc, qi) for Qi, qi in zip(Q, q)]

    eqs = [sp.expand(e - Qi) for e, Qi in zip(lagrange_equations(base, en), Q)]
    E = sp.Matrix(eqs)
    qdd = [accel_symbol(c.name) for c in base.coordinates]
    M = E.jacobian(qdd)
    if any(qi in set().union(*(x.free_symbols for x in M)) for qi in qdd):
        raise ValueError(f"model {name}: equations not linear in the accelerations")
    forcing = (-(E - M * sp.Matrix(qdd))).applyfunc(sp.expand)
    if any(a in forcing.free_symbols for a in qdd):
        raise ValueError(f"model {name}: forcing depends on the accelerations")
    M = M.applyfunc(sp.factor)
    if M.is_diagonal():
        acc = tuple(forcing[i] / M[i, i] for i in range(len(q)))
    else:  # a coupled mass matrix: solved symbolically once (small models only)
        acc = tuple(M.LUsolve(forcing))
    return NonlinearDerived(model, en, tuple(eqs), M, forcing, acc, tuple(struts), tuple(tyres),
                            model.gravity_value)


def linearized(d: NonlinearDerived):
    """M, C, K, B of the equations linearized about q = q' = q'' = 0, y = 0,
    every tyre on the road (what eqs. (1)-(6) must equal)."""
    at = {s: 0 for s in list(d.q) + list(d.qd) + list(d.qdd) + list(d.y)}
    at.update({c: 1 for c in d.contact})
    E = sp.Matrix(d.equations)
    jac = lambda v: E.jacobian(v).xreplace(at).applyfunc(sp.simplify)  # noqa: E731
    return jac(d.qdd), jac(d.qd), jac(d.q), -jac(d.y), E.xreplace(at).applyfunc(sp.simplify)
