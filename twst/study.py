"""The paper's study, computed with the compiled rear-corner model.

For every combination of excitation frequency, wheel mass, rear spring and
load, the steady-state response to the bump's oscillating part (road
amplitude H/2): amplitudes and phase lags of body, wheel and body relative to
wheel, and the limits of the linear model itself -- the dynamic tyre force
against the static wheel load (past it the tyre leaves the road and the
linear analysis no longer holds) and the suspension travel.

Phase convention: lag of the response behind the road displacement under
the tyre, both positive upward, in degrees, in (-180, 180]; positive = lags.
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from . import bump
from .compiled import TWST2
from .params import ParameterSet, ParamError

G = 9.80665

CSV_COLUMNS = ("omega_rad_s", "m2_kg", "k1_N_m", "m1_kg", "body_amplitude_m", "wheel_amplitude_m",
               "relative_amplitude_m", "body_phase_deg", "wheel_phase_deg")
EXTRA_COLUMNS = ("speed_km_h", "k2_N_m", "c_N_s_m", "k1_label", "occupants", "relative_phase_deg",
                 "tyre_force_amplitude_N", "static_wheel_load_N", "tyre_force_ratio", "tyre_leaves_road",
                 "suspension_travel_m", "body_peak_to_peak_m")


def lag_deg(h):
    """Phase lag of a complex response in degrees, in (-180, 180]."""
    lag = -np.degrees(np.angle(h))
    return np.where(lag <= -180.0, lag + 360.0, lag)


@dataclass
class Sweep:
    rows: list  # dicts, CSV_COLUMNS + EXTRA_COLUMNS
    road_amplitude: float
    omegas: list
    params: ParameterSet

    def select(self, **where) -> list:
        return [r for r in self.rows if all(np.isclose(r[k], v) if isinstance(v, float) else r[k] == v
                                            for k, v in where.items())]

    @property
    def liftoff(self) -> list:
        return [r for r in self.rows if r["tyre_leaves_road"]]


def excitation(ps: ParameterSet) -> list:
    if ps.omega:
        return list(ps.omega)
    if {"speed_kmh", "length"} <= set(ps.bump):
        return [bump.omega_from_kmh(ps.bump["speed_kmh"], ps.bump["length"])]
    raise ParamError(f"{ps.path}: no excitation: give [excitation] omega, or [bump] speed_kmh and length")


def road_amplitude(ps: ParameterSet) -> float:
    if "height" not in ps.bump:
        raise ParamError(f"{ps.path}: missing key 'bump.height' (m)")
    return ps.bump["height"] / 2


def sweep(ps: ParameterSet) -> Sweep:
    corner = ps.values("corner")
    names = TWST2.parameter_names  # m1, m2, k1, k2, c
    omegas = excitation(ps)
    A = road_amplitude(ps)
    L = ps.bump.get("length")
    combos = list(itertools.product(*(range(len(corner[n])) for n in names)))
    p = np.array([[corner[n][i] for n, i in zip(names, idx)] for idx in combos])
    H = TWST2.frf_out(p, omegas)[..., 0]  # (sets, omegas, outputs)
    out = TWST2.output_names
    i_x1, i_x2, i_defl = out.index("x1"), out.index("x2"), out.index("defl_rear")
    i_tyre = out.index("tyre_rear")
    static = TWST2.static_tyre_loads(p)[:, 0]
    k1_labels = ps.labels.get("k1")
    occupants = ps.labels.get("occupants")
    rows = []
    for w_i, w in enumerate(omegas):
        for s_i, idx in enumerate(combos):
            m1, m2, k1, k2, c = p[s_i]
            h = H[s_i, w_i]
            tyre = abs(h[i_tyre]) * A
            rows.append({
                "omega_rad_s": w, "m2_kg": m2, "k1_N_m": k1, "m1_kg": m1,
                "body_amplitude_m": abs(h[i_x1]) * A, "wheel_amplitude_m": abs(h[i_x2]) * A,
                "relative_amplitude_m": abs(h[i_defl]) * A,
                "body_phase_deg": float(lag_deg(h[i_x1])), "wheel_phase_deg": float(lag_deg(h[i_x2])),
                "speed_km_h": bump.kmh_from_omega(w, L) if L else float("nan"),
                "k2_N_m": k2, "c_N_s_m": c,
                "k1_label": k1_labels[idx[names.index("k1")]] if k1_labels else "",
                "occupants": occupants[idx[names.index("m1")]] if occupants else "",
                "relative_phase_deg": float(lag_deg(h[i_defl])),
                "tyre_force_amplitude_N": tyre, "static_wheel_load_N": static[s_i],
                "tyre_force_ratio": tyre / static[s_i], "tyre_leaves_road": bool(tyre > static[s_i]),
                "suspension_travel_m": 2 * abs(h[i_defl]) * A,
                "body_peak_to_peak_m": 2 * abs(h[i_x1]) * A,
            })
    # the CSV's row order: frequency, wheel mass, spring, load
    rows.sort(key=lambda r: (omegas.index(r["omega_rad_s"]), r["m2_kg"], r["k1_N_m"], r["m1_kg"]))
    return Sweep(rows, A, omegas, ps)


def cycle(ps: ParameterSet, omega: float, m1: float, m2: float, k1: float, n: int = 361):
    """One steady-state cycle (Figure 6): time, road, body and wheel displacement
    about equilibrium for the road's oscillating part -A cos(wt) (eq. (11))."""
    corner = ps.values("corner")
    p = np.array([m1, m2, k1, corner["k2"][0], corner["c"][0]])
    A = road_amplitude(ps)
    h = TWST2.frf(p, [omega])[0, :, 0]
    t = np.linspace(0, 2 * np.pi / omega, n)
    road = -A * np.cos(omega * t)
    body = np.real(-A * h[0] * np.exp(1j * omega * t))
    wheel = np.real(-A * h[1] * np.exp(1j * omega * t))
    return t, road, body, wheel, float(lag_deg(h[0])), float(lag_deg(h[1]))
