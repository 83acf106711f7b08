"""The outputs of a nonlinear model, each a function of the state x = (q, q')
and the road heights y (never of the contact flags: a tyre's force here is the
physical one, max(0, ...)):

* every coordinate, named by the model data (``output_names``: heave, roll,
  pitch, wheel_front, ...);
* ``defl_<strut>``: suspension deflection, strut top minus wheel from static
  equilibrium, exact (extension +) [m];
* ``tyre_force_<tyre>``: total tyre normal force, static + dynamic, never
  negative [N];
* ``compression_<tyre>``: tyre compression N0/k_t + y - x_w [m]: positive on
  the road, negative in the air; its zeros are the contact changes (the event
  function of a simulation);
* ``contact_<tyre>``: 1 on the road (compression > 0), else 0;

and, for a model with a CG height and tip axes (the delta layout):

* ``ltr``: rear-axle load transfer ratio (F_left - F_right)/(F_left + F_right)
  of the two tyres the tip axes lift (0 when both are in the air);
* ``lift_accel_<tyre>``: the quasi-static lateral acceleration, per g, that
  would lift that tyre from the instantaneous state (``tipover.lift_accel``);
* ``tip_roll_<tyre>``: the roll of the body about the tip axis that lifts that
  tyre, from the exact attitude (``tipover.tip_roll``) [rad]; past the
  threshold atan(d/h) the CG has passed over the axis.

A suffix names the strut or tyre; a model with a single tyre (the 2-DOF
corner) drops it: ``tyre_force``, ``compression``, ``contact``, ``defl``.
Each output also has its kind (``outputs.OUTPUT_KINDS``: coordinate,
deflection, tyre_force, compression, contact, ltr, lift_accel, tip_roll) and
the element it belongs to, by which programs find it.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .kinematics import body_rotation
from .nonlinear import NonlinearDerived
from . import tipover


@dataclass(frozen=True)
class NonlinearOutput:
    name: str
    description: str
    unit: str
    expr: sp.Expr  # over q, q', y and the parameters (gravity as the symbol g)
    kind: str = ""  # a key of outputs.OUTPUT_KINDS
    element: str = ""  # the coordinate, strut or tyre it belongs to


def _suffix(name: str, many: bool) -> str:
    return f"_{name}" if many else ""


def outputs(d: NonlinearDerived) -> list:
    m = d.model
    base = m.base
    out = [NonlinearOutput(m.output_name(c.name), c.description, c.unit, c.symbol, "coordinate", c.name)
           for c in base.coordinates]
    many_s, many_t = len(d.struts) > 1, len(d.tyres) > 1
    for s in d.struts:
        out.append(NonlinearOutput("defl" + _suffix(s.name, many_s), f"suspension deflection, {s.name} "
                                   "(strut top minus wheel from equilibrium, exact; extension +)", "m", s.deflection,
                                   "deflection", s.name))
    for t in d.tyres:
        out.append(NonlinearOutput("tyre_force" + _suffix(t.name, many_t), f"total tyre normal force, {t.name} "
                                   "(static + dynamic; never negative)", "N", t.normal_force, "tyre_force", t.name))
    for t in d.tyres:
        out.append(NonlinearOutput("compression" + _suffix(t.name, many_t), f"tyre compression, {t.name} "
                                   "(positive on the road, negative in the air)", "m", t.compression, "compression",
                                   t.name))
    for t in d.tyres:
        out.append(NonlinearOutput("contact" + _suffix(t.name, many_t), f"1 when the {t.name} tyre is on the road, "
                                   "else 0", "1", sp.Piecewise((1, t.compression > 0), (0, True)), "contact", t.name))
    if m.tip_axes:
        out += _stability_outputs(d)
    return out


def _stability_outputs(d: NonlinearDerived) -> list:
    m = d.model
    base = m.base
    tyres = {t.name: t for t in d.tyres}
    body = base.bodies[0]
    heave = base.coordinate(body.heave).symbol
    R = body_rotation(base, body.name)
    out = []
    lifted = sorted(m.tip_axes, key=lambda ax: -tipover.axis_geometry(m, ax).side)  # left first
    if len(lifted) == 2:
        left, right = (tyres[ax.lifts].normal_force for ax in lifted)
        total = left + right
        out.append(NonlinearOutput("ltr", f"load transfer ratio (F_{lifted[0].lifts} - F_{lifted[1].lifts}) / "
                                   f"(F_{lifted[0].lifts} + F_{lifted[1].lifts}); 0 when both are in the air", "1",
                                   sp.Piecewise((0, total <= 0), ((left - right) / total, True)), "ltr"))
    for ax in m.tip_axes:
        t = tyres[ax.lifts]
        wheel = base.wheel(next(tt.wheel for tt in base.tyres if tt.name == t.name))
        out.append(NonlinearOutput(f"lift_accel_{ax.lifts}", f"lateral acceleration that would lift the {ax.lifts} "
                                   "tyre, quasi-static, from this state (per g; 0: it is lifted)", "g",
                                   tipover.lift_accel(m, ax, heave, t.normal_force, wheel.mass), "lift_accel",
                                   ax.lifts))
    for ax in m.tip_axes:
        out.append(NonlinearOutput(f"tip_roll_{ax.lifts}", f"roll of the body about the tip axis "
                                   f"{ax.through[0]}-{ax.through[1]} (lifting {ax.lifts}), exact attitude", "rad",
                                   tipover.tip_roll(m, ax, R), "tip_roll", ax.lifts))
    return out
