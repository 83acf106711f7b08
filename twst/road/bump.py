"""The CROW speed bump of eq. (10): a one-period cosine of height H and length
L. Crossed at speed v, its oscillating part has angular frequency 2*pi*v/L
and amplitude H/2 (eq. (12), with the time variable the paper leaves out).
Its profile in time is generated C (``twst_bump_heights``, printed from
derive/model/road.py; ``twst.road.wheels.BumpUnderWheels.heights``)."""
import math

import numpy as np


def _plain(x):
    """A float for a scalar, an array for an array."""
    x = np.asarray(x, dtype=float)
    return float(x) if x.ndim == 0 else x


def omega_from_speed(speed_m_s, length_m):
    """Excitation frequency [rad/s] of a bump of length L [m] crossed at v [m/s]."""
    return _plain(2 * math.pi * np.asarray(speed_m_s, dtype=float) / length_m)


def speed_from_omega(omega_rad_s, length_m):
    """Speed [m/s] at which a bump of length L [m] excites omega [rad/s]."""
    return _plain(np.asarray(omega_rad_s, dtype=float) * length_m / (2 * math.pi))


def kmh(speed_m_s):
    return _plain(np.asarray(speed_m_s, dtype=float) * 3.6)


def omega_from_kmh(speed_km_h, length_m):
    return omega_from_speed(np.asarray(speed_km_h, dtype=float) / 3.6, length_m)


def kmh_from_omega(omega_rad_s, length_m):
    return kmh(speed_from_omega(omega_rad_s, length_m))
