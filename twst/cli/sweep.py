"""twst sweep: Figures 7-10, steady-state amplitudes and lags over the paper's grid."""
from __future__ import annotations

from ..io import files, tables
from . import common

MAX_POINTS = 200_000  # frequencies x parameter sets of one run (each a row of dicts: about 3 KB with its text)


def run(args) -> int:
    csv_target = common.file_target(args.csv, "--csv")
    plot_dir = common.dir_target(args.plot, "--plot")
    ps = common.load(args.params)
    from ..analysis import sets, sweep
    from ..paper import claims
    n_sets = common.computing(sets.count, sweep.TWST2, ps, source=ps.path)
    n_omega = len(common.computing(sweep.excitation, ps, source=ps.path))
    if n_sets * n_omega > MAX_POINTS:
        raise common.UsageError(f"{ps.path}: {n_sets:,} parameter sets x {n_omega} frequencies = "
                                f"{n_sets * n_omega:,} points; twst sweep takes at most {MAX_POINTS:,}")
    sw = common.computing(sweep.sweep, ps, source=ps.path)
    columns = sweep.CSV_COLUMNS + tuple(c for c in sweep.EXTRA_COLUMNS if c in sw.rows[0])
    text = common.computing(tables.csv_text, columns, sw.rows, source=ps.path) if csv_target else None
    out = common.reporter(csv_target)
    out(f"{ps.title}: {len(sw.rows)} points, road amplitude H/2 = {sw.road_amplitude:.3f} m")
    out("lag: lag of the response behind the road displacement, degrees, positive = lags")
    out(tables.text_table(
        [("omega", "rad/s", ".2f"), ("m2", "kg", ".1f"), ("k1", "N/m", ".0f"), ("m1", "kg", ".1f"),
         ("body", "m", ".4f"), ("wheel", "m", ".4f"), ("relative", "m", ".4f"), ("body lag", "deg", ".1f"),
         ("wheel lag", "deg", ".1f"), ("tyre/static", "-", ".2f"), ("", "", "")],
        [[r["omega_rad_s"], r["m2_kg"], r["k1_N_m"], r["m1_kg"], r["body_amplitude_m"], r["wheel_amplitude_m"],
          r["relative_amplitude_m"], r["body_lag_deg"], r["wheel_lag_deg"], r["tyre_force_ratio"],
          "TYRE LEAVES ROAD" if r["tyre_leaves_road"] else ""] for r in sw.rows]))
    out(f"limits of the linear model: {claims.liftoff_summary(sw)}; largest suspension travel "
        f"{max(r['suspension_travel_m'] for r in sw.rows):.3f} m peak to peak")
    if csv_target:
        common.write_csv(csv_target, text, out)
    if plot_dir:
        from ..render import plots
        with files.staged_dir(plot_dir) as stage:
            written = plots.write_all(plots.sweep_figures(sw), stage)
        out(f"wrote {len(written)} figures to {plot_dir}")
    return 0


def add(sub) -> None:
    s = sub.add_parser("sweep", help="Figures 7-10: steady-state amplitudes over frequency, wheel, spring, load")
    common.add_params(s)
    s.add_argument("--csv", metavar="FILE", help="write one row per point (- for standard output)")
    s.add_argument("--plot", metavar="DIR", help="write the figures as PNG into DIR")
    s.set_defaults(func=run)
