"""The paper's notation for the symbols of the models, for LaTeX output."""
import sympy as sp


def latex_names(model) -> dict:
    """How the paper writes each symbol: m1 -> m_1, Ixx -> I_{xx}, alpha_d -> \\dot{\\alpha}."""
    names = {}
    for prm in model.parameters:
        n = prm.symbol.name
        names[prm.symbol] = n[0] + (f"_{{{n[1:]}}}" if len(n) > 1 else "")
    for c in list(model.coordinates) + list(model.road_inputs):
        base, _, sub = c.latex.partition("_")
        sub = f"_{sub}" if sub else ""
        names[sp.Symbol(c.name, real=True)] = c.latex
        names[sp.Symbol(c.name + "_d", real=True)] = rf"\dot{{{base}}}{sub}"
        names[sp.Symbol(c.name + "_dd", real=True)] = rf"\ddot{{{base}}}{sub}"
    return names


def latex(expr, model) -> str:
    return sp.latex(expr, symbol_names=latex_names(model))
