"""The paper's 6-degree-of-freedom TWST model (section 2.1, Figs. 2-4), as data.

Coordinates, in the order of eqs. (1)-(6): body heave x1, roll theta, pitch
alpha; front wheel x2; rear wheels x3 and x4.  Sign conventions are those the
paper's equations imply: the front strut top moves by x1 + L1*alpha (pitch
positive nose-up), the rear strut over wheel x3 by x1 + b*theta - L2*alpha and
over wheel x4 by x1 - b*theta - L2*alpha.  In ISO 8855 axes (X forward,
Y left, Z up) that makes theta a rotation about +X (x3 is the rear-left wheel)
and alpha a rotation about -Y.  The strut displacements are not written here:
they follow from these axes and offsets in ``derive.derivation.kinematics``.
"""
import sympy as sp

from .gravity import STANDARD_GRAVITY, g
from .spec import (BodyPoint, Coordinate, Model, Parameter, RigidBody, RoadInput,
                   Rotation, SpringDamper, Tyre, Wheel)

m1, m2, Ixx, Iyy = sp.symbols("m1 m2 Ixx Iyy", positive=True)
k1, k2, k3, c1, c2 = sp.symbols("k1 k2 k3 c1 c2", positive=True)
L1, L2, b = sp.symbols("L1 L2 b", positive=True)

# Physical ranges, inclusive: wide enough for any three-wheeler from a light
# trike to a loaded cargo tricycle, narrow enough that every number the
# generated code forms stays far from overflow.  Lengths are at least 5 cm,
# so that the wheelbase L1 + L2 and the track are never zero (a vehicle with
# every wheel under its CG has no pitch or roll stiffness).
PARAMETERS = (
    Parameter(m1, "body (sprung) mass", "kg", "positive", "M1", 10.0, 2.0e4),
    Parameter(m2, "mass of each wheel", "kg", "positive", "M2", 0.5, 500.0),
    Parameter(Ixx, "body roll moment of inertia about the CG", "kg m^2", "positive", "IXX", 0.1, 1.0e5),
    Parameter(Iyy, "body pitch moment of inertia about the CG", "kg m^2", "positive", "IYY", 0.1, 1.0e5),
    Parameter(k1, "front suspension stiffness", "N/m", "positive", "K1", 100.0, 1.0e7),
    Parameter(k2, "rear suspension stiffness (each side)", "N/m", "positive", "K2", 100.0, 1.0e7),
    Parameter(k3, "tyre stiffness (every tyre)", "N/m", "positive", "K3", 1.0e3, 1.0e8),
    Parameter(c1, "front damping coefficient", "N s/m", "nonnegative", "C1", 0.0, 1.0e6),
    Parameter(c2, "rear damping coefficient (each side)", "N s/m", "nonnegative", "C2", 0.0, 1.0e6),
    Parameter(L1, "CG to front axle, longitudinal", "m", "positive", "L1", 0.05, 10.0),
    Parameter(L2, "CG to rear axle, longitudinal", "m", "positive", "L2", 0.05, 10.0),
    Parameter(b, "half rear track (CG to each rear strut, lateral)", "m", "positive", "B", 0.05, 5.0),
)

COORDINATES = (
    Coordinate("x1", "x_1", "body heave at the CG (up)", "m", "bounce"),
    Coordinate("theta", r"\theta", "body roll (left side up)", "rad", "roll"),
    Coordinate("alpha", r"\alpha", "body pitch (nose up)", "rad", "pitch"),
    Coordinate("x2", "x_2", "front wheel hop (up)", "m", "front wheel hop"),
    Coordinate("x3", "x_3", "rear-left wheel hop (up)", "m", "rear-left wheel hop"),
    Coordinate("x4", "x_4", "rear-right wheel hop (up)", "m", "rear-right wheel hop"),
)

ROLL_AXIS = (1, 0, 0)     # theta: right-hand rotation about +X
PITCH_AXIS = (0, -1, 0)   # alpha: about -Y, so that a positive alpha lifts the nose

BODY = RigidBody(
    name="body", mass=m1, heave="x1",
    rotations=(Rotation("theta", ROLL_AXIS, Ixx), Rotation("alpha", PITCH_AXIS, Iyy)),
)

MODEL = Model(
    name="twst6",
    title="TWST 6-DOF: body heave, roll, pitch and three wheel hops",
    coordinates=COORDINATES,
    parameters=PARAMETERS,
    bodies=(BODY,),
    wheels=(
        Wheel("front", m2, "x2"),
        Wheel("rear_left", m2, "x3"),
        Wheel("rear_right", m2, "x4"),
    ),
    struts=(
        SpringDamper("front", k1, c1, BodyPoint("body", (L1, 0, 0)), "front"),
        SpringDamper("rear_left", k2, c2, BodyPoint("body", (-L2, b, 0)), "rear_left"),
        SpringDamper("rear_right", k2, c2, BodyPoint("body", (-L2, -b, 0)), "rear_right"),
    ),
    tyres=(
        Tyre("front", k3, "front", "y1"),
        Tyre("rear_left", k3, "rear_left", "y2"),
        Tyre("rear_right", k3, "rear_right", "y3"),
    ),
    road_inputs=(
        RoadInput("y1", "y_1", "road displacement under the front tyre"),
        RoadInput("y2", "y_2", "road displacement under the rear-left tyre"),
        RoadInput("y3", "y_3", "road displacement under the rear-right tyre"),
    ),
    default_road_input="y2",  # rear-left: one rear wheel over the bump, the paper's stability case
    gravity=g,
    gravity_value=STANDARD_GRAVITY,
    parameter_table="vehicle",
    notes=(
        "The paper's eqs. (1)-(6) have no tyre damping; neither has this model.",
        "Strut tops lie in the CG's horizontal plane (zero vertical offset), as the paper's equations imply.",
    ),
)
