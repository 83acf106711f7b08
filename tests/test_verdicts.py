"""Every numbered equation gets its verdict, and the checks behind the
verdicts can fail: a printed equation changed by one sign is caught."""
import cmath
import json
import math
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp

from derive.paper import checks
from derive.paper import transcription as tr
from conftest import ROOT


@pytest.fixture(scope="module")
def verdicts():
    return {v.id: v for v in checks.verdicts()}


@pytest.mark.parametrize("eq_id", [str(n) for n in range(1, 32)])
def test_each_equation_has_its_expected_verdict(verdicts, eq_id):
    v = verdicts[eq_id]
    assert v.status == checks.EXPECTED[eq_id], v.detail
    assert v.detail


def _mutated(eq_id, old, new):
    latex = dict(p for d in tr.displays() for p in tr.split_numbered(d))[eq_id]
    assert latex.count(old) >= 1
    return tr.read_equation(eq_id, latex.replace(old, new, 1))


@pytest.mark.parametrize("eq_id, old, new", [
    ("1", "+ k_1(x_1", "- k_1(x_1"),
    ("2", r"b\theta - \\", r"2b\theta - \\"),
    ("6", "k_3(x_4 - y_3)", "k_3(x_4 - y_2)"),
    ("7", r"c_1(\dot{x}_1", r"c_1(\dot{x}_2"),
    ("9", r"k_1 + k_2 \end", r"k_2 \end"),
    ("23", r"(\gamma^2 \alpha^2 - 1)", r"(\gamma^2 \alpha^2 + 1)"),
    ("25", r"4\xi^2", r"2\xi^2"),
    ("27", r"\gamma^4", r"\gamma^2"),
])
def test_a_wrong_printed_equation_is_a_mismatch(eq_id, old, new):
    status, _, _ = checks._CHECKS[eq_id](_mutated(eq_id, old, new))
    assert status == "mismatch"


def _independent_corner(m1, m2, k1, k2, c, w):
    """The 2-DOF rear corner solved here from Newton's law, not from derive/."""
    Z = np.array([[k1 - w ** 2 * m1 + 1j * w * c, -(k1 + 1j * w * c)],
                  [-(k1 + 1j * w * c), k1 + k2 - w ** 2 * m2 + 1j * w * c]])
    x = np.linalg.solve(Z, np.array([0.0, k2]))
    return x[0], x[1]


def test_printed_amplitude_ratios_match_an_independent_solution():
    eqs = tr.printed_equations()
    subs = {}
    for n in range(17, 25):
        subs[eqs[str(n)].sides[0]] = eqs[str(n)].sides[1]
    rng = np.random.default_rng(7)
    for _ in range(5):
        m1, m2, k1, k2, c, w = rng.uniform([100, 6, 3e4, 1.5e5, 500, 5], [260, 14, 9e4, 3.5e5, 4000, 30])
        point = {sp.Symbol("m1", positive=True): m1, sp.Symbol("m2", positive=True): m2,
                 sp.Symbol("k1", positive=True): k1, sp.Symbol("k2", positive=True): k2,
                 sp.Symbol("c", positive=True): c, tr.omega: w}
        values = {}
        for key, expr in subs.items():  # (17)-(24) in order, each using the earlier ones
            values[key] = float(expr.subs(values).subs(point))
        X1, X2 = _independent_corner(m1, m2, k1, k2, c, w)
        for eq_id, expected in (("25", abs(X1)), ("26", abs(X2)), ("27", abs(X1 - X2))):
            squared = float(eqs[eq_id].sides[1].subs(values).subs(point))
            assert math.isclose(math.sqrt(squared), expected, rel_tol=1e-12)


def test_eq12_recomputed(verdicts):
    omega = 2 * math.pi * (50 / 3.6) / 4.8
    assert round(omega, 2) == 18.18
    assert f"{omega:.6f}" in verdicts["12"].detail


def test_eq29_phase_is_shown_wrong_with_an_independent_phase(verdicts):
    worst = (-1.0, None)
    for k1 in (44100, 48000, 49800, 50400, 68600):
        for m1 in (114.7, 131.7, 160.7, 190.2, 219.7):
            for m2 in (7, 10.3):
                for w in (15.95, 18.18):
                    X1, _ = _independent_corner(m1, m2, k1, 250490, 2207.5, w)
                    lag = -math.degrees(cmath.phase(X1))
                    wrong = math.degrees(math.acos(1 / abs(X1)))
                    worst = max(worst, (abs(wrong - lag), lag))
    assert worst[0] > 30  # (29) is off by tens of degrees somewhere on the paper's own grid
    assert f"true lag = {worst[1]:.2f} deg" in verdicts["29"].detail


def _run(*args):
    return subprocess.run([sys.executable, "-m", "derive", *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=300)


def test_cli_json_lists_every_equation():
    r = _run("check", "--json")
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    assert [e["id"] for e in data["equations"]] == [str(n) for n in range(1, 32)]
    assert {e["status"] for e in data["equations"]} <= {"confirmed", "erratum", "definition", "not-checkable"}
    assert all(set(e) == {"id", "status", "detail"} for e in data["equations"])


def test_cli_bad_transcription_is_one_line_exit_2(tmp_path):
    bad = tmp_path / "printed.tex"
    text = tr.PRINTED_FILE.read_text(encoding="utf-8").replace(r"m_1 \ddot{x}_1 + k_1(x_1 - x_2) + c_1",
                                                               r"m_1 \ddot{x}_1 + q_1(x_1 - x_2) + c_1")
    bad.write_text(text, encoding="utf-8")
    r = _run("check", "--printed", str(bad))
    assert r.returncode == 2
    assert r.stderr.strip().count("\n") == 0 and "Traceback" not in r.stderr
    assert "eq. (7)" in r.stderr and "q_1" in r.stderr


def test_cli_mismatch_exits_1(tmp_path):
    bad = tmp_path / "printed.tex"
    text = tr.PRINTED_FILE.read_text(encoding="utf-8").replace(r"m_1 \ddot{x}_1 + k_1(x_1 - x_2) + c_1",
                                                               r"m_1 \ddot{x}_1 + k_2(x_1 - x_2) + c_1")
    bad.write_text(text, encoding="utf-8")
    r = _run("check", "--printed", str(bad))
    assert r.returncode == 1
    assert "MISMATCH" in r.stdout
