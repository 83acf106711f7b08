"""Kinetic energy T, potential energy V and Rayleigh dissipation D of a model.

Each strut and tyre contributes through its *deflection*, a linear function of
the coordinates (and road inputs) obtained from the kinematics.  Coordinates
are measured from static equilibrium, so gravity does not appear.
"""
from dataclasses import dataclass

import sympy as sp

from ..model.spec import Model
from .kinematics import body_angular_velocity, vertical_displacement


def rate_symbol(name: str) -> sp.Symbol:
    return sp.Symbol(name + "_d", real=True)


def accel_symbol(name: str) -> sp.Symbol:
    return sp.Symbol(name + "_dd", real=True)


@dataclass(frozen=True)
class Element:
    """One spring-damper (strut or tyre) reduced to what the energies need:
    deflection = g . q - r . y, with impedance k + j*omega*c."""

    name: str
    kind: str  # "strut" | "tyre"
    stiffness: sp.Expr
    damping: sp.Expr
    g: tuple  # coefficient of each coordinate in the deflection
    r: tuple  # coefficient of each road input in the deflection (subtracted)


def elements(model: Model) -> list:
    """The model's struts and tyres with their linearized deflections."""
    q = model.q
    out = []
    for s in model.struts:
        top = vertical_displacement(model, s.top)
        wheel = model.coordinate(model.wheel(s.wheel).coordinate).symbol
        delta = sp.expand(top - wheel)
        out.append(Element(s.name, "strut", s.stiffness, s.damping,
                           tuple(delta.coeff(qi) for qi in q), tuple(0 for _ in model.y)))
        assert sp.expand(delta - sum(gi * qi for gi, qi in zip(out[-1].g, q))) == 0
    for t in model.tyres:
        wheel = model.coordinate(model.wheel(t.wheel).coordinate).symbol
        out.append(Element(t.name, "tyre", t.stiffness, t.damping,
                           tuple(sp.Integer(1) if qi == wheel else sp.Integer(0) for qi in q),
                           tuple(sp.Integer(1) if yi.name == t.road_input else sp.Integer(0) for yi in model.y)))
    return out


def deflection(e: Element, q, y) -> sp.Expr:
    return sum(gi * qi for gi, qi in zip(e.g, q)) - sum(ri * yi for ri, yi in zip(e.r, y))


@dataclass(frozen=True)
class Energies:
    T: sp.Expr
    V: sp.Expr
    D: sp.Expr


def energies(model: Model) -> Energies:
    q, y = model.q, model.y
    qd = {c.name: rate_symbol(c.name) for c in model.coordinates}
    yd = [rate_symbol(r.name) for r in model.road_inputs]
    T = sp.Integer(0)
    for body in model.bodies:
        T += body.mass * qd[body.heave] ** 2 / 2
        w = body_angular_velocity(model, body.name, qd)
        # principal inertia tensor about the CG along the rotation axes
        inertia = sp.zeros(3, 3)
        for rot in body.rotations:
            a = sp.Matrix(rot.axis)
            inertia += rot.inertia * (a * a.T)
        T += (w.T * inertia * w)[0, 0] / 2
    for wheel in model.wheels:
        T += wheel.mass * qd[wheel.coordinate] ** 2 / 2
    V = sp.Integer(0)
    D = sp.Integer(0)
    qd_list = [qd[c.name] for c in model.coordinates]
    for e in elements(model):
        V += e.stiffness * deflection(e, q, y) ** 2 / 2
        D += e.damping * deflection(e, qd_list, yd) ** 2 / 2
    return Energies(sp.expand(T), sp.expand(V), sp.expand(D))
