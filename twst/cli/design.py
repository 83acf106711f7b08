"""twst design: the springs and dampers that give the best ride (the
smallest worst-case ISO 2631-1 a_w) while every load case keeps its tyres
on the road and its suspension inside its travel, by IPOPT with the exact
gradients of the generated code (twst.analysis.design)."""
from __future__ import annotations

import json
import sys

from ..io import files, tables
from . import common

MAX_ROWS = 30
# load cases (parameter sets x speeds) of one problem: the paper's has 50 (under 1 s); 100 take about 13 s and
# 0.6 GB, and time and memory grow faster than the count (200: about 110 s and 2 GB)
MAX_LOAD_CASES = 100


def _numbers(d: dict) -> list:
    """Every number of the JSON object (to refuse a non-finite result)."""
    out = []
    for k, v in d.items():
        if k in ("multipliers", "grid", "evaluation_counts"):
            continue
        if isinstance(v, dict):
            out += _numbers(v)
        elif isinstance(v, list):
            for x in v:
                out += _numbers(x) if isinstance(x, dict) else ([x] if isinstance(x, float) else [])
        elif isinstance(v, float):
            out.append(v)
    return out


def _case_rows(rec_start, rec_opt, wheels):
    rows = []
    for a, b in zip(rec_start, rec_opt):
        rows.append([a["case"], a["a_w_m_s2"], b["a_w_m_s2"], *[b["tyre_load_ratio"][w] for w in wheels],
                     *[b["travel_ratio"][w] for w in wheels], *[1e3 * b["sag_m"][w] for w in wheels]])
    return rows


def summary(res, d: dict) -> str:
    pr = res.problem
    lines = []
    var = ", ".join(f"{n} in [{v['lower']:,.6g}, {v['upper']:,.6g}] {v['unit']} (start {v['start']:,.6g})"
                    for n, v in d["variables"].items())
    s, v, _ = pr.shape
    lines.append(f"{pr.model.name} on ISO 8608 {pr.road.label} (Gd(n0) = {pr.road.gd0:.4g} m^3) at "
                 f"{', '.join(f'{x:g}' for x in pr.speeds_kmh)} km/h: {s} parameter set(s) x {v} speed(s) = "
                 f"{s * v} load case(s)")
    lines.append(f"design variables (log-scaled): {var}")
    lines.append(f"limits, every case and wheel: RMS dynamic tyre load <= static load x {pr.tyre_limit:.4g}; "
                 f"RMS travel <= {pr.travel_m:g} m / 3; static sag <= {pr.sag_m:g} m")
    st = d["start"]
    lines.append(f"start: max a_w = {st['objective_a_w_m_s2']:.4f} m/s^2"
                 f"{'' if st['feasible'] else ' (violates a limit)'}")
    opt = ", ".join(f"{n} = {x:,.6g} {pr.units[n]}" for n, x in d["optimum"].items())
    lines.append(f"optimum: {opt}")
    from ..analysis import iso2631
    lines.append(f"max a_w = {d['objective_a_w_m_s2']:.4f} m/s^2 ({iso2631.comfort(d['objective_a_w_m_s2'])}, "
                 f"ISO 2631-1 Annex C); worst case: {'; '.join(d['worst_cases'])}")
    lines.append("active: " + ("; ".join(d["active"]) or "none (an interior optimum)"))
    ev = d["evaluation_counts"]
    lines.append(f"IPOPT {d['status']}, {d['iterations']} iterations, {d['evaluations']} model evaluations "
                 f"({ev['value_passes']} value + {ev['sensitivity_passes']} sensitivity passes over every load case; "
                 f"exact gradients, no finite differences), {d['seconds']:.2f} s")
    g = d["grid"]
    ver = d.get("verification")
    lines.append(f"integration: {g['nodes']} frequencies in {g['panels']} Gauss-Kronrod panels, estimated relative "
                 f"error at the optimum {g['rel_error']:.1e}" + (f"; ride recomputed on its own grid: figures agree to "
                                                                  f"{ver['max_rel_difference']:.1e}" if ver else ""))
    wheels = pr.wheels
    cols = [("case", "", ""), ("a_w start", "m/s^2", ".4f"), ("a_w opt", "m/s^2", ".4f")]
    cols += [(f"sF/Fs {w.replace('_', ' ')}", "", ".3f") for w in wheels]
    cols += [(f"travel/{pr.travel_m:g} m {w.replace('_', ' ')}", "", ".4f") for w in wheels]
    cols += [(f"sag {w.replace('_', ' ')}", "mm", ".1f") for w in wheels]
    rows = _case_rows(st["load_cases"], d["load_cases"], wheels)
    text = tables.text_table(cols, rows[:MAX_ROWS])
    if len(rows) > MAX_ROWS:
        text += f"\n... {len(rows) - MAX_ROWS} more cases (--json has them all)"
    lines.append("at the optimum (a_w also at the start):")
    lines.append(text)
    return "\n".join(lines)


def plots(stage, ps, res, out) -> int:
    from ..analysis import design
    from ..render import design as draw
    pr = res.problem
    listed = design.listed_designs(ps, pr)
    listed_fig = {label: design.evaluate_designs(pr, x[None]) for label, x in listed}
    front = design.pareto_front(pr, u0=pr.u_of(res.x))
    draw.pareto_figure(front, {k: (float(v["tyre"].max() * pr.tyre_limit), float(v["a_w"].max()),
                                   bool(max(v["tyre"].max(), v["travel"].max(), v["sag"].max()) <= 1 + 1e-9))
                               for k, v in listed_fig.items()},
                       (float(res.figures.tyre_load_ratio.max()), res.objective), pr.tyre_limit,
                       f"{pr.model.name} on {pr.road.label}, {', '.join(f'{v:g}' for v in pr.speeds_kmh)} km/h, "
                       f"{len(pr.cases)} parameter set(s)", stage / "design_pareto.png")
    if pr.n >= 2:
        names = design.main_variables(pr)
        m = design.design_map(pr, res.x, names=names)
        idx = [pr.variables.index(n) for n in names]
        draw.map_figure(m, {k: (x[idx[0]], x[idx[1]]) for k, x in listed},
                        (res.x[idx[0]], res.x[idx[1]]), (res.start_x[idx[0]], res.start_x[idx[1]]),
                        f"{pr.model.name} on {pr.road.label}: worst-case a_w over {names[0]} and {names[1]}"
                        + (" (the others at the optimum)" if pr.n > 2 else ""), stage / "design_map.png")
        return 2
    return 1


def run(args) -> int:
    plot_dir = common.dir_target(args.plot, "--plot")
    ps = common.load(args.params)
    model = common.model_for(ps, args.model)
    from ..analysis import design
    pr = common.computing(design.problem_from, ps, model, source=ps.path)
    if pr.n_aw > MAX_LOAD_CASES:
        raise common.UsageError(f"{ps.path}: {len(pr.cases):,} parameter set(s) x {len(pr.speeds_kmh)} speed(s) = "
                                f"{pr.n_aw:,} load cases; twst design takes at most {MAX_LOAD_CASES} (give fewer "
                                "values in the table or fewer design.speed_kmh)")
    res = common.computing(design.optimise, pr, source=ps.path)
    d = design.as_dict(res)
    out = common.reporter(json=args.json)
    if not res.feasible:
        if args.json:
            print(json.dumps(d, indent=2))
        print(f"twst design: {design.infeasible_message(res)}", file=sys.stderr)
        return 1
    common.computing(tables.check_finite, _numbers(d), "design")
    if args.json:
        print(json.dumps(d, indent=2))
    else:
        out(summary(res, d))
    if not res.converged:
        print(f"twst design: IPOPT did not converge ({res.status}); the figures above are where it stopped, "
              "not an optimum", file=sys.stderr)
    if plot_dir:
        with files.staged_dir(plot_dir) as stage:
            n = common.computing(plots, stage, ps, res, out, source=ps.path)
        out(f"wrote {n} figures to {plot_dir}")
    return 0 if res.converged else 1


def add(sub) -> None:
    r = sub.add_parser("design", help="the springs and dampers with the best worst-case ride that keep every load "
                       "case's tyres on the road and suspension inside its travel (IPOPT, exact gradients)")
    common.add_params(r)
    common.add_model(r)
    r.add_argument("--json", action="store_true", help="print one object: optimum, objective_a_w_m_s2, active, "
                   "load_cases, evaluations, converged, start (and more)")
    r.add_argument("--plot", metavar="DIR", help="write the comfort / road-holding trade-off (Pareto front) and the "
                   "optimum on the a_w map over the two main variables into DIR")
    r.set_defaults(func=run)
