"""The paper's stability question answered with its own 6-DOF model, made
valid where the question lives: the nonlinear vehicle (``twst6nl``: exact
rotation, gravity, tyres that leave the road) crossing the bump under one
rear wheel.  This module only computes; ``twst.render.report`` draws.

* The vehicle: the parameter file's [vehicle] table when it has the CG
  height h, else the ``rickshaw`` preset (Table 1 values where the paper has
  them, estimates elsewhere).
* The paper's grid, mapped to the whole vehicle: its five rear springs
  (Table 1 ka-ke) are the rear strut k2; its five loads are corner masses,
  "rear weight x 0.5 less mass of rear wheel", which the 2-DOF renaming
  (derive/model/twst2.py RENAMING, m1_corner = m1 L1 / (2 (L1 + L2)): the
  body's static share on one rear strut) maps back to the body mass
  m1 = 2 (L1 + L2) m1_corner / L1 (the inverse, solved by SymPy at build
  time: model_info.json ``renaming_2dof_inverse``).  The roll and pitch
  inertias are scaled with the body mass (the same shape, heavier), every
  other value is the vehicle's.
* The paper's speeds: its two bump frequencies, 15.95 and 18.18 rad/s, as
  speeds over its bump (omega = 2 pi v / L).

Criterion.  The paper calls a case 'rollover-unsafe'; the model can say two
things: whether the CG passes over a tip axis (rolled over), and whether a
rear tyre leaves the road -- while it is in the air the vehicle has no
margin left against tipping about the other rear wheel (the smallest
lateral acceleration that would lift that wheel is zero).  A case is
called unsafe here when a rear tyre leaves the road or the vehicle rolls
over, safe otherwise.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..analysis import crossing as crossing_mod
from ..analysis import stability as stability_mod
from ..analysis.sets import occupants_text
from ..core import description, expression
from ..core.nonlinear import MODELS
from ..io import params
from ..road import bump
from ..road.wheels import bump_under
from . import grid
from .claims import Claim

SIX = MODELS["twst6nl"]
PAPER_OMEGAS = (15.95, 18.18)  # rad/s: Table 1 ('computed' [1]) and eq. (12)
WHEELS = "rear_left"  # one rear wheel over the bump: the paper's stability case
TYRE = WHEELS  # the tyre over the bump (a one-wheel set is named after its tyre)
TYRE_TEXT = TYRE.replace("_", "-")
KE = 68600.0
SAFE_RANGE = (48000.0, 51000.0)
MAP_SPEEDS = np.linspace(5.0, 60.0, 56)  # km/h

# The estimated parameters of the rickshaw preset and the range each plausibly
# spans (the verdicts are recomputed at both ends).  Ratios of the estimate,
# except the CG's position along the wheelbase (L1 as a fraction of it, the
# wheelbase kept) and h and b, in metres.
ESTIMATES = (
    ("Ixx", "roll inertia", ("scale", 0.7, 1.3)),
    ("Iyy", "pitch inertia", ("scale", 0.7, 1.3)),
    ("k1", "front spring", ("scale", 0.7, 1.3)),
    ("c1", "front damper", ("scale", 0.5, 1.5)),
    ("L1", "CG position along the wheelbase (L1 / (L1 + L2))", ("fraction", 0.60, 0.72)),
    ("b", "half rear track", ("metres", 0.50, 0.65)),
    ("h", "CG height", ("metres", 0.45, 0.70)),
)


@dataclass
class Case:
    spring: float  # k2 [N/m]
    label: str  # ka..ke
    corner_mass: float  # Table 1 m1 [kg]
    occupants: object
    omega: float
    speed_kmh: float
    figures: crossing_mod.CrossingFigures

    @property
    def unsafe(self) -> bool:
        return self.figures.rolled_over or self.figures.min_lift_lateral_accel_g <= 0.0


@dataclass
class Sensitivity:
    name: str
    what: str
    low: float
    high: float
    unit: str
    verdicts: dict  # "low"/"high" -> {claim id: verdict}
    flips: list  # claim ids whose verdict differs from the estimate's
    airborne: dict  # "low"/"high" -> (min, max) airborne time of TYRE over the claim cases [s]
    closest: dict  # "low"/"high" -> largest roll about a tip axis over the claim cases / its threshold


@dataclass
class StabilityStudy:
    vehicle_source: str  # where the vehicle's values come from
    vehicle: dict  # name -> value (the base vehicle)
    sources: dict  # name -> source text
    bump: tuple  # height, length [m]
    headline: list  # [(omega, speed_kmh, Crossing, CrossingFigures)] for the base vehicle
    stability_map: stability_mod.Stability
    map_labels: list
    cases: list  # Case over the paper's grid
    claims: list  # Claim
    sensitivity: list  # Sensitivity
    answer: str
    mass_mapping: list  # (corner mass, occupants, body mass)
    notes: list = field(default_factory=list)


def base_vehicle(ps) -> tuple:
    """(values by name, sources, where from): the file's [vehicle] (which must
    then have h: a vehicle of the user's is never replaced), else, for a file
    of 2-DOF corners such as the paper's, the rickshaw preset."""
    src = ps
    if "vehicle" not in ps.models:
        src = params.load_preset("rickshaw")
    vals = src.nonlinear("vehicle", "the stability study")
    return ({n: vals[n][0] for n in SIX.parameter_names}, {n: src.sources.get(("vehicle", n), "")
                                                           for n in SIX.parameter_names}, src.title)


def body_mass(corner_mass: float, v: dict) -> float:
    """The body mass whose share over one rear strut is ``corner_mass``: the
    inverse of the 2-DOF renaming (m1_corner = m1 L1 / (2 (L1 + L2)) in
    derive/model/twst2.py), solved by SymPy at build time (model_info.json)."""
    prefix, inverse = description.inverse_renaming_2dof()
    return float(expression.evaluate(inverse["m1"], {**v, prefix + "m1": corner_mass}))


def vehicle_vector(v: dict, spring: float, corner_mass: float) -> np.ndarray:
    m1 = body_mass(corner_mass, v)
    scale = m1 / v["m1"]
    return SIX.vector({**v, "m1": m1, "k2": spring, "Ixx": v["Ixx"] * scale, "Iyy": v["Iyy"] * scale})


def _cross(p, height, length, omega):
    speed = bump.speed_from_omega(omega, length)
    road = bump_under(SIX, p, WHEELS, height, length, speed)
    c = crossing_mod.crossing(SIX, p, road)
    return c, crossing_mod.figures(c)


def paper_grid():
    ref = grid.paper()
    corner = ref.models["corner"]
    springs = sorted(corner["k1"])
    labels = dict(zip(corner["k1"], ref.labels.get("k1", [""] * len(corner["k1"]))))
    loads = corner["m1"]
    occupants = dict(zip(loads, ref.labels.get("occupants", [""] * len(loads))))
    return springs, labels, loads, occupants


def grid_cases(v: dict, height, length, springs, labels, loads, occupants) -> list:
    out = []
    for w in PAPER_OMEGAS:
        for k in springs:
            for m in loads:
                _, f = _cross(vehicle_vector(v, k, m), height, length, w)
                out.append(Case(k, labels.get(k, ""), m, occupants.get(m, ""), w,
                                float(bump.kmh_from_omega(w, length)), f))
    return out


def _spring(c) -> str:
    return f"{c.label} {c.spring:,.0f} N/m".strip()


def _airborne(cs) -> list:
    return [c.figures.airborne_s[TYRE] for c in cs]


def _lifts(cs) -> str:
    """What the cases' TYRE does: leaves the road in how many of them, for how long."""
    a = _airborne(cs)
    n = sum(x > 0 for x in a)
    if n == len(a):
        return f"the {TYRE_TEXT} tyre leaves the road for {min(a):.3f}-{max(a):.3f} s"
    if n:
        return f"the {TYRE_TEXT} tyre leaves the road in {n} of {len(a)} cases, for up to {max(a):.3f} s"
    return f"the {TYRE_TEXT} tyre stays on the road"


def _rollover(cs) -> str:
    """Whether the cases roll over, and how close they come."""
    rolled = [c for c in cs if c.figures.rolled_over]
    if rolled:
        return (f"{len(rolled)} of {len(cs)} cases roll over (the CG passes over a tip axis, the first at "
                f"{min(c.figures.rolled_over_at_s for c in rolled):.3f} s)")
    tip = max(c.figures.max_tip_roll_deg for c in cs)
    crit = cs[0].figures.tip_over["roll_about_tip_axis_deg"]
    return f"no rollover: the body rolls at most {tip:.1f} deg about the tip axis, which it would have to pass at " \
           f"{crit:.1f} deg"


def _outcome(cs) -> str:
    """What happens to the cases: their tyre and their rollover, with why a
    lift-off without a rollover still counts as unsafe."""
    lifted = any(x > 0 for x in _airborne(cs))
    rolled = any(c.figures.rolled_over for c in cs)
    if lifted and not rolled:
        return f"{_lifts(cs)} (unsafe: no margin left against tipping while it is in the air), yet {_rollover(cs)}"
    return f"{_lifts(cs)}; {_rollover(cs)}"


def judge(cases) -> list:
    """The paper's stability claims, judged on the 6-DOF crossings; every
    sentence follows from the computed figures."""
    heavy_loads = sorted({c.corner_mass for c in cases})[-2:]  # '3 or 4 occupants': the two heaviest
    ke = [c for c in cases if c.spring == KE and c.corner_mass in heavy_loads and c.omega == PAPER_OMEGAS[0]]
    mid = [c for c in cases if SAFE_RANGE[0] <= c.spring <= SAFE_RANGE[1]]
    claims = []
    lifted_ke = [c for c in ke if c.figures.airborne_s[TYRE] > 0]
    rolled_ke = [c for c in ke if c.figures.rolled_over]
    by = ("by a rear tyre leaving the road" if lifted_ke else "") + (" and " if lifted_ke and rolled_ke else "") + \
         ("by rolling over" if rolled_ke else "")
    claims.append(Claim(
        "unsafe_ke", "Rollover-unstable with 3-4 occupants over the 15.95 rad/s bump with 68,600 N/m on one rear wheel",
        _outcome(ke),
        "reproduced" if all(c.unsafe for c in ke) else "not reproduced",
        "Unsafe here means a rear tyre leaves the road (no margin left against tipping while it is in the air) or "
        "the CG passes over a tip axis. " + (f"The claim holds {by}" if all(c.unsafe for c in ke) else
                                             f"{len(ke) - sum(c.unsafe for c in ke)} of {len(ke)} cases are safe")
        + ("; the bump alone does not tip the vehicle over." if not rolled_ke else ".")))
    unsafe_mid = [c for c in mid if c.unsafe]
    spread = {}
    for c in cases:
        spread.setdefault((c.omega, c.corner_mass), []).append(c.figures.airborne_s[TYRE])
    rels = [(max(a) - min(a)) / max(a) for a in spread.values() if max(a) > 0]
    mid_springs = ", ".join(sorted({c.label or f"{c.spring:,.0f} N/m" for c in mid}))
    n_loads, n_speeds = len({c.corner_mass for c in mid}), len({c.omega for c in mid})
    if unsafe_mid and all(c.unsafe for c in ke):
        detail = "The springs the paper calls safe are unsafe like the stiff one"
    elif unsafe_mid:
        detail = "The springs the paper calls safe are unsafe in some cases"
    else:
        detail = "The springs the paper calls safe keep the tyre on the road"
    if rels:
        detail += (f": at each speed and load the {len({c.spring for c in cases})} springs change the time in the "
                   f"air by at most {max(rels):.0%}" + ("; over this bump at these speeds the spring does not decide "
                                                         "it (see the stability map)." if max(rels) < 0.5 else "."))
    else:
        detail += ": no tyre leaves the road in any case."
    claims.append(Claim(
        "safe_mid", "With 48,000-51,000 N/m the vehicle is safe at both excitation frequencies",
        f"{len(unsafe_mid)} of {len(mid)} cases ({mid_springs} x {n_loads} loads x {n_speeds} speeds) are unsafe: "
        f"{_outcome(mid)}",
        "reproduced" if not unsafe_mid else "not reproduced", detail))
    by_w = {w: [c for c in cases if c.spring == KE and c.omega == w] for w in PAPER_OMEGAS}
    air_w = {w: max(_airborne(cs)) for w, cs in by_w.items()}
    roll_w = {w: max(c.figures.peak_roll_deg for c in cs) for w, cs in by_w.items()}
    slow, fast = PAPER_OMEGAS
    worse = air_w[slow] > air_w[fast] and roll_w[slow] > roll_w[fast]
    detail = "Worse: longer in the air and more roll."
    if air_w[fast] > air_w[slow]:
        detail += (" A single bump crossed faster throws the wheel higher; the steady-state resonance the paper "
                   "relies on does not govern one crossing.")
    claims.append(Claim(
        "worse_1595_6dof", "With 68,600 N/m the 15.95 rad/s bump profile is worse than 18.18 rad/s",
        f"longest time in the air {air_w[slow]:.3f} s at {slow} rad/s, {air_w[fast]:.3f} s at {fast} rad/s; peak roll "
        f"{roll_w[slow]:.2f} vs {roll_w[fast]:.2f} deg",
        "reproduced" if worse else "not reproduced", detail))
    return claims


def _with(v: dict, name: str, kind: str, value: float) -> dict:
    out = dict(v)
    if kind == "scale":
        out[name] = v[name] * value
    elif kind == "fraction":  # the CG along the wheelbase, the wheelbase kept
        wb = v["L1"] + v["L2"]
        out["L1"], out["L2"] = value * wb, (1 - value) * wb
    else:
        out[name] = value
    return out


def sensitivity(v, height, length, springs, labels, loads, occupants, base_claims) -> list:
    """Each estimate at both ends of its plausible range: do the verdicts flip?"""
    base = {c.id: c.verdict for c in base_claims}
    out = []
    relevant = [k for k in springs if k == KE or SAFE_RANGE[0] <= k <= SAFE_RANGE[1]]
    for name, what, (kind, lo, hi) in ESTIMATES:
        verdicts, airborne, closest, flips = {}, {}, {}, set()
        for end, value in (("low", lo), ("high", hi)):
            cases = grid_cases(_with(v, name, kind, value), height, length, relevant, labels, loads, occupants)
            judged = {c.id: c.verdict for c in judge(cases)}
            verdicts[end] = judged
            a = _airborne(cases)
            airborne[end] = (min(a), max(a))
            closest[end] = max(c.figures.max_tip_roll_deg / c.figures.tip_over["roll_about_tip_axis_deg"]
                               for c in cases)
            flips |= {k for k in base if judged.get(k) != base[k]}
        if kind == "scale":
            low, high, unit = v[name] * lo, v[name] * hi, next(p["unit"] for p in SIX.parameters if p["name"] == name)
        elif kind == "fraction":
            low, high, unit = lo, hi, "of the wheelbase"
        else:
            low, high, unit = lo, hi, "m"
        out.append(Sensitivity(name, what, low, high, unit, verdicts, sorted(flips), airborne, closest))
    return out


def answer(claims, cases, headline) -> str:
    """The study's answer to the paper's title question, from the computed cases."""
    by_id = {c.id: c for c in claims}
    air = _airborne(cases)
    lifted = sum(a > 0 for a in air)
    rolled = sum(c.figures.rolled_over for c in cases)
    tip = max(c.figures.max_tip_roll_deg for c in cases)
    crit = cases[0].figures.tip_over["roll_about_tip_axis_deg"]
    if rolled:
        verdict = f"it tips over in {rolled} of {len(cases)} cases"
    elif lifted:
        verdict = "it loses its margin, it does not tip over"
    else:
        verdict = "it keeps its margin and does not tip over"
    text = (f"Does vibration over a bump make the three-wheeler unstable? Over the paper's bump (one rear wheel, "
            f"{headline[0][1]:.0f} and {headline[1][1]:.0f} km/h) the 6-DOF model says: {verdict}.")
    if lifted:
        text += (f" The {TYRE_TEXT} tyre leaves the road in {lifted} of {len(cases)} cases of the paper's springs and "
                 f"loads, for up to {max(air):.2f} s, and while it is in the air any lateral acceleration toward that "
                 "side (a turn, a camber, a gust) would start tipping the vehicle.")
    if not rolled:
        text += (f" The bump alone rolls the body at most {tip:.1f} deg about the tip axis, "
                 f"{'far from' if tip < 0.5 * crit else 'short of'} the {crit:.1f} deg at which the CG would pass "
                 "over it.")
    if by_id["safe_mid"].verdict == "not reproduced":
        text += (" And the paper's remedy does not follow: the springs it calls safe (48,000-51,000 N/m) are unsafe "
                 + ("like the one it calls unsafe." if by_id["unsafe_ke"].verdict == "reproduced" else "too."))
    else:
        text += " The paper's remedy holds here: the springs it calls safe keep the tyre on the road."
    return text


def compute(ps) -> StabilityStudy:
    v, sources, where = base_vehicle(ps)
    height = ps.bump.get("height", grid.paper().bump["height"])
    length = ps.bump.get("length", grid.paper().bump["length"])
    p0 = SIX.vector(v)
    headline = []
    for w in PAPER_OMEGAS:
        c, f = _cross(p0, height, length, w)
        headline.append((w, float(bump.kmh_from_omega(w, length)), c, f))
    springs, labels, loads, occupants = paper_grid()
    map_loads = (min(loads), max(loads))
    sets = np.array([vehicle_vector(v, k, m) for k in springs for m in map_loads])
    smap = stability_mod.stability(SIX, sets, ["k2", "m1"], WHEELS, height, length, MAP_SPEEDS)
    map_labels = [f"{labels.get(k, '')} {k:,.0f} N/m, {occupants_text(occupants.get(m, ''))} ({body_mass(m, v):.0f} kg)"
                  for k in springs for m in map_loads]
    cases = grid_cases(v, height, length, springs, labels, loads, occupants)
    claims = judge(cases)
    sens = sensitivity(v, height, length, springs, labels, loads, occupants, claims)
    mapping = [(m, occupants.get(m, ""), body_mass(m, v)) for m in loads]
    notes = [f"roll positive when the left side rises; the bump is under the {TYRE_TEXT} wheel; integrated to rtol "
             f"{crossing_mod.DEFAULT_RTOL:g} with located contact changes"]
    return StabilityStudy(where, v, sources, (height, length), headline, smap, map_labels, cases, claims, sens,
                          answer(claims, cases, headline), mapping, notes)

