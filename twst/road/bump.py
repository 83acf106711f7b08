"""The CROW speed bump of eq. (10): a one-period cosine of height H and length
L. Crossed at speed v, its oscillating part has angular frequency 2*pi*v/L
and amplitude H/2 (eq. (12), with the time variable the paper leaves out).
Its relations are the model data's (derive/model/road.py, written into
model_info.json); its profile in time is generated C (``twst_bump_heights``, printed from
derive/model/road.py; ``twst.road.wheels.BumpUnderWheels.heights``)."""
import math

import numpy as np

from ..core import description, expression


def _plain(x):
    """A float for a scalar, an array for an array."""
    x = np.asarray(x, dtype=float)
    return float(x) if x.ndim == 0 else x


def _relation(name: str, **values):
    """One of the bump's relations from the model data, evaluated (arrays broadcast)."""
    values = {k: np.asarray(v, dtype=float) for k, v in values.items()}
    return _plain(expression.evaluate(description.bump_relations()[name], {**values, "pi": math.pi}))


def omega_from_speed(speed_m_s, length_m):
    """Excitation frequency [rad/s] of a bump of length L [m] crossed at v [m/s]."""
    return _relation("omega", speed=speed_m_s, length=length_m)


def speed_from_omega(omega_rad_s, length_m):
    """Speed [m/s] at which a bump of length L [m] excites omega [rad/s]."""
    return _relation("speed", omega=omega_rad_s, length=length_m)


def amplitude(height_m):
    """Amplitude [m] of the oscillating part of a bump of height H [m]."""
    return _relation("amplitude", height=height_m)


def kmh(speed_m_s):
    return _plain(np.asarray(speed_m_s, dtype=float) * 3.6)


def omega_from_kmh(speed_km_h, length_m):
    return omega_from_speed(np.asarray(speed_km_h, dtype=float) / 3.6, length_m)


def kmh_from_omega(omega_rad_s, length_m):
    return kmh(speed_from_omega(omega_rad_s, length_m))
