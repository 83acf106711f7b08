"""NumPy front end of the compiled generated C (twst._twst_c, built by cffi).

Arrays in, arrays out, no Python loop per frequency point: each call hands
whole arrays to one C function.  Shapes follow python-control where the same
thing is offered: responses are indexed [..., frequency, output, input].
"""
from __future__ import annotations

import numpy as np

from . import info
from ._twst_c import ffi, lib


class TwstError(ValueError):
    """Bad input to a compiled model function (the C returned an error code)."""


def _buf(a: np.ndarray):
    return ffi.from_buffer("double[]", a)


def _out(*shape) -> np.ndarray:
    return np.empty(shape, dtype=np.float64)


class CompiledModel:
    def __init__(self, name: str):
        self.name = name
        self.info = info.model(name)
        self.parameter_names = [p["name"] for p in self.info["parameters"]]
        self.np = len(self.parameter_names)
        self.nq = len(self.info["coordinates"])
        self.ny = len(self.info["road_inputs"])
        self.output_names = [o["name"] for o in self.info["outputs"]]
        self.frf_output_names = list(self.info["frf_outputs"])
        self.nout, self.nfrf = len(self.output_names), len(self.frf_output_names)

    # -- helpers
    def _fn(self, suffix):
        return getattr(lib, f"{self.name}_{suffix}")

    def _check(self, rc: int, p: np.ndarray) -> None:
        if rc == lib.TWST_OK:
            return
        why = ffi.string(lib.twst_strerror(rc)).decode()
        bad = self._culprit(p)
        raise TwstError(f"{self.name}: {why}{' (' + bad + ')' if bad else ''}")

    def _culprit(self, p: np.ndarray) -> str:
        for row in np.atleast_2d(p):
            for value, prm in zip(row, self.info["parameters"]):
                if not np.isfinite(value) or (prm["sign"] == "positive" and value <= 0) or value < 0:
                    return f"{prm['name']} = {float(value)!r}"
        return ""

    def params(self, p) -> np.ndarray:
        p = np.ascontiguousarray(p, dtype=np.float64)
        if p.shape[-1:] != (self.np,):
            raise TwstError(f"{self.name}: parameter vector needs {self.np} values "
                            f"({', '.join(self.parameter_names)}), got shape {p.shape}")
        return p

    @staticmethod
    def _omega(omega) -> np.ndarray:
        w = np.ascontiguousarray(np.atleast_1d(omega), dtype=np.float64)
        if w.ndim != 1:
            raise TwstError("omega must be a scalar or a 1-D array")
        return w

    # -- matrices
    def mck(self, p):
        p = self.params(p)
        n, r = self.nq, self.ny
        M, C, K, B = _out(n, n), _out(n, n), _out(n, n), _out(n, r)
        self._check(self._fn("mck")(_buf(p), _buf(M), _buf(C), _buf(K), _buf(B)), p)
        return M, C, K, B

    def mck_dp(self, p):
        p = self.params(p)
        n, r, k = self.nq, self.ny, self.np
        dM, dC, dK, dB = _out(n, n, k), _out(n, n, k), _out(n, n, k), _out(n, r, k)
        self._check(self._fn("mck_dp")(_buf(p), _buf(dM), _buf(dC), _buf(dK), _buf(dB)), p)
        return dM, dC, dK, dB

    def ss(self, p):
        p = self.params(p)
        nx = 2 * self.nq
        A, B, C, D = _out(nx, nx), _out(nx, self.ny), _out(self.nout, nx), _out(self.nout, self.ny)
        self._check(self._fn("ss")(_buf(p), _buf(A), _buf(B), _buf(C), _buf(D)), p)
        return A, B, C, D

    # -- frequency responses
    def frf(self, p, omega) -> np.ndarray:
        """Complex response of the paper's outputs, shape p.shape[:-1] + (n_omega, NFRF, NY)."""
        p = self.params(p)
        w = self._omega(omega)
        sets = p.reshape(-1, self.np)
        m = sets.shape[0]
        re, im = _out(m, w.size, self.nfrf, self.ny), _out(m, w.size, self.nfrf, self.ny)
        self._check(self._fn("frf_batch")(m, _buf(sets), w.size, _buf(w), _buf(re), _buf(im)), sets)
        return (re + 1j * im).reshape(p.shape[:-1] + (w.size, self.nfrf, self.ny))

    def frf_out(self, p, omega) -> np.ndarray:
        """Complex response of every output (``output_names``), shape
        p.shape[:-1] + (n_omega, NOUT, NY)."""
        p = self.params(p)
        w = self._omega(omega)
        sets = p.reshape(-1, self.np)
        m = sets.shape[0]
        re, im = _out(m, w.size, self.nout, self.ny), _out(m, w.size, self.nout, self.ny)
        self._check(self._fn("frf_out_batch")(m, _buf(sets), w.size, _buf(w), _buf(re), _buf(im)), sets)
        return (re + 1j * im).reshape(p.shape[:-1] + (w.size, self.nout, self.ny))

    def static_tyre_loads(self, p, g: float = 9.80665) -> np.ndarray:
        """Static load on each tyre [N], from the compiled matrices: gravity on
        every translational coordinate, q_s = K^-1 f, load = tyre-force output
        at q_s.  Shape p.shape[:-1] + (number of tyres,)."""
        p = self.params(p)
        translational = np.array([c["unit"] == "m" for c in self.info["coordinates"]], dtype=float)
        tyre_rows = [i for i, n in enumerate(self.output_names) if n.startswith("tyre_")]
        out = []
        for row in p.reshape(-1, self.np):
            M, _, K, _ = self.mck(row)
            _, _, C, _ = self.ss(row)
            q_static = np.linalg.solve(K, -g * M @ translational)
            out.append(C[tyre_rows, : self.nq] @ q_static)
        return np.array(out).reshape(p.shape[:-1] + (len(tyre_rows),))

    def frf_dp(self, p, omega) -> np.ndarray:
        """Exact dH/dp, shape (n_omega, NFRF, NY, NP)."""
        p = self.params(p)
        w = self._omega(omega)
        shape = (w.size, self.nfrf, self.ny, self.np)
        dre, dim = _out(*shape), _out(*shape)
        self._check(self._fn("frf_dp_n")(_buf(p), w.size, _buf(w), _buf(dre), _buf(dim)), p)
        return dre + 1j * dim

    def frequency_response(self, p, omega):
        """python-control style: (magnitude, phase [rad]) arrays shaped (NFRF, NY, n_omega)."""
        h = np.moveaxis(self.frf(p, omega), 0, -1)
        return np.abs(h), np.angle(h)


class RearCorner(CompiledModel):
    """The 2-DOF model adds transfer-function coefficients and the paper's amplitude ratios."""

    def tf(self, p):
        p = self.params(p)
        num, den = _out(3, lib.TWST2_TF_NUM), _out(lib.TWST2_TF_DEN)
        self._check(lib.twst2_tf(_buf(p), _buf(num), _buf(den)), p)
        return num, den

    def ratios(self, p, omega) -> np.ndarray:
        """(mu, tau, eta) of eqs. (25)-(27), shape (n_omega, 3)."""
        p = self.params(p)
        w = self._omega(omega)
        out = _out(w.size, 3)
        self._check(lib.twst2_ratios(_buf(p), w.size, _buf(w), _buf(out)), p)
        return out


TWST6 = CompiledModel("twst6")
TWST2 = RearCorner("twst2")
MODELS = {"twst6": TWST6, "twst2": TWST2}
