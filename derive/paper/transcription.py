"""The paper's printed equations as data: the verbatim LaTeX (from
``printed_equations.tex``), the symbol table each equation is read with, and
the few typesetting repairs that must be made before a printed equation can
be read at all (each one named, justified, and required to match exactly once).

The paper reuses letters with new meanings between sections (alpha is pitch in
eqs. (1)-(6) and a frequency ratio in eq. (20); k1, k2, x3, x4 change meaning
in section 2.2), so each group of equations has its own table.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import sympy as sp

from ..derivation.energies import accel_symbol, rate_symbol
from ..model import twst2, twst6
from .latex import LatexError, check_balanced, normalise, parse, split_numbered

PRINTED_FILE = Path(__file__).with_name("printed_equations.tex")


def _coordinate_symbols(model, latex_names: dict) -> dict:
    """LaTeX names of a model's coordinates, rates and accelerations."""
    table = {}
    for c in model.coordinates:
        tex = latex_names.get(c.name, c.latex)
        base, _, sub = tex.partition("_")
        sub = "_" + sub if sub else ""
        table[tex] = c.symbol
        table[rf"\dot{{{base}}}{sub}"] = rate_symbol(c.name)
        table[rf"\ddot{{{base}}}{sub}"] = accel_symbol(c.name)
    return table


def _params(model, names: dict) -> dict:
    return {tex: next(p.symbol for p in model.parameters if p.symbol.name == name) for tex, name in names.items()}


# -- shared free symbols of the later sections (not model parameters)
t, w, F = sp.symbols("t w F", real=True)
omega = sp.Symbol("omega", positive=True)
H, L, v = sp.symbols("H L v", positive=True)
x = sp.Symbol("x", real=True)
X1, X2, X3, X4 = sp.symbols("X1 X2 X3 X4", real=True)
phi1, phi2, phi4, phi5 = sp.symbols("phi1 phi2 phi4 phi5", real=True)
eps, omega1, omega2, ratio, gamma, xi = sp.symbols("epsilon omega1 omega2 alpha_r gamma xi", positive=True)
w1, w2, mu, tau, eta = sp.symbols("w1 w2 mu tau eta", real=True)

SIX_DOF = {
    **_coordinate_symbols(twst6.MODEL, {}),
    **{r.latex: r.symbol for r in twst6.MODEL.road_inputs},
    **_params(twst6.MODEL, {"m_1": "m1", "m_2": "m2", "I_{xx}": "Ixx", "I_{yy}": "Iyy", "k_1": "k1",
                            "k_2": "k2", "k_3": "k3", "c_1": "c1", "c_2": "c2", "L_1": "L1",
                            "L_2": "L2", "b": "b"}),
}

TWO_DOF = {
    **_coordinate_symbols(twst2.MODEL, {}),
    # the paper prints the 2-DOF damper as c1 in eqs. (7)-(9): it is the model's c
    **_params(twst2.MODEL, {"m_1": "m1", "m_2": "m2", "k_1": "k1", "k_2": "k2", "c_1": "c"}),
    "F": F, "w": w, "t": t,
}

STEADY_STATE = {
    "x_1": twst2.MODEL.coordinate("x1").symbol, "x_2": twst2.MODEL.coordinate("x2").symbol,
    "x_3": twst2.MODEL.road_inputs[0].symbol, "x_4": sp.Symbol("x4_rel", real=True),
    "X_1": X1, "X_2": X2, "X_3": X3, "X_4": X4, r"\omega": omega, "t": t,
    r"\phi_1": phi1, r"\phi_2": phi2, r"\varphi_1": phi1, r"\varphi_2": phi2,
    r"\varphi_4": phi4, r"\varphi_5": phi5, r"\mu": mu, r"\tau": tau, r"\eta": eta,
}

BUMP = {"x": x, "H": H, "L": L, "v": v, r"\omega": omega, "t": t}

NONDIM = {
    r"\epsilon": eps, r"\omega_1": omega1, r"\omega_2": omega2, r"\alpha": ratio, r"\gamma": gamma,
    r"\xi": xi, r"\omega": omega, "w_1": w1, "w_2": w2, r"\mu": mu, r"\tau": tau, r"\eta": eta,
    **_params(twst2.MODEL, {"m_1": "m1", "m_2": "m2", "k_1": "k1", "k_2": "k2", "c": "c"}),
}

GROUPS = (
    (range(1, 7), SIX_DOF),
    (range(7, 10), TWO_DOF),
    (range(10, 13), BUMP),
    (range(13, 17), STEADY_STATE),
    (range(17, 28), NONDIM),
    (range(28, 32), STEADY_STATE),
)


@dataclass(frozen=True)
class Repair:
    equation: str
    old: str
    new: str
    why: str


REPAIRS = (
    Repair("3", r"L_1 \dot{\alpha}) \\" + "\n" + r" & ) - L_2 c_2", r"L_1 \dot{\alpha}) \\" + "\n" + r" & - L_2 c_2",
           "eq. (3) has an unmatched ')' at the start of its fourth printed line (a typesetting slip: "
           "the term before it is already closed)"),
)


@dataclass(frozen=True)
class PrintedEquation:
    id: str
    latex: str  # verbatim, as printed
    normalised: str
    sides: tuple  # SymPy value of each side of the (chain) equation
    units: tuple
    repairs: tuple  # Repair applied


def symbols_for(eq_id: str) -> dict:
    n = int(eq_id)
    for numbers, table in GROUPS:
        if n in numbers:
            return table
    raise LatexError(f"eq. ({eq_id}): no symbol table")


_printed_file = [PRINTED_FILE]


def use_printed_file(path: Path) -> None:
    """Read the printed equations from another transcription file (for checking
    an edited transcription); every later read uses it."""
    if not Path(path).is_file():
        raise LatexError(f"transcription file {path} not found")
    _printed_file[0] = Path(path)
    printed_equations.cache_clear()


def displays(text: str = None) -> list:
    text = _printed_file[0].read_text(encoding="utf-8") if text is None else text
    return re.findall(r"\$\$(.*?)\$\$", text, re.S)


def read_equation(eq_id: str, latex: str, symbols: dict = None) -> PrintedEquation:
    """Normalise, repair and parse one printed equation."""
    where = f"eq. ({eq_id})"
    repaired, applied = latex, []
    for r in REPAIRS:
        if r.equation == eq_id:
            if repaired.count(r.old) != 1:
                raise LatexError(f"{where}: repair {r.why!r} does not match exactly once")
            repaired = repaired.replace(r.old, r.new)
            applied.append(r)
    norm, units = normalise(repaired)
    check_balanced(norm, where)
    sides = parse(norm, symbols if symbols is not None else symbols_for(eq_id), where)
    if len(sides) < 2:
        raise LatexError(f"{where}: not an equation (no '=')")
    return PrintedEquation(eq_id, latex, norm, tuple(sides), tuple(units), tuple(applied))


@lru_cache(maxsize=None)
def printed_equations() -> dict:
    """Every numbered equation of the paper, read: ``{"1": PrintedEquation, ...}``."""
    out = {}
    for display in displays():
        for number, latex in split_numbered(display):
            if number in out:
                raise LatexError(f"eq. ({number}) printed twice")
            out[number] = read_equation(number, latex)
    missing = [str(n) for n in range(1, 32) if str(n) not in out]
    if missing:
        raise LatexError(f"equations not found in the transcription: {', '.join(missing)}")
    return out
