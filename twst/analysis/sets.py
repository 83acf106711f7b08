"""The parameter sets of a parameter file's table, for any compiled model
(linear or nonlinear): every combination of its lists, as ``twst sweep``
expands them (``twst.analysis.sweep.parameter_grid``: the last parameter
fastest), the names of the parameters that differ between sets, and a label
telling each set apart.  Written once, for every command and study."""
from __future__ import annotations

import math

from ..io import params
from .sweep import parameter_grid


def _is_nonlinear(model) -> bool:
    return model.name in params.NONLINEAR_TABLES.values()


def table_values(model, ps, needed_by: str | None = None) -> dict:
    """name -> list of values of ``model``'s table; for a nonlinear model every
    one of its parameters is required (a missing one is one ParamError line
    naming the file, the key and ``needed_by``)."""
    table = params.table_of(model.name)
    if _is_nonlinear(model):
        return ps.nonlinear(table, needed_by or f"model {model.name}")
    return ps.values(table)


def count(model, ps, needed_by: str | None = None) -> int:
    """How many parameter sets the table expands to, without expanding it."""
    values = table_values(model, ps, needed_by)
    return math.prod(len(values[n]) for n in model.parameter_names)


def parameter_sets(model, ps, needed_by: str | None = None) -> tuple:
    """Every parameter set of the file's table for ``model``: (sets [S, NP],
    every value checked; names of the parameters that vary between sets)."""
    values = table_values(model, ps, needed_by)
    _, sets = parameter_grid(values, model.parameter_names)
    return model.params(sets), [n for n in model.parameter_names if len(values[n]) > 1]


def set_label(model, p, varied) -> str:
    """What tells this set apart from the others, e.g. 'k1 = 48,000 N/m, m1 = 150 kg'."""
    units = {q["name"]: q["unit"] for q in model.parameters}
    return ", ".join(f"{n} = {p[model.index(n)]:,.6g} {units[n]}" for n in varied) or "one parameter set"
