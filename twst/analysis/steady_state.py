"""Steady-state harmonic response: phase lags and one cycle in time."""
from __future__ import annotations

import numpy as np


def lag_deg(h):
    """Phase lag of a complex response behind its input in degrees, in (-180, 180]."""
    lag = -np.degrees(np.angle(h))
    # + 0.0 turns the -0 of a zero response (angle 0) into 0
    return np.where(lag <= -180.0, lag + 360.0, lag) + 0.0


def cycle(model, p, omega: float, amplitude: float, outputs, road_input: int = 0, n: int = 361):
    """One steady-state cycle of the road's oscillating part -A cos(wt)
    (the paper's eq. (11)) under road input ``road_input``: time, road, and
    each named frf output about equilibrium, with its lag [deg]."""
    h = model.frf(p, [omega])[0, :, road_input]
    t = np.linspace(0, 2 * np.pi / omega, n)
    road = -amplitude * np.cos(omega * t)
    traces = {}
    for name in outputs:
        i = model.frf_output_names.index(name)
        traces[name] = (np.real(-amplitude * h[i] * np.exp(1j * omega * t)), float(lag_deg(h[i])))
    return t, road, traces
