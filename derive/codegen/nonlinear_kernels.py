"""The kernels generated for each nonlinear model (``derive.model.NONLINEAR``),
in the same straight-line-program form as the linear kernels
(``derive.codegen.kernels``), so that the C and CasADi back ends print them
alike.  State-dependent kernels take input arrays (``Input``) besides p:

    rhs          x, y, contact -> xdot      x' = f(x, y, contact), x = (q, q')
    rhs_jac      x, y, contact -> J         J = df/dx, exact (SymPy), row-major
    compression  x, y          -> g         each tyre's compression: the event functions
    outputs      x, y          -> out       every output of ``derivation.nonlinear_outputs``
    static       (p only)      -> x0, strut_force, tyre_force      the static equilibrium
    geometry     (p only)      -> contact   contact points of the tyres (CG height models)
    tip_over     (p only)      -> lateral_accel_g, tilt_angle, roll_angle, compliant_accel_g, roll_stiffness
    tip_margin   x, y          -> margin    per tip axis, the rollover angle atan(d/h) less the body's roll
                                            about the axis: positive while the CG is inside the axis; its
                                            zero is the vehicle rolling over (the terminal event of a
                                            simulation, past which the model does not hold)

Common subexpressions are found by SymPy's ``cse`` over each kernel's
outputs together; gravity is substituted by its value from the model data.
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ..derivation.kinematics import body_rotation
from ..derivation.nonlinear import NonlinearDerived, derive_nonlinear
from ..derivation.nonlinear_outputs import outputs as nl_outputs
from ..derivation import tipover
from .kernels import Array, Input, Kernel
from .program import cse_program


def _kernel(model, name, arrays, doc, inputs=()):
    """arrays: (name, shape, dims, flat values, doc)."""
    flat = [sp.sympify(v) for a in arrays for v in a[3]]
    P, out = cse_program(flat)
    built, k = [], 0
    for a_name, shape, dims, values, a_doc in arrays:
        n = len(values)
        built.append(Array(a_name, tuple(shape), tuple(out[k:k + n]), a_doc, tuple(dims)))
        k += n
    return Kernel(model, name, False, tuple(built), P.used(out), doc, tuple(inputs))


def inputs(d: NonlinearDerived, with_contact: bool) -> tuple:
    ins = [Input("x", tuple(d.x), "NX", "state (q, q'): coordinates, then their rates"),
           Input("y", tuple(d.y), "NY", "road height under each tyre [m]")]
    if with_contact:
        ins.append(Input("contact", tuple(d.contact), "NT", "1 for a tyre on the road, 0 in the air; NULL: from the "
                         "sign of each tyre's compression", optional=True))
    return tuple(ins)


def _rhs(d: NonlinearDerived):
    f = [d.numeric(e) for e in d.rhs]
    n = len(f)
    return _kernel(d.model.name, "rhs", [("xdot", (n,), ("NX",), f, "x' = f(x, y, contact)")],
                   "First-order right-hand side x' = f(x, y, contact) of the nonlinear model, x = (q, q').",
                   inputs(d, True))


def _rhs_jac(d: NonlinearDerived):
    f = sp.Matrix([d.numeric(e) for e in d.rhs])
    J = f.jacobian(d.x)
    n = len(d.x)
    return _kernel(d.model.name, "rhs_jac", [("J", (n, n), ("NX", "NX"), list(J), "J[i][j] = d xdot_i / d x_j")],
                   "Exact Jacobian df/dx of the right-hand side (contact flags held).", inputs(d, True))


def _compression(d: NonlinearDerived):
    g = [d.numeric(t.compression) for t in d.tyres]
    return _kernel(d.model.name, "compression", [("g", (len(g),), ("NT",), g, "compression of each tyre [m]: "
                                                  "positive on the road; its zeros are the contact changes")],
                   "Each tyre's compression, the event function of a simulation.", inputs(d, False))


def _outputs(d: NonlinearDerived):
    outs = nl_outputs(d)
    vals = [d.numeric(o.expr) for o in outs]
    return _kernel(d.model.name, "outputs", [("out", (len(vals),), ("NOUT",), vals, "outputs, in the order of the "
                                              f"{d.model.name.upper()}_OUT_* macros")],
                   "Every output at a state and road height.", inputs(d, False))


def _static(d: NonlinearDerived):
    n = len(d.x)
    return _kernel(d.model.name, "static", [
        ("x0", (n,), ("NX",), [sp.Integer(0)] * n, "the static equilibrium state (q = 0, q' = 0 by construction)"),
        ("strut_force", (len(d.struts),), ("NS",), [d.numeric(s.preload) for s in d.struts],
         "static strut forces, compression + [N]"),
        ("tyre_force", (len(d.tyres),), ("NT",), [d.numeric(t.static_load) for t in d.tyres],
         "static tyre loads [N]"),
    ], "The static equilibrium under gravity: state, strut preloads and tyre loads.")


def _geometry(d: NonlinearDerived):
    pts = tipover.contact_points(d.model)
    vals = [v for t in d.tyres for v in pts[t.name]]
    return _kernel(d.model.name, "geometry", [
        ("contact", (len(d.tyres), 3), ("NT", "3"), vals,
         "contact point of each tyre at equilibrium, (forward, left, up) from the CG [m]")],
        "Where each tyre touches the ground, relative to the CG at static equilibrium.")


def _tip_over(d: NonlinearDerived):
    th = tipover.thresholds(d.model)
    n = len(th)
    return _kernel(d.model.name, "tip_over", [
        ("lateral_accel_g", (n,), ("NA",), [d.numeric(t.lateral_accel_g) for t in th],
         "rigid static tip-over threshold a_y/g about each tip axis"),
        ("tilt_angle", (n,), ("NA",), [d.numeric(t.tilt_angle) for t in th], "tilt-table angle atan(a_y/g) [rad]"),
        ("roll_angle", (n,), ("NA",), [d.numeric(t.roll_angle) for t in th],
         "roll about the tip axis at which the CG passes over it, atan(d/h) [rad]"),
        ("compliant_accel_g", (n,), ("NA",), [d.numeric(sp.Max(0, t.compliant_lateral_accel_g)) for t in th],
         "threshold with suspension roll compliance, (a_y/g)(1 - m1 g h / K_phi), 0 if the body is unstable in roll"),
        ("roll_stiffness", (n,), ("NA",), [d.numeric(t.roll_stiffness) for t in th],
         "roll stiffness K_phi of the struts in series with the tyres [N m/rad]"),
    ], "Static tip-over thresholds of the rigid vehicle about each tip axis (and with roll compliance).")


def _tip_margin(d: NonlinearDerived):
    m = d.model
    body = m.base.bodies[0]
    R = body_rotation(m.base, body.name)
    th = tipover.thresholds(m)  # in the order of m.tip_axes
    margin = [d.numeric(t.roll_angle - tipover.tip_roll(m, ax, R)) for t, ax in zip(th, m.tip_axes)]
    return _kernel(m.name, "tip_margin", [
        ("margin", (len(margin),), ("NA",), margin, "rollover angle atan(d/h) less the body's roll about each tip "
         "axis (exact attitude) [rad]: positive while the CG is inside the axis, zero when it is over it")],
        "Rollover margin about each tip axis: the terminal event function of a simulation.", inputs(d, False))


@lru_cache(maxsize=None)
def kernels(model_name: str) -> tuple:
    d = derive_nonlinear(model_name)
    ks = [_rhs(d), _rhs_jac(d), _compression(d), _outputs(d), _static(d)]
    if d.model.cg_height is not None:
        ks.append(_geometry(d))
    if d.model.tip_axes:
        ks += [_tip_over(d), _tip_margin(d)]
    return tuple(ks)
