"""The printed equations: stored verbatim, normalised and parsed by a
documented grammar that reads every stored equation and rejects bad input."""
import re

import pytest
import sympy as sp

from derive.paper import latex as L
from derive.paper import transcription as tr
from conftest import PAPER


def test_every_stored_display_stands_verbatim_in_the_paper():
    if not PAPER.exists():
        pytest.skip(f"paper not at {PAPER}")
    paper = PAPER.read_text(encoding="utf-8")
    stored = tr.displays()
    assert len(stored) == len(re.findall(r"\$\$(.*?)\$\$", paper, re.S))
    for block in stored:
        assert "$$" + block + "$$" in paper


def test_all_31_equations_are_read():
    eqs = tr.printed_equations()
    assert sorted(eqs, key=int) == [str(n) for n in range(1, 32)]


@pytest.mark.parametrize("eq_id", [str(n) for n in range(1, 32)])
def test_each_equation_parses_to_sympy(eq_id):
    eq = tr.printed_equations()[eq_id]
    assert len(eq.sides) >= 2
    for side in eq.sides:
        assert isinstance(side, (sp.Basic, sp.MatrixBase))


def test_normalisation_keeps_matrix_layout_and_drops_line_layout():
    s, units = L.normalise(r"& a + \\ & b \begin{bmatrix} 1 & 2 \\ 3 & 4 \end{bmatrix} \left( c \right) = 1 \text{ m/s}")
    assert s == r"a + b \begin{bmatrix} 1 & 2 \\ 3 & 4 \end{bmatrix} ( c ) = 1"
    assert units == ["m/s"]


def test_split_numbered_by_quad_and_tag():
    parts = L.split_numbered(r"a = b \quad (7) \\ c = d \tag{8}")
    assert [n for n, _ in parts] == ["7", "8"]
    with pytest.raises(L.LatexError, match="no equation number"):
        L.split_numbered("a = b")
    with pytest.raises(L.LatexError, match="after the last equation number"):
        L.split_numbered(r"a = b \quad (1) c")


SYMS = {"k_1": sp.Symbol("k1"), "x_1": sp.Symbol("x1"), "x_2": sp.Symbol("x2"), "w": sp.Symbol("w"),
        "t": sp.Symbol("t"), "F": sp.Symbol("F"), r"\dot{x}_1": sp.Symbol("x1_d"), r"\gamma": sp.Symbol("gamma")}


def read(s):
    return L.parse(L.normalise(s)[0], SYMS, "test")


def test_juxtaposition_before_parenthesis_is_a_product():
    k1, x1, x2 = sp.symbols("k1 x1 x2")
    assert read("k_1(x_1 - x_2) = 0")[0] == k1 * (x1 - x2)


def test_function_without_parentheses_takes_the_following_product():
    F, w, t = sp.symbols("F w t")
    assert read(r"F \sin wt = 0")[0] == F * sp.sin(w * t)


def test_decimals_are_exact_and_chains_keep_every_side():
    sides = read(r"x_1 = \frac{50}{3.6} = 13.8")
    assert sides[1] == sp.Rational(125, 9) and sides[2] == sp.Rational(69, 5)


def test_dots_and_powers():
    g, x1d = sp.symbols("gamma x1_d")
    assert read(r"\gamma^2(\gamma^{2} - 1) = \dot{x}_1")[0] == g ** 2 * (g ** 2 - 1)
    assert read(r"\gamma^2 = \dot{x}_1")[1] == x1d


@pytest.mark.parametrize("bad, message", [
    (r"k_1(x_1 - x_2 = 0", "unclosed '('"),
    (r"k_1 x_1) = 0", "unmatched ')'"),
    (r"k_1 x_1 = 0 = (", "unclosed '('"),
    (r"k_1 x_1 = 0 \cdot", "unexpected end"),
    (r"q_1 = 0", "unknown symbol 'q_1'"),
    (r"\frac{x_1} = 0", "expected"),
    (r"\sinh x_1 = 0", "unsupported command"),
    (r"x_1 = 0 ;", "unexpected character"),
    (r"\begin{bmatrix} x_1 & x_2 \\ x_1 \end{bmatrix} = 0", "ragged"),
    (r"x_1 + = 0", "unexpected"),
    (r"x_1", "not an equation"),
])
def test_malformed_input_is_rejected_with_a_clear_message(bad, message):
    with pytest.raises(L.LatexError, match=re.escape(message)) as err:
        tr.read_equation("7", bad, SYMS)
    assert "eq. (7)" in str(err.value) or message in str(err.value)


def test_eq3_needs_its_typesetting_repair_and_the_repair_is_exact():
    block = tr.displays()[0]
    latex3 = dict(L.split_numbered(block))["3"]
    with pytest.raises(L.LatexError, match=r"eq\. \(3\): unmatched '\)'"):
        L.check_balanced(L.normalise(latex3)[0], "eq. (3)")
    eq = tr.read_equation("3", latex3)
    assert [r.equation for r in eq.repairs] == ["3"]
    with pytest.raises(L.LatexError, match="does not match exactly once"):
        tr.read_equation("3", latex3.replace(") - L_2 c_2", "- L_2 c_2", 1))


def test_alpha_means_pitch_in_eq1_and_a_ratio_in_eq20():
    eqs = tr.printed_equations()
    assert sp.Symbol("alpha", real=True) in eqs["1"].sides[0].free_symbols
    assert eqs["20"].sides[0] == tr.ratio
