"""The single-bump crossing against an independent integration of Newton's
law for the rear corner (SciPy's solve_ivp, tests/helpers.py)."""
import math

import numpy as np
import pytest

from helpers import crossing_newton
from twst.analysis import transient

P = (219.7, 10.3, 68600.0, 250490.0, 2207.5)
V = 15.95 * 4.8 / (2 * math.pi)


@pytest.mark.parametrize("liftoff, tol", [(False, 1e-7), (True, 2e-5)])
def test_crossing_matches_newton(liftoff, tol):
    c = transient.cross(np.array(P), V, 0.12, 4.8, liftoff=liftoff)
    ref = crossing_newton(P, V, 0.12, 4.8, liftoff)(c.t)
    assert np.max(np.abs(c.body[0] - ref[0])) < tol
    assert np.max(np.abs(c.wheel[0] - ref[1])) < tol


def test_the_wheel_leaves_the_road_on_the_papers_worst_case():
    c = transient.cross(np.array(P), V, 0.12, 4.8, liftoff=True)
    assert c.airborne_time[0] > 0.2  # seconds in the air
    assert np.all(c.tyre_force[0] >= -c.static_load[0] - 1e-9)  # never pulls


def test_a_small_bump_keeps_the_tyre_on_the_road_and_the_models_agree():
    lin = transient.cross(np.array(P), V, 0.002, 4.8, liftoff=False)
    lift = transient.cross(np.array(P), V, 0.002, 4.8, liftoff=True)
    assert lift.airborne_time[0] == 0.0
    assert np.array_equal(lin.body, lift.body)


def test_time_in_the_air_is_the_located_contact_changes_not_a_count_of_samples():
    """Summed from the simulation's located lift-offs and touch-downs, it agrees
    with the flights of an independent integration (SciPy, the total tyre
    force's zeros located as events) to 1e-6 relative -- far inside one
    sampling interval (2e-4 s) of the 0.2 s a count of samples would give."""
    from scipy.integrate import solve_ivp
    m1, m2, k1, k2, c = P
    g = 9.80665
    static = (m1 + m2) * g

    def road(t):
        s = V * t
        return 0.06 * (1 - math.cos(2 * math.pi * s / 4.8)) if 0 <= s <= 4.8 else 0.0

    def f(t, y):
        x1, x2, v1, v2 = y
        tyre = max(0.0, static + k2 * (road(t) - x2))
        susp = k1 * (x1 - x2) + c * (v1 - v2)
        return [v1, v2, -susp / m1, (susp + tyre - static) / m2]

    def off(t, y):
        return static + k2 * (road(t) - y[1])

    crossing = transient.cross(np.array(P), V, 0.12, 4.8, liftoff=True)
    ref = solve_ivp(f, (0, crossing.t[-1]), [0, 0, 0, 0], method="DOP853", rtol=1e-12, atol=1e-14, events=off,
                    max_step=1e-3)
    times = list(ref.t_events[0]) + ([crossing.t[-1]] if len(ref.t_events[0]) % 2 else [])
    flights = sum(b - a for a, b in zip(times[::2], times[1::2]))
    assert len(times) >= 2 and math.isclose(crossing.airborne_time[0], flights, rel_tol=1e-6)
    assert crossing.pick(0).airborne_time[0] == crossing.airborne_time[0]
