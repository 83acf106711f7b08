"""The kernels generated for each model: one straight-line program each, with
its outputs laid out as flat row-major arrays.  Both back ends (C and CasADi)
are written from these, so they compute the same expressions.

Kernel names say quantity and derivative, acados-style:
``mck``, ``mck_dp``, ``ss``, ``frf`` (paper outputs), ``frf_dp``, ``frf_out``
(every output), and for the 2-DOF model ``tf`` and ``ratios``.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from ..derivation.lagrange import Derived, derive
from ..derivation.outputs import outputs, paper_outputs
from ..derivation.transfer import omega as tf_omega
from ..derivation.transfer import two_dof_transfer
from . import structured
from .program import Program

omega = structured.omega


@dataclass(frozen=True)
class Array:
    name: str
    shape: tuple  # row-major
    values: tuple  # flat, row-major; SymPy expressions over p, omega and program temporaries
    doc: str


@dataclass(frozen=True)
class Kernel:
    model: str
    name: str
    uses_omega: bool
    arrays: tuple  # Array
    program: Program
    doc: str

    @property
    def outputs(self) -> list:
        return [v for a in self.arrays for v in a.values]

    @property
    def ops_after(self) -> int:
        return self.program.operation_count(self.outputs)

    @property
    def ops_before(self) -> int:
        return self.program.expanded_operation_count(self.outputs)


def _kernel(model, name, arrays, program, doc):
    arrays = tuple(arrays)
    flat = [v for a in arrays for v in a.values]
    program = program.used(flat)
    uses = omega in set().union(*(sp.sympify(v).free_symbols for v in flat)) or any(
        omega in e.free_symbols for _, e in program.assignments)
    return Kernel(model, name, uses, arrays, program, doc)


def _flat(matrix) -> tuple:
    return tuple(sp.sympify(x) for x in matrix)


def _mck(d: Derived):
    P = Program()
    lets = lambda M: tuple(P.let(x) for x in M)  # noqa: E731
    n, r = d.M.shape[0], d.B.shape[1]
    return _kernel(d.model.name, "mck", [
        Array("M", (n, n), lets(d.M), "mass matrix"),
        Array("C", (n, n), lets(d.C), "damping matrix"),
        Array("K", (n, n), lets(d.K), "stiffness matrix"),
        Array("B", (n, r), lets(d.B), "road-input matrix: M q'' + C q' + K q = B y"),
    ], P, "M, C, K and B of M q'' + C q' + K q = B y.")


def _mck_dp(d: Derived):
    P = Program()
    p = d.model.p
    arrays = []
    for name, M in (("M", d.M), ("C", d.C), ("K", d.K), ("B", d.B)):
        vals = tuple(P.let(sp.diff(M[i, j], pk)) for i in range(M.shape[0]) for j in range(M.shape[1]) for pk in p)
        arrays.append(Array("d" + name, (M.shape[0], M.shape[1], len(p)), vals, f"d{name}/dp, parameter index last"))
    return _kernel(d.model.name, "mck_dp", arrays, P, "Exact parameter sensitivities of M, C, K, B.")


def state_space(d: Derived):
    """x = (q, q'): x' = A x + B y, out = C x + D y, with the outputs of
    ``derivation.outputs``."""
    if any(v != 0 for v in d.Bd):
        raise NotImplementedError("state space with road-rate input (tyre damping)")
    n = d.M.shape[0]
    Minv = d.M.inv()
    A = sp.zeros(2 * n, 2 * n)
    A[:n, n:] = sp.eye(n)
    A[n:, :n] = -Minv * d.K
    A[n:, n:] = -Minv * d.C
    B = sp.zeros(2 * n, d.B.shape[1])
    B[n:, :] = Minv * d.B
    outs = outputs(d)
    C = sp.zeros(len(outs), 2 * n)
    D = sp.zeros(len(outs), d.B.shape[1])
    for i, o in enumerate(outs):
        C[i, :n] = sp.Matrix([o.c])
        D[i, :] = sp.Matrix([o.d])
    return A.applyfunc(sp.expand), B.applyfunc(sp.expand), C, D


def _ss(d: Derived):
    P = Program()
    A, B, C, D = state_space(d)
    lets = lambda M: tuple(P.let(x) for x in M)  # noqa: E731
    return _kernel(d.model.name, "ss", [
        Array("A", A.shape, lets(A), "state matrix, x = (q, q')"),
        Array("B", B.shape, lets(B), "input matrix (road displacements)"),
        Array("C", C.shape, lets(C), "output matrix"),
        Array("D", D.shape, lets(D), "feedthrough matrix"),
    ], P, "State space x' = A x + B y, out = C x + D y; outputs as TWSTn_OUT_*.")


def _rows(outs):
    return [(o.c, o.d) for o in outs]


def _frf_arrays(H, n_in):
    n_out = len(H)
    return [Array("re", (n_out, n_in), tuple(H[i][k].re for i in range(n_out) for k in range(n_in)), "real part"),
            Array("im", (n_out, n_in), tuple(H[i][k].im for i in range(n_out) for k in range(n_in)), "imaginary part")]


def _frf(d: Derived, name: str, outs, doc: str):
    P, H = structured.frf(d, _rows(outs))
    return _kernel(d.model.name, name, _frf_arrays(H, d.B.shape[1]), P, doc)


def _frf_dp(d: Derived):
    outs = paper_outputs(d)
    P, dH = structured.frf_sensitivity(d, _rows(outs))
    p = d.model.p
    n_out, n_in = len(outs), d.B.shape[1]
    re = tuple(dH[pk][i][k].re for i in range(n_out) for k in range(n_in) for pk in p)
    im = tuple(dH[pk][i][k].im for i in range(n_out) for k in range(n_in) for pk in p)
    return _kernel(d.model.name, "frf_dp", [
        Array("dre", (n_out, n_in, len(p)), re, "d Re H / dp, parameter index last"),
        Array("dim", (n_out, n_in, len(p)), im, "d Im H / dp, parameter index last"),
    ], P, "Exact dH(jw)/dp by rank-one element updates (see derive/codegen/structured.py).")


TF_NUM_LEN = 3
TF_DEN_LEN = 5


def _tf(d: Derived):
    P = Program()
    tfs = two_dof_transfer(d)
    num, den = [], None
    for name in ("x1", "x2", "x1 - x2"):
        n_c, d_c = tfs[name].coefficients()
        if len(n_c) > TF_NUM_LEN or len(d_c) != TF_DEN_LEN:
            raise ValueError("2-DOF transfer function degrees changed")
        num += [sp.Integer(0)] * (TF_NUM_LEN - len(n_c)) + list(n_c)
        den = d_c
    return _kernel(d.model.name, "tf", [
        Array("num", (3, TF_NUM_LEN), tuple(P.let(x) for x in num), "numerators of X1/X3, X2/X3, (X1-X2)/X3, highest power of s first"),
        Array("den", (TF_DEN_LEN,), tuple(P.let(x) for x in den), "common denominator, highest power of s first"),
    ], P, "Transfer-function coefficients in s of the 2-DOF model.")


def _ratios(d: Derived):
    P = Program()
    tfs = two_dof_transfer(d)
    vals = []
    for name in ("x1", "x2", "x1 - x2"):
        m2 = tfs[name].magnitude_squared().subs(tf_omega, omega)
        num, den = sp.fraction(sp.together(m2))
        vals.append(sp.sqrt(P.let(sp.expand(num))) / sp.sqrt(P.let(sp.expand(den))))
    return _kernel(d.model.name, "ratios", [
        Array("ratio", (3,), tuple(vals), "mu, tau, eta of eqs. (25)-(27)"),
    ], P, "Amplitude ratios mu = |X1/X3|, tau = |X2/X3|, eta = |(X1-X2)/X3| (eqs. (25)-(27)).")


@lru_cache(maxsize=None)
def kernels(model_name: str) -> tuple:
    d = derive(model_name)
    ks = [_mck(d), _mck_dp(d), _ss(d),
          _frf(d, "frf", paper_outputs(d), "Frequency response of the paper's outputs to each road input."),
          _frf(d, "frf_out", outputs(d), "Frequency response of every output (TWSTn_OUT_*) to each road input."),
          _frf_dp(d)]
    if model_name == "twst2":
        ks += [_tf(d), _ratios(d)]
    return tuple(ks)
