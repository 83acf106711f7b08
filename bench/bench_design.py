"""Design optimisation benchmark (`make bench`; not a test): IPOPT with the
exact gradients of the generated code against SciPy's SLSQP with
finite-difference gradients, on the same problem in one run.

"The same problem": one twst.analysis.design.Problem, its frequency grid
fitted once, the same scaled variables u in [0, 1]^n and epigraph t, the
same start, the same constraint rows.  SLSQP gets the exact (free) gradient
of the objective t and SciPy's default 2-point finite differences for the
constraint rows; its evaluations of the rows share one cache keyed on the
design (a step in t costs no model evaluation).  A model evaluation is one
batched pass of the compiled model over every load case at one design:
a value pass (frf_out) or a sensitivity pass (frf_out_dp, with static_dp).

Printed: the optimum of each (relative difference, target <= 1e-4), the
model evaluations (target: IPOPT >= 5x fewer) and wall times (best of
several interleaved repeats), and the wall time of the whole `optimise`
(grid fitting, solve, verification) for the 2-DOF paper problem (target
< 1 s)."""
import time

import numpy as np
import scipy.optimize

import twst
from twst.analysis import design
from twst.io import params


def best_of(fns, repeats=15):
    """Best time of each callable, interleaved."""
    best = [float("inf")] * len(fns)
    for _ in range(repeats):
        for i, f in enumerate(fns):
            t0 = time.perf_counter()
            f()
            best[i] = min(best[i], time.perf_counter() - t0)
    return best


def ipopt_run(pr, u0):
    v0, s0 = pr.value_passes, pr.sensitivity_passes
    t0 = time.perf_counter()
    sol = design.solve_min_max(pr, u0)
    dt = time.perf_counter() - t0
    return pr.x_of(np.clip(sol.x[:pr.n], 0, 1)), float(sol.x[pr.n]), pr.value_passes - v0, pr.sensitivity_passes - s0, \
        dt, sol


def slsqp_run(pr, u0):
    n, na = pr.n, pr.n_aw
    v0 = pr.value_passes
    t0 = time.perf_counter()
    a0 = pr.values(u0)[:na].max()

    def rows(w):
        y = pr.values(np.clip(w[:n], 0, 1))
        return np.concatenate([w[n] - y[:na], 1 - y[na:]])
    grad_t = np.zeros(n + 1)
    grad_t[n] = 1.0
    res = scipy.optimize.minimize(lambda w: w[n], np.append(u0, a0), jac=lambda w: grad_t, method="SLSQP",
                                  bounds=[(0, 1)] * n + [(0, None)], constraints=[{"type": "ineq", "fun": rows}],
                                  options={"ftol": 1e-10, "maxiter": 500})
    dt = time.perf_counter() - t0
    return pr.x_of(np.clip(res.x[:n], 0, 1)), float(res.x[n]), pr.value_passes - v0, dt, res


def compare(title, ps, model, repeats=5):
    pr = design.problem_from(ps, model)
    pr.fit_grid([pr.start])
    u0 = pr.u_of(pr.start)
    best_ip = best_sl = float("inf")
    for _ in range(repeats):  # interleaved; every run from the same start on the same grid
        x_ip, t_ip, nv, ns, dt, sol = ipopt_run(pr, u0)
        best_ip = min(best_ip, dt)
        x_sl, t_sl, nfd, dt, res = slsqp_run(pr, u0)
        best_sl = min(best_sl, dt)
    rel_x = float(np.max(np.abs(x_sl / x_ip - 1)))
    rel_f = abs(t_sl / t_ip - 1)
    opt = ", ".join(f"{n} = {x:,.6g}" for n, x in zip(pr.variables, x_ip))
    print(f"{title}: {pr.n} design variables, {pr.n_aw} load cases, {len(pr.row_names())} rows; optimum {opt}, "
          f"max a_w = {t_ip:.6f} m/s^2")
    print(f"   IPOPT (exact gradients, L-BFGS): {sol.status}, {sol.iterations} iterations, {nv + ns} model evaluations "
          f"({nv} value + {ns} sensitivity passes at {nv} designs), best {1e3 * best_ip:.1f} ms")
    print(f"   SLSQP (2-point finite differences): {res.message.strip()}, {res.nit} iterations, {nfd} model "
          f"evaluations (value passes), best {1e3 * best_sl:.1f} ms")
    print(f"   same optimum: design within {rel_x:.1e}, a_w within {rel_f:.1e} relative   [target <= 1e-4]: "
          f"{'met' if max(rel_x, rel_f) <= 1e-4 else 'NOT met'}")
    u = u0.copy()

    def value_pass():
        pr._cache_key = pr._fig_key = None
        pr.values(u)

    def sensitivity_pass():
        pr._gcache_key = pr._fig_key = None
        pr.jacobian(u)
    tv, ts = best_of([value_pass, sensitivity_pass])
    print(f"   one value pass {1e3 * tv:.2f} ms, one sensitivity pass {1e3 * ts:.2f} ms (= {ts / tv:.1f} value passes; "
          f"frf_out_dp computes all {pr.model.np} parameter columns, {pr.n} are used)")
    ratio, ratio_points = nfd / (nv + ns), nfd / nv
    print(f"   model evaluations SLSQP-FD / IPOPT: {ratio:.2f}x counting every pass ({ratio_points:.2f}x counting "
          f"designs evaluated)   [target >= 5x]: {'met' if ratio >= 5 else 'NOT met'}; wall time SLSQP-FD / IPOPT: "
          f"{best_sl / best_ip:.2f}x")
    return pr


def whole_run(ps, model, repeats=5):
    best = float("inf")
    for _ in range(repeats):
        pr = design.problem_from(ps, model)
        t0 = time.perf_counter()
        r = design.optimise(pr)
        best = min(best, time.perf_counter() - t0)
    print(f"   whole optimise() on the 2-DOF paper problem (grid fitting, start figures, IPOPT, re-check of the "
          f"grid, ride.ride verification): best {best:.3f} s   [target < 1 s]: {'met' if best < 1 else 'NOT met'}; "
          f"{r.evaluations['value_passes'] + r.evaluations['sensitivity_passes']} model evaluations")


def main():
    paper = params.load("paper")
    print("1. 2-DOF paper problem (`twst design --params paper`)")
    compare("   twst2, paper preset", paper, twst.TWST2)
    whole_run(paper, twst.TWST2)
    print("2. 6-DOF rickshaw problem (`twst design --params rickshaw`)")
    compare("   twst6, rickshaw preset", params.load("rickshaw"), twst.TWST6, repeats=3)


if __name__ == "__main__":
    main()
