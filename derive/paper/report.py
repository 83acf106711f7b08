"""The verdict table in the three forms it is read in: a terminal table, the
JSON of ``twst check --json``, and ``generated/equations.md``."""
import json


from ..derivation.lagrange import derive
from ..model.twst2 import RENAMING
from .notation import latex

STATUSES = ("confirmed", "erratum", "definition", "not-checkable")


def table(verdicts) -> str:
    lines = [f"{'eq.':>4}  {'verdict':<13} detail"]
    for v in verdicts:
        flag = "" if v.agrees else f"  [MISMATCH: expected {v.expected}]"
        detail = v.detail if len(v.detail) <= 110 else v.detail[:107] + "..."
        lines.append(f"({v.id:>2})  {v.status:<13} {detail}{flag}")
    counts = {s: sum(v.status == s for v in verdicts) for s in STATUSES}
    bad = sum(not v.agrees for v in verdicts)
    plural = {"erratum": "errata", "definition": "definitions"}  # "confirmed" is its own plural
    lines.append(", ".join(f"{n} {s if n == 1 else plural.get(s, s)}" for s, n in counts.items() if n)
                 + (f"; {bad} MISMATCH" if bad else "; every equation has its expected verdict"))
    return "\n".join(lines)


def as_json(verdicts) -> dict:
    return {"equations": [{"id": v.id, "status": v.status, "detail": v.detail} for v in verdicts]}


def dumps(verdicts) -> str:
    return json.dumps(as_json(verdicts), indent=2, ensure_ascii=False) + "\n"


def _matrix_section(name) -> list:
    d = derive(name)
    out = [f"### {d.model.title}", "",
           "Coordinates: " + ", ".join(f"${c.latex}$ ({c.description})" for c in d.model.coordinates) + ".", ""]
    for label, A in (("M", d.M), ("C", d.C), ("K", d.K), ("B", d.B)):
        out += [f"$${label} = {latex(A, d.model)}$$", ""]
    return out


def markdown(verdicts, preamble: str) -> str:
    out = [preamble, "", "# The paper's equations, derived and checked", "",
           "Each numbered equation of the paper as printed (normalised LaTeX), the form derived by `derive/` "
           "from the model data (or the corrected form, for an erratum), and the verdict.", "",
           "## Renaming between the 6-DOF model and the 2-DOF rear corner", "",
           "| 2-DOF symbol | 6-DOF symbol | meaning |", "|---|---|---|"]
    out += [f"| `{a}` | `{b}` | {why} |" for a, b, why in RENAMING]
    out += ["", "## Derived matrices", "", "M q'' + C q' + K q = B y, coordinates from static equilibrium.", ""]
    out += _matrix_section("twst6") + _matrix_section("twst2")
    out += ["## Verdicts", ""]
    for v in verdicts:
        out += [f"### Eq. ({v.id}) — {v.status}", "", f"Printed: $${v.printed}$$", ""]
        if v.derived:
            out += [f"{'Corrected' if v.status == 'erratum' else 'Derived'}: $${v.derived}$$", ""]
        out += [v.detail, ""]
    return "\n".join(out).rstrip() + "\n"
