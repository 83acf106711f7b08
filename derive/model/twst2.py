"""The paper's 2-degree-of-freedom rear-corner model (section 2.2, Fig. 5, eqs. (7)-(9)), as data.

The paper reduces the 6-DOF model to one rear corner by neglecting roll and
pitch, and *renames* its symbols on the way.  ``RENAMING`` records that
mapping; the 2-DOF model uses the paper's 2-DOF names throughout.
"""
import sympy as sp

from .gravity import STANDARD_GRAVITY, g
from .spec import (BodyPoint, Coordinate, Model, Parameter, RigidBody, RoadInput,
                   SpringDamper, Tyre, Wheel)

m1, m2 = sp.symbols("m1 m2", positive=True)
k1, k2, c = sp.symbols("k1 k2 c", positive=True)

# Physical ranges, inclusive (see twst6.py for the reasoning).
PARAMETERS = (
    Parameter(m1, "rear-corner sprung mass (half the rear axle load less one wheel, Table 1)", "kg", "positive", "M1",
              5.0, 1.0e4),
    Parameter(m2, "rear wheel mass", "kg", "positive", "M2", 0.5, 500.0),
    Parameter(k1, "rear suspension stiffness", "N/m", "positive", "K1", 100.0, 1.0e7),
    Parameter(k2, "rear tyre stiffness", "N/m", "positive", "K2", 1.0e3, 1.0e8),
    Parameter(c, "rear damping coefficient (c1 in eqs. (7)-(9), c in eq. (22) and Table 1)", "N s/m", "nonnegative", "C",
              0.0, 1.0e6),
)

MODEL = Model(
    name="twst2",
    title="TWST rear corner, 2-DOF: sprung-mass heave and rear wheel hop",
    coordinates=(
        Coordinate("x1", "x_1", "rear-corner body heave (up)", "m", "body bounce"),
        Coordinate("x2", "x_2", "rear wheel hop (up)", "m", "wheel hop"),
    ),
    parameters=PARAMETERS,
    bodies=(RigidBody(name="corner", mass=m1, heave="x1"),),
    wheels=(Wheel("rear", m2, "x2"),),
    struts=(SpringDamper("rear", k1, c, BodyPoint("corner", (0, 0, 0)), "rear"),),
    tyres=(Tyre("rear", k2, "rear", "x3"),),
    road_inputs=(RoadInput("x3", "x_3", "road (bump) displacement under the rear tyre"),),
    notes=("The paper writes the road input k2*x3 as a force 'F sin wt' in eqs. (8)-(9).",),
    # the paper's responses, eqs. (14)-(16): body, wheel, body relative to wheel
    frf_outputs=("x1", "x2", "defl_rear"),
    default_road_input="x3",
    closed_form=True,
    gravity=g,
    gravity_value=STANDARD_GRAVITY,
    parameter_table="corner",
)

# 2-DOF symbol -> (6-DOF expression, meaning).  The paper reuses m1, k1, k2, x2
# and x3 with new meanings in section 2.2; this table is the single record of
# that, and tests/test_derivation.py checks it by renaming the 6-DOF rear-wheel
# equation (5) into the 2-DOF wheel equation (8).
RENAMING = (
    ("m1", "m1*L1/(2*(L1 + L2))", "the paper's m1 changes meaning: the sprung mass over one rear strut (Table 1: "
     "half the rear weight less the wheel), here the body's static share, not the whole body"),
    ("m2", "m2", "wheel mass, unchanged"),
    ("k1", "k2", "rear suspension stiffness (6-DOF k2)"),
    ("k2", "k3", "tyre stiffness (6-DOF k3)"),
    ("c", "c2", "rear damping (6-DOF c2; printed c1 in eqs. (7)-(9) and c in eq. (22))"),
    ("x1", "x1 + b*theta - L2*alpha", "body displacement over the rear strut, with roll and pitch neglected"),
    ("x2", "x3", "rear wheel hop (6-DOF x3, or x4 for the other side)"),
    ("x3", "y2", "road input under that rear tyre (6-DOF y2, or y3)"),
)
