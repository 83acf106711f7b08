"""twst benchmark (`make bench`): bump crossings of the nonlinear 6-DOF
vehicle, measured side by side in this one run against what a user would
write without twst: the same model as a NumPy right-hand side (Newton-Euler
with the exact rotation: tests/reference_vehicle.py, the tests' independent model), integrated by SciPy's solve_ivp with the same method
(RK45 is Dormand-Prince 5(4), as twst's generated integrator), the same
tolerances and the same event handling (each tyre's compression a terminal
event, the contact flag switched and the integration restarted).  Accuracy of
both is measured against that NumPy model at rtol 1e-12 (DOP853).

1. one crossing (rear-left wheel, 30 km/h, rickshaw preset): twst >= 30x
   faster than the baseline;
2. a 56-speed stability sweep (5-60 km/h): twst under 1 s, and >= 30x faster.

Not a test: it prints numbers and the targets they are held against.
"""
import math
import sys
import time
from pathlib import Path

import numpy as np

import twst
from twst.analysis import crossing as crossing_mod
from twst.road.wheels import bump_under

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
import reference_vehicle  # noqa: E402  (the tests' independent NumPy model: the baseline, written once)

P = twst.TWST6NL.vector(**reference_vehicle.RICKSHAW_VALUES)
RTOL, ATOL = 1e-8, 1e-10
SPEEDS = np.linspace(5.0, 60.0, 56)


# ------------------------------------------------------------------ the user's model, NumPy + SciPy

def user_crossing(p, speed, t_out, method="RK45", rtol=RTOL, atol=ATOL):
    """The crossing as a user would write it: tests/reference_vehicle.py's Newton-Euler model (NumPy)
    with solve_ivp, terminal events on each tyre's compression, restarts at each contact change and at
    the bump's edges.  Returns (states at t_out, events)."""
    road, breaks = reference_vehicle.bump_road(0.12, 4.8, speed, (0.0, 0.0, 0.0), (False, True, False))
    events, x = reference_vehicle.simulate(p, road, breaks, t_out[-1], t_out, method=method, rtol=rtol, atol=atol)
    return x, events


def user_figures(x, events):
    """Peak roll [deg] and rear-left time in the air [s], as the user would compute them."""
    air, left = 0.0, None
    for t, i, d in events:
        if i == 1:
            left = t if d < 0 else left
            if d > 0:
                air += t - left
    return math.degrees(np.max(np.abs(x[:, 1]))), air


# ------------------------------------------------------------------ twst

def twst_crossing(speed):
    road = bump_under(twst.TWST6NL, P, "rear_left", 0.12, 4.8, speed)
    return crossing_mod.figures(crossing_mod.crossing(twst.TWST6NL, P, road))


def best(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def main():
    speed = 30 / 3.6
    t_out = np.arange(0, 4.8 / speed + 2.0, 1e-3)
    t_out = np.append(t_out, 4.8 / speed + 2.0)
    twst_crossing(speed)  # warm-up
    user_crossing(P, speed, t_out)
    t_twst, f = best(lambda: twst_crossing(speed), 20)
    t_user, (xu, eu) = best(lambda: user_crossing(P, speed, t_out), 3)
    # the reference on a 10 us grid, so that its sampled peak is the true one to ~1e-10
    fine = np.linspace(0.0, t_out[-1], int(round(t_out[-1] / 1e-5)) + 1)
    ref_x, ref_e = user_crossing(P, speed, fine, method="DOP853", rtol=1e-12, atol=1e-14)
    roll_ref, air_ref = user_figures(ref_x, ref_e)
    roll_u, air_u = user_figures(xu, eu)
    print("1. one crossing: rear-left wheel over the 0.12 m x 4.8 m bump at 30 km/h, 2.58 s simulated")
    print(f"   twst (generated Dormand-Prince 5(4) + located contact changes, C; outputs and figures) "
          f"{t_twst * 1e3:8.2f} ms")
    print(f"   SciPy solve_ivp RK45 + terminal events, NumPy right-hand side                        "
          f"{t_user * 1e3:8.2f} ms")
    print(f"   ratio {t_user / t_twst:.0f}x (target >= 30x), both at rtol {RTOL:g}, atol {ATOL:g}")
    print(f"   accuracy against the NumPy model at rtol 1e-12: peak roll {roll_ref:.6f} deg, rear-left in the air "
          f"{air_ref:.6f} s")
    print(f"     twst:  peak roll error {abs(f.peak_roll_deg - roll_ref) / roll_ref:.1e}, time in the air error "
          f"{abs(f.airborne_s['rear_left'] - air_ref) / air_ref:.1e} (relative)")
    print(f"     SciPy: peak roll error {abs(roll_u - roll_ref) / roll_ref:.1e}, time in the air error "
          f"{abs(air_u - air_ref) / air_ref:.1e}  (its peak: the largest 1 ms sample; twst refines the sampled "
          "peak by a parabola)")

    print(f"2. stability sweep: {len(SPEEDS)} speeds, {SPEEDS[0]:g}-{SPEEDS[-1]:g} km/h")
    from twst.analysis import stability
    t_sweep, _ = best(lambda: stability.stability(twst.TWST6NL, P[None], [], "rear_left", 0.12, 4.8, SPEEDS), 3)
    t0 = time.perf_counter()
    for v in SPEEDS:
        s = v / 3.6
        tt = np.append(np.arange(0, 4.8 / s + 2.0, 1e-3), 4.8 / s + 2.0)
        user_crossing(P, s, tt)
    t_user_sweep = time.perf_counter() - t0
    print(f"   twst  {t_sweep:8.3f} s (target < 1 s)")
    print(f"   SciPy {t_user_sweep:8.3f} s")
    print(f"   ratio {t_user_sweep / t_sweep:.0f}x (target >= 30x)")


if __name__ == "__main__":
    main()
