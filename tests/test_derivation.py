"""The derivation itself: kinematics, energies, Lagrange's equations, matrices."""
import sympy as sp

from derive.derivation.energies import elements
from derive.derivation.kinematics import exact_vertical_displacement, vertical_displacement
from derive.derivation.lagrange import derive, hessian_matrices
from derive.model import MODELS, twst2, twst6


def test_strut_tops_follow_from_rotation_not_a_formula():
    m = twst6.MODEL
    th, al, x1 = (m.coordinate(n).symbol for n in ("theta", "alpha", "x1"))
    tops = {s.name: vertical_displacement(m, s.top) for s in m.struts}
    assert sp.expand(tops["front"] - (x1 + twst6.L1 * al)) == 0
    assert sp.expand(tops["rear_left"] - (x1 + twst6.b * th - twst6.L2 * al)) == 0
    assert sp.expand(tops["rear_right"] - (x1 - twst6.b * th - twst6.L2 * al)) == 0
    # the exact displacement differs only at second order in the angles
    exact = exact_vertical_displacement(m, m.struts[1].top)
    eps = sp.Symbol("eps")
    series = sp.series(exact.subs({th: eps * th, al: eps * al, x1: eps * x1}), eps, 0, 2).removeO()
    assert sp.expand(series.subs(eps, 1) - tops["rear_left"]) == 0
    assert sp.simplify(exact - tops["rear_left"]) != 0


def test_equations_are_the_matrices():
    for name in MODELS:
        d = derive(name)
        q, qd, qdd = (sp.Matrix(v) for v in (d.q, d.qd, d.qdd))
        y = sp.Matrix(d.model.y)
        rebuilt = d.M * qdd + d.C * qd + d.K * q - d.B * y
        assert sp.expand(rebuilt - sp.Matrix(d.equations)) == sp.zeros(len(d.q), 1)


def test_two_routes_to_the_matrices_agree():
    for name in MODELS:
        d = derive(name)
        M, C, K = hessian_matrices(d)
        assert (M - d.M).is_zero_matrix and (C - d.C).is_zero_matrix and (K - d.K).is_zero_matrix


def test_matrices_symmetric():
    for name in MODELS:
        d = derive(name)
        for A in (d.M, d.C, d.K):
            assert (A - A.T).is_zero_matrix


def test_mass_and_stiffness_positive_definite_for_physical_parameters():
    for name in MODELS:
        d = derive(name)
        # M is diagonal with positive symbols
        assert d.M.is_diagonal() and all(sp.ask(sp.Q.positive(d.M[i, i])) for i in range(len(d.q)))
        # K = G^T diag(k) G with every k > 0: positive definite iff G has full column rank
        els = elements(d.model)
        G = sp.Matrix([list(e.g) for e in els])
        assert G.shape[0] >= G.shape[1]
        minor = sp.factor((G.T * G).det())
        assert minor.is_positive, minor  # for positive lengths


def test_roll_decouples_from_heave_and_pitch():
    d = derive("twst6")
    i_th = [c.name for c in d.model.coordinates].index("theta")
    for j, c in enumerate(d.model.coordinates):
        if c.name in ("x1", "alpha", "x2"):
            assert d.K[i_th, j] == 0 and d.C[i_th, j] == 0 and d.M[i_th, j] == 0


def test_renaming_turns_the_6dof_rear_wheel_into_the_2dof_wheel():
    """Eq. (5) with roll and pitch neglected, renamed by twst2.RENAMING, is eq. (8)."""
    six = derive("twst6")
    two = derive("twst2")
    wheel_eq = six.equations[[c.name for c in six.model.coordinates].index("x3")]
    frozen = wheel_eq.subs({sp.Symbol(n, real=True): 0 for n in ("theta", "alpha", "theta_d", "alpha_d")})
    names6 = {s.name: s for s in wheel_eq.free_symbols}
    rename = {}
    for new, old, _ in twst2.RENAMING:
        if old in names6:
            rename[names6[old]] = next(s for s in two.equations[1].free_symbols | set(two.model.p) if s.name == new)
            for suffix in ("_d", "_dd"):
                if old + suffix in names6:
                    rename[names6[old + suffix]] = sp.Symbol(new + suffix, real=True)
    assert sp.expand(frozen.xreplace(rename) - two.equations[1]) == 0
