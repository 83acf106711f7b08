"""The few lines `make` prints: verdicts, the paper's claims on its 2-DOF
grid, the limits of that linear analysis, one crossing in time, the paper's
stability question answered with the nonlinear 6-DOF vehicle, and the design
the paper should have recommended."""
from __future__ import annotations

from ..core import description
from . import claims as claims_mod


def verdict_counts() -> str:
    counts = {}
    for e in description.verification()["equations"]:
        counts[e["status"]] = counts.get(e["status"], 0) + 1
    plural = {"erratum": "errata", "definition": "definitions"}  # "confirmed" is its own plural
    return "paper's equations (1)-(31): " + ", ".join(f"{n} {s if n == 1 else plural.get(s, s)}"
                                                      for s, n in counts.items())


def lines(study, crossing: bool = True) -> list:
    out = [verdict_counts()]
    for c in study.claims:
        out.append(f"{c.verdict:>15}: {c.claim} -- {c.computed}")
    holds = ("the linear analysis does not hold over this bump" if study.sweep.liftoff else
             "the linear analysis holds over this bump")
    out.append(f"limits: {claims_mod.liftoff_summary(study.sweep)}: {holds}")
    if crossing and study.crossings:
        h = study.crossings.headline
        lift = h["liftoff"]
        out.append(f"one bump crossed in time at {study.crossings.speed_kmh:.1f} km/h ({h['k1']:,.0f} N/m, "
                   f"{h['m1']:g} kg): body rises {lift.body[0].max():.3f} m, the wheel is off the road for "
                   f"{lift.airborne_time[0]:.2f} s")
    return out


def stability_lines(st) -> list:
    """The 6-DOF study (twst.paper.stability): its answer and the paper's stability claims judged."""
    out = [f"stability, on '{st.vehicle_source}': {st.answer}"]
    out += [f"{c.verdict:>15}: {c.claim} -- {c.computed}" for c in st.claims]
    return out


def design_lines(result) -> list:
    """The optimum of a [design] table (twst.analysis.design.optimise)."""
    pr = result.problem
    if not result.feasible:
        return [f"design ({pr.road.label}): no design within the bounds meets every limit"]
    opt = ", ".join(f"{n} = {x:,.0f} {pr.units[n]}" for n, x in zip(pr.variables, result.x))
    return [f"design ({pr.road.label}, {', '.join(f'{v:g}' for v in pr.speeds_kmh)} km/h): {opt}; worst-case a_w "
            f"{result.objective:.3f} m/s^2; active: {'; '.join(result.active) or 'none (interior optimum)'}"]
