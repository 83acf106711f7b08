"""twst benchmark (`make bench`): bump crossings of the nonlinear 6-DOF
vehicle, measured side by side in this one run against what a user would
write without twst: the same model as a NumPy right-hand side (Newton-Euler
with the exact rotation), integrated by SciPy's solve_ivp with the same method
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
import time

import numpy as np
from scipy.integrate import solve_ivp

import twst
from twst.analysis import crossing as crossing_mod
from twst.road.wheels import bump_under

RICKSHAW = dict(m1=440, m2=10.3, Ixx=145, Iyy=330, k1=26000, k2=48000, k3=250490, c1=1200, c2=2207.5, L1=1.33,
                L2=0.67, b=0.575, h=0.55)
P = twst.TWST6NL.vector(**RICKSHAW)
G = 9.80665
RTOL, ATOL = 1e-8, 1e-10
SPEEDS = np.linspace(5.0, 60.0, 56)


# ------------------------------------------------------------------ the user's model, NumPy + SciPy

class UserVehicle:
    """The 6-DOF vehicle as a user would code it from Newton-Euler."""

    def __init__(self, p):
        v = dict(zip(twst.TWST6NL.parameter_names, p, strict=True))
        self.m1, self.m2, self.Ixx, self.Iyy, self.k3, self.h = (v[n] for n in ("m1", "m2", "Ixx", "Iyy", "k3", "h"))
        k1, k2, c1, c2, L1, L2, b = (v[n] for n in ("k1", "k2", "c1", "c2", "L1", "L2", "b"))
        self.tops = np.array([[L1, 0, 0], [-L2, b, 0], [-L2, -b, 0]], float)
        self.k, self.c = np.array([k1, k2, k2]), np.array([c1, c2, c2])
        self.F0 = self.m1 * G * np.array([L2, L1 / 2, L1 / 2]) / (L1 + L2)
        self.N0 = self.F0 + self.m2 * G
        self.Ib = np.diag([self.Ixx, self.Iyy, 0.0])

    def rhs(self, t, s, road, mode):
        th, al = s[1], s[2]
        ct, st, ca, sa = math.cos(th), math.sin(th), math.cos(al), math.sin(al)
        Rx = np.array([[1, 0, 0], [0, ct, -st], [0, st, ct]])
        R = Rx @ np.array([[ca, 0, -sa], [0, 1, 0], [sa, 0, ca]])
        e_x, w_al = np.array([1.0, 0, 0]), Rx @ np.array([0, -1.0, 0])
        omega = s[7] * e_x + s[8] * w_al
        arms = self.tops @ R.T
        F = (self.F0 - self.k * (s[0] + arms[:, 2] - s[3:6])
             - self.c * (s[6] + np.cross(omega, arms)[:, 2] - s[9:12]))
        N = mode * (self.N0 + self.k3 * (road(t) - s[3:6]))
        tau = np.cross(arms, np.outer(F, [0, 0, 1.0])).sum(axis=0)
        Is = R @ self.Ib @ R.T
        rest = Is @ (s[7] * s[8] * np.cross(e_x, w_al)) + np.cross(omega, Is @ omega)
        A = np.array([[e_x @ Is @ e_x, e_x @ Is @ w_al], [w_al @ Is @ e_x, w_al @ Is @ w_al]])
        acc = np.linalg.solve(A, [e_x @ (tau - rest), w_al @ (tau - rest)])
        return np.concatenate([s[6:12], [(F.sum() - self.m1 * G) / self.m1], acc, (N - F - self.m2 * G) / self.m2])


def user_crossing(p, speed, t_out, method="RK45", rtol=RTOL, atol=ATOL):
    """The crossing with solve_ivp: terminal events on each tyre's compression, restarts at each
    contact change and at the bump's edges.  Returns (states at t_out, events)."""
    v = UserVehicle(p)
    span = 4.8 / speed

    def road(t):
        y = np.zeros(3)
        if 0 < t < span:
            y[1] = 0.06 * (1 - math.cos(2 * math.pi * t / span))
        return y

    mode, s, t, events, xs = np.ones(3), np.zeros(12), 0.0, [], []
    for stop in (span, t_out[-1]):
        while t < stop:
            evs = []
            for i in range(3):
                def e(tt, ss, i=i):
                    return v.N0[i] / v.k3 + road(tt)[i] - ss[3 + i]
                e.terminal, e.direction = True, -1 if mode[i] else 1
                evs.append(e)
            sol = solve_ivp(lambda tt, ss: v.rhs(tt, ss, road, mode), (t, stop), s, method=method, rtol=rtol,
                            atol=atol, events=evs, dense_output=True)
            te = t_out[(t_out >= t) & (t_out < stop) & (t_out <= sol.t[-1])]
            if te.size:
                xs.append(sol.sol(te).T)
            fired = [i for i in range(3) if len(sol.t_events[i])]
            if sol.status == 1 and fired:
                i = fired[0]
                t, s = sol.t_events[i][0], sol.y_events[i][0]
                events.append((t, i, 1 if mode[i] == 0 else -1))
                mode[i] = 1 - mode[i]
            else:
                t, s = stop, sol.y[:, -1]
    return np.vstack(xs + [s]), events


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
