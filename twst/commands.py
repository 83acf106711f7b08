"""The study commands of ``twst``: sweep, frf, report, summary."""
from __future__ import annotations

import csv
import io
import itertools
import math

import numpy as np

from . import bump, claims, files, params, plots, study
from .compiled import MODELS, TwstError


class UsageError(Exception):
    pass


def _load(spec):
    try:
        return params.load(spec)
    except params.ParamError as exc:
        raise UsageError(str(exc)) from None


def _sweep(ps) -> study.Sweep:
    try:
        return study.sweep(ps)
    except (params.ParamError, TwstError) as exc:
        raise UsageError(str(exc)) from None


def _targets(file_args=(), dir_args=()):
    """Check output names before any work, so that a bad one costs nothing."""
    try:
        return ([files.check_file_target(a) if a else None for a in file_args]
                + [files.check_dir_target(a) if a else None for a in dir_args])
    except files.OutputError as exc:
        raise UsageError(str(exc)) from None


def parse_range(text: str, what: str):
    """START:STOP:N -> N evenly spaced values from START to STOP."""
    parts = text.split(":")
    try:
        if len(parts) != 3:
            raise ValueError
        start, stop, n = float(parts[0]), float(parts[1]), int(parts[2])
    except ValueError:
        raise UsageError(f"{what}: malformed range '{text}': expected START:STOP:N, e.g. 1:60:300") from None
    if not (math.isfinite(start) and math.isfinite(stop)) or n < 2 or start < 0 or stop <= start:
        raise UsageError(f"{what}: malformed range '{text}': need 0 <= START < STOP and N >= 2")
    return np.linspace(start, stop, n)


def _csv_text(header, rows) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for r in rows:
        w.writerow([_cell(r[h]) for h in header] if isinstance(r, dict) else [_cell(v) for v in r])
    return buf.getvalue()


def _cell(v):
    if isinstance(v, (bool, np.bool_)):
        return "1" if v else "0"
    if isinstance(v, (float, np.floating)):
        return f"{float(v):.10g}"
    return v


# ------------------------------------------------------------------ sweep

def sweep_figures(sw: study.Sweep, out_dir) -> list:
    written = []
    omegas = sorted({r["omega_rad_s"] for r in sw.rows})
    wheels = sorted({r["m2_kg"] for r in sw.rows})
    numbered = {(w, m): n for n, w, m in plots.PAPER_FIGURES}
    for w in omegas:
        for m in wheels:
            n = next((num for (ww, mm), num in numbered.items() if np.isclose(ww, w) and np.isclose(mm, m)), None)
            name = f"fig{n}.png" if n else f"amplitude_{w:g}rad_s_{m:g}kg.png"
            written.append(plots.amplitude_vs_occupants(sw, n or 0, w, m, out_dir / name))
            written.append(plots.tyre_force_ratio(sw, w, m, out_dir / f"tyre_force_{w:g}rad_s_{m:g}kg.png"))
    return written


def cmd_sweep(args) -> int:
    csv_path, plot_dir = _targets([args.csv], [args.plot])
    ps = _load(args.params)
    sw = _sweep(ps)
    print(f"{ps.title}: {len(sw.rows)} points, road amplitude H/2 = {sw.road_amplitude:.3f} m")
    print("phase: lag of the response behind the road displacement, degrees, positive = lags")
    print(f"{'omega':>7} {'m2':>5} {'k1':>7} {'m1':>6} {'body':>7} {'wheel':>7} {'rel.':>7} {'lag_b':>6} "
          f"{'lag_w':>6} {'tyre/static':>11}")
    for r in sw.rows:
        flag = "  TYRE LEAVES ROAD" if r["tyre_leaves_road"] else ""
        print(f"{r['omega_rad_s']:7.2f} {r['m2_kg']:5.1f} {r['k1_N_m']:7.0f} {r['m1_kg']:6.1f} "
              f"{r['body_amplitude_m']:7.4f} {r['wheel_amplitude_m']:7.4f} {r['relative_amplitude_m']:7.4f} "
              f"{r['body_phase_deg']:6.1f} {r['wheel_phase_deg']:6.1f} {r['tyre_force_ratio']:11.2f}{flag}")
    print(f"limits of the linear model: {claims.liftoff_summary(sw)}; largest suspension travel "
          f"{max(r['suspension_travel_m'] for r in sw.rows):.3f} m peak to peak")
    if csv_path:
        files.write_text(csv_path, _csv_text(study.CSV_COLUMNS + study.EXTRA_COLUMNS, sw.rows))
        print(f"wrote {csv_path}")
    if plot_dir:
        with files.staged_dir(plot_dir) as stage:
            written = sweep_figures(sw, stage)
        print(f"wrote {len(written)} figures to {plot_dir}")
    return 0


# ------------------------------------------------------------------ frf

def cmd_frf(args) -> int:
    csv_path, plot_path = _targets([args.csv, args.plot])
    if plot_path and plot_path.suffix.lower() != ".png":
        raise UsageError(f"--plot {args.plot}: expected a .png file name")
    ps = _load(args.params)
    table = {"twst2": "corner", "twst6": "vehicle"}
    model_name = args.model or ("twst6" if "vehicle" in ps.models else "twst2")
    model = MODELS[model_name]
    try:
        values = ps.values(table[model_name])
    except params.ParamError as exc:
        raise UsageError(str(exc)) from None
    if args.speed_kmh:
        if "length" not in ps.bump:
            raise UsageError(f"{ps.path}: missing key 'bump.length' (m), needed for --speed-kmh")
        speed = parse_range(args.speed_kmh, "--speed-kmh")
        omega = bump.omega_from_kmh(speed, ps.bump["length"])
    else:
        omega = parse_range(args.omega or "0.5:60:300", "--omega")
        speed = (bump.kmh_from_omega(omega, ps.bump["length"]) if "length" in ps.bump
                 else np.full_like(omega, np.nan))
    ins = [r["name"] for r in model.info["road_inputs"]]
    inp = args.input or ins[-1 if model_name == "twst2" else 1]
    if inp not in ins:
        raise UsageError(f"--input {inp}: unknown road input of {model_name} (known: {', '.join(ins)})")
    names = model.parameter_names
    sets = np.array(list(itertools.product(*(values[n] for n in names))))
    if len(sets) > 64:
        raise UsageError(f"{ps.path}: {len(sets)} parameter combinations; frf plots at most 64 (give fewer values)")
    try:
        H = model.frf_out(sets, omega)  # (sets, n, NOUT, NY)
    except TwstError as exc:
        raise UsageError(str(exc)) from None
    outs = model.output_names
    header = ["set", *[f"{n}" for n in names], "omega_rad_s", "speed_km_h"]
    for o in outs:
        for i in ins:
            header += [f"{o}_per_{i}_mag", f"{o}_per_{i}_lag_deg"]
    rows = []
    for s, p in enumerate(sets):
        for k, w in enumerate(omega):
            row = [s, *p, w, speed[k]]
            for a in range(len(outs)):
                for b in range(len(ins)):
                    h = H[s, k, a, b]
                    row += [abs(h), float(study.lag_deg(h))]
            rows.append(row)
    peak = [float(omega[int(np.argmax(np.abs(H[s, :, 0, 0])))]) for s in range(len(sets))]
    print(f"{model_name}: {len(sets)} parameter set(s), {len(omega)} frequencies {omega[0]:.3g}-{omega[-1]:.3g} rad/s")
    print(f"peak of |{outs[0]} / {ins[0]}| at " + ", ".join(f"{w:.2f} rad/s" for w in peak[:8])
          + (" ..." if len(peak) > 8 else ""))
    if csv_path:
        files.write_text(csv_path, _csv_text(header, rows))
        print(f"wrote {csv_path}")
    if plot_path:
        b = ins.index(inp)
        units = {o["name"]: o["unit"] for o in model.info["outputs"]}
        if len(sets) == 1:
            curves = [(o, H[0, :, a, b], units[o]) for a, o in enumerate(outs) if units[o] != "N"]
        else:  # one curve per parameter set, the first output only, at most 10 curves
            curves = [(f"{outs[0]}, set {s}", H[s, :, 0, b], units[outs[0]]) for s in range(min(len(sets), 10))]
            if len(sets) > 10:
                print(f"plot shows sets 0-9 of {len(sets)}; the CSV has them all")
        x = speed if args.speed_kmh else omega
        plots.bode(x, curves, plot_path, f"{model.info['title']}\nresponse to road input {inp} "
                   f"({ps.title.split(':')[0]})",
                   x_label="speed over the bump [km/h]" if args.speed_kmh else "frequency w [rad/s]")
        print(f"wrote {plot_path}")
    return 0


# ------------------------------------------------------------------ report and summary

# used for the rollover claim when the parameters have no 6-DOF vehicle: the
# rear track of the rickshaw preset (Bajaj RE class, 1.15 m)
TYPICAL_REAR_TRACK_M = 1.15


def _track(ps) -> float | None:
    if "vehicle" in ps.models and len(ps.models["vehicle"]["b"]) == 1:
        return 2 * ps.models["vehicle"]["b"][0]
    return None


def cmd_report(args) -> int:
    (out_dir,) = _targets(dir_args=[args.out])
    ps = _load(args.params)
    from . import report
    sw = _sweep(ps)
    cl = claims.evaluate(sw, _track(ps) or TYPICAL_REAR_TRACK_M)
    with files.staged_dir(out_dir) as stage:
        report.write(stage, ps, sw, cl)
    print(f"wrote {out_dir / 'index.html'}")
    return 0


def summary_lines(ps, sw, cl) -> list:
    from . import info
    rec = info.verification()["equations"]
    counts = {}
    for e in rec:
        counts[e["status"]] = counts.get(e["status"], 0) + 1
    lines = ["paper's equations (1)-(31): " + ", ".join(f"{n} {s}" for s, n in counts.items())]
    for c in cl:
        lines.append(f"{c.verdict:>15}: {c.claim} -- {c.computed}")
    lines.append(f"limits: {claims.liftoff_summary(sw)}: the linear analysis does not hold over this bump")
    worst = max(sw.rows, key=lambda r: r["body_amplitude_m"])
    if {"height", "length"} <= set(ps.bump):
        from . import transient
        L = ps.bump["length"]
        v = bump.speed_from_omega(worst["omega_rad_s"], L)
        p = [worst["m1_kg"], worst["m2_kg"], worst["k1_N_m"], worst["k2_N_m"], worst["c_N_s_m"]]
        c = transient.cross(p, v, ps.bump["height"], L, liftoff=True)
        lines.append(f"one bump crossed in time at {bump.kmh(v):.1f} km/h ({worst['k1_N_m']:,.0f} N/m, "
                     f"{worst['m1_kg']:g} kg): body rises {c.body[0].max():.3f} m, the wheel is off the road for "
                     f"{c.airborne_time[0]:.2f} s")
    return lines


def cmd_summary(args) -> int:
    ps = _load(args.params)
    sw = _sweep(ps)
    print("\n".join(summary_lines(ps, sw, claims.evaluate(sw, _track(ps) or TYPICAL_REAR_TRACK_M))))
    return 0


def add_commands(sub) -> None:
    def common(p):
        p.add_argument("--params", default="paper", metavar="FILE|PRESET",
                       help=f"parameter file (TOML, SI units) or preset: {', '.join(params.preset_names())} "
                            "(default: paper)")
    s = sub.add_parser("sweep", help="Figures 7-10: steady-state amplitudes over frequency, wheel, spring, load")
    common(s)
    s.add_argument("--csv", metavar="FILE", help="write one row per point")
    s.add_argument("--plot", metavar="DIR", help="write the figures as PNG into DIR")
    s.set_defaults(func=cmd_sweep)
    f = sub.add_parser("frf", help="frequency response of either model over a frequency or speed range")
    common(f)
    f.add_argument("--model", choices=sorted(MODELS), help="twst2 ([corner]) or twst6 ([vehicle])")
    g = f.add_mutually_exclusive_group()
    g.add_argument("--omega", metavar="START:STOP:N", help="frequencies in rad/s (default 0.5:60:300)")
    g.add_argument("--speed-kmh", metavar="START:STOP:N", help="speeds over the bump in km/h")
    f.add_argument("--input", metavar="NAME", help="road input shown in the plot")
    f.add_argument("--csv", metavar="FILE", help="write magnitude and phase lag of every output")
    f.add_argument("--plot", metavar="FILE.png", help="write a Bode-style plot")
    f.set_defaults(func=cmd_frf)
    r = sub.add_parser("report", help="one HTML page: verification, Figures 6-10, claims, model limits")
    common(r)
    r.add_argument("--out", default="twst-report", metavar="DIR", help="output folder (default twst-report)")
    r.set_defaults(func=cmd_report)
    m = sub.add_parser("summary", help="a few lines: verdicts, claims, limits")
    common(m)
    m.set_defaults(func=cmd_summary)
