"""The road input of the paper's section 2.2: a CROW speed bump (eq. 10), as data.

A one-period cosine bump of height H and length L, crossed at constant speed
v: under the tyre the road rises by  y(t) = H/2 * (1 - cos(2*pi*v*t/L))  for
0 <= t <= L/v and is flat elsewhere.  Its oscillating part has angular
frequency omega = 2*pi*v/L and amplitude H/2.
"""
import sympy as sp

from .spec import Quantity

H, L, v = sp.symbols("H L v", positive=True)
t = sp.Symbol("t", real=True)
distance = sp.Symbol("s", real=True)

PROFILE_OF_DISTANCE = H / 2 * (1 - sp.cos(2 * sp.pi * distance / L))
PROFILE_OF_TIME = PROFILE_OF_DISTANCE.subs(distance, v * t)
OMEGA = 2 * sp.pi * v / L  # angular frequency of the profile in time
MEAN_HEIGHT = H / 2
AMPLITUDE = H / 2
omega = sp.Symbol("omega", positive=True)
SPEED_OF_OMEGA = sp.solve(sp.Eq(omega, OMEGA), v)[0]  # the speed at which the bump excites omega


def relations() -> dict:
    """The bump's relations for the runtime (model_info.json), in the names of
    the [bump] table (height, length) and speed [m/s], omega [rad/s]."""
    names = {H: sp.Symbol("height"), L: sp.Symbol("length"), v: sp.Symbol("speed"), omega: sp.Symbol("omega")}
    return {key: str(expr.subs(names)) for key, expr in (("omega", OMEGA), ("speed", SPEED_OF_OMEGA),
                                                         ("amplitude", AMPLITUDE), ("mean_height", MEAN_HEIGHT))}

# What a bump description may hold, with its accepted ranges: from a 1 mm
# joint to a 1 m obstacle, a 10 cm strip to a 100 m plateau, walking pace to
# 200 km/h.  Parameter files are checked against these.
BUMP = (
    Quantity("height", "bump height H, eq. (10)", "m", 1.0e-3, 1.0),
    Quantity("length", "bump length L, eq. (10)", "m", 0.1, 100.0),
    Quantity("speed_kmh", "speed over the bump v, eq. (12)", "km/h", 0.1, 200.0),
)

# A random road's roughness (ISO 8608 Gd(n0)) accepted: far below class A
# (16e-6 m^3) to far above class H (16e-6 * 4^7 m^3).
ROUGHNESS = Quantity("gd0", "ISO 8608 Gd(n0) at n0 = 0.1 cycles/m", "m^3", 1.0e-9, 1.0)

# Frequencies the generated code accepts: 0 to 1e5 rad/s (16 kHz), far above
# any mode of a vehicle of rigid bodies; beyond it the model means nothing.
FREQUENCY = Quantity("omega", "angular excitation frequency", "rad/s", 0.0, 1.0e5)
