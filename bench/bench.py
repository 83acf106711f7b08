"""twst benchmarks (`make bench`): every ratio is measured side by side in this
one run, on the same points, best of several interleaved repeats.  Not a test:
it prints numbers and the targets they are held against.

1. derivation + verification wall time (target < 10 s), in a fresh process;
2. 6-DOF FRF throughput: compiled library vs NumPy's batched np.linalg.solve
   (targets >= 30x) and python-control's frequency_response (>= 100x);
3. cost of twst6_frf_dp (full parameter Jacobian) relative to one twst6_frf
   point (target <= 6x; central differences cost 24x).
"""
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

import twst
from twst.compiled import _buf, lib

ROOT = Path(__file__).resolve().parents[1]
P6 = np.array([180.0, 9.0, 40.0, 120.0, 30000.0, 40000.0, 200000.0, 1500.0, 1800.0, 1.05, 0.62, 0.56])


def best_of(fns, repeats=7):
    """Time each callable `repeats` times, interleaved; return the best time of each."""
    best = [float("inf")] * len(fns)
    for _ in range(repeats):
        for i, f in enumerate(fns):
            t0 = time.perf_counter()
            f()
            best[i] = min(best[i], time.perf_counter() - t0)
    return best


def derivation_time():
    code = ("import time; t0 = time.perf_counter(); "
            "from derive.paper.checks import verdicts; v = verdicts(); "
            "assert all(x.agrees for x in v); print(time.perf_counter() - t0)")
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
        times.append((time.perf_counter() - t0, float(out.stdout)))
    wall, inner = min(times)
    print(f"1. derivation + verification (31 equations, both models): {inner:.2f} s in-process, "
          f"{wall:.2f} s including interpreter and SymPy import   [target < 10 s]")


def frf_throughput(n=20000, n_control=2000):
    w = np.linspace(0.5, 100.0, n)
    re = np.empty((n, 6, 3))
    im = np.empty((n, 6, 3))
    p_buf, w_buf, re_buf, im_buf = _buf(P6), _buf(w), _buf(re), _buf(im)
    M, C, K, B = twst.TWST6.mck(P6)
    Bc = B.astype(complex)

    def compiled_raw():
        lib.twst6_frf(p_buf, n, w_buf, re_buf, im_buf)

    def compiled_api():
        twst.TWST6.frf(P6, w)

    def numpy_solve():
        Z = K[None] - (w ** 2)[:, None, None] * M[None] + 1j * w[:, None, None] * C[None]
        return np.linalg.solve(Z, np.broadcast_to(Bc, (n, 6, 3)))

    t_raw, t_api, t_np = best_of([compiled_raw, compiled_api, numpy_solve])
    ref = numpy_solve()
    assert np.allclose(twst.TWST6.frf(P6, w), ref, rtol=1e-9, atol=1e-12)

    import control
    A, Bs, Cs, Ds = twst.TWST6.ss(P6)
    sys6 = control.ss(A, Bs, Cs[:6], Ds[:6])
    wc = w[:: n // n_control][:n_control]

    def python_control():
        return control.frequency_response(sys6, wc)

    (t_ctrl,) = best_of([python_control], repeats=3)
    h_ctrl = np.moveaxis(np.asarray(python_control().complex).reshape(6, 3, -1), -1, 0)
    assert np.allclose(h_ctrl, twst.TWST6.frf(P6, wc), rtol=1e-8, atol=1e-12)
    per = lambda t, m: t / m * 1e9  # noqa: E731  ns per frequency point
    print(f"2. 6-DOF FRF, ns per frequency point (6 DOFs x 3 road inputs), {n} points:")
    print(f"   compiled twst6_frf (C call, arrays preallocated) {per(t_raw, n):9.1f}")
    print(f"   twst.TWST6.frf (Python API, complex result)      {per(t_api, n):9.1f}")
    print(f"   NumPy batched np.linalg.solve (incl. forming Z)   {per(t_np, n):9.1f}")
    print(f"   python-control frequency_response ({n_control} points)  {per(t_ctrl, n_control):9.1f}")
    print(f"   ratio vs NumPy:          C {t_np / t_raw:7.1f}x, Python API {t_np / t_api:7.1f}x   [target >= 30x]")
    print(f"   ratio vs python-control: C {per(t_ctrl, n_control) / per(t_raw, n):7.1f}x, Python API "
          f"{per(t_ctrl, n_control) / per(t_api, n):7.1f}x   [target >= 100x]")


def jacobian_cost(n=20000):
    w = np.linspace(0.5, 100.0, n)
    re, im = np.empty((n, 6, 3)), np.empty((n, 6, 3))
    dre, dim = np.empty((n, 6, 3, 12)), np.empty((n, 6, 3, 12))
    p_buf, w_buf = _buf(P6), _buf(w)
    bufs = [_buf(a) for a in (re, im, dre, dim)]
    fd_p = np.empty((24, 12))
    for k in range(12):
        h = 1e-6 * P6[k]
        fd_p[2 * k], fd_p[2 * k + 1] = P6, P6
        fd_p[2 * k, k] += h
        fd_p[2 * k + 1, k] -= h
    fd_re, fd_im = np.empty((24, n, 6, 3)), np.empty((24, n, 6, 3))
    fd_bufs = [_buf(fd_p), _buf(fd_re), _buf(fd_im)]

    def frf():
        lib.twst6_frf(p_buf, n, w_buf, bufs[0], bufs[1])

    def frf_dp():
        lib.twst6_frf_dp_n(p_buf, n, w_buf, bufs[2], bufs[3])

    def central_differences():
        lib.twst6_frf_batch(24, fd_bufs[0], n, w_buf, fd_bufs[1], fd_bufs[2])

    t_frf, t_dp, t_fd = best_of([frf, frf_dp, central_differences])
    print(f"3. full parameter Jacobian dH/dp (12 parameters x 6 x 3), {n} frequency points:")
    print(f"   twst6_frf_dp    {t_dp / n * 1e9:8.1f} ns per point = {t_dp / t_frf:5.2f}x one twst6_frf point   "
          "[target <= 6x]")
    print(f"   central differences (24 FRF evaluations) {t_fd / n * 1e9:8.1f} ns per point = "
          f"{t_fd / t_frf:5.2f}x")


if __name__ == "__main__":
    print(f"twst benchmarks — {time.strftime('%Y-%m-%d %H:%M')}, one run, best of interleaved repeats\n")
    derivation_time()
    frf_throughput()
    jacobian_cost()
