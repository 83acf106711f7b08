"""twst modes: natural frequencies, damping ratios, shapes and names of the
modes of either model, for every parameter set of the file."""
from __future__ import annotations

import json

from ..analysis.sets import set_label
from ..io import files, tables
from . import common

MAX_PLOTTED_SETS = 4
MAX_SETS = 20_000  # parameter sets of one run: about 20 s and under 1 GB with --json (a list of 20,000 objects)


def _components(shape: dict, energy, units: dict) -> str:
    """The shape's components that hold at least 1 % of the mode's kinetic energy."""
    ref = next(c for c, v in shape.items() if v == 1.0)
    parts = []
    for (c, v), e in zip(shape.items(), energy):
        if e >= 0.01:
            # a component per unit of the reference one: dimensionless when both have one unit
            unit = "" if c == ref or units[c] == units[ref] else f" {units[c]}/{units[ref]}"
            parts.append(f"{c} {v:+.3g}{unit}" if c != ref else f"{c} +1")
    return ", ".join(parts)


def records(model, sets, m) -> list:
    """The --json list: one object per parameter set."""
    return [{"parameters": {n: float(x) for n, x in zip(model.parameter_names, p)}, "modes": m.mode_dicts((s,))}
            for s, p in enumerate(sets)]


def run(args) -> int:
    plot_dir = common.dir_target(args.plot, "--plot")
    ps = common.load(args.params)
    model = common.model_for(ps, args.model)
    sets, varied = common.parameter_sets(ps, model, max_sets=MAX_SETS, what="in one run of twst modes")
    m = common.computing(model.modes, sets, source=ps.path)
    recs = records(model, sets, m)
    common.computing(tables.check_finite, [[d[k] for d in r["modes"] for k in ("f_undamped_hz", "f_n_hz",
                     "f_damped_hz", "damping_ratio")] for r in recs], "modes")
    out = common.reporter(json=args.json)  # keep the JSON stream clean
    if args.json:
        print(json.dumps(recs, indent=2))
    else:
        units = {c["name"]: c["unit"] for c in model.info["coordinates"]}
        print(f"{model.name}: {model.info['title']}; {len(sets)} parameter set(s)")
        print("f_n = |lambda|/2pi, f_d = Im(lambda)/2pi, zeta = -Re(lambda)/|lambda| from the damped state matrix; "
              "an overdamped mode (zeta > 1) has f_d = 0")
        for s, p in enumerate(sets[:20]):
            print(f"\nset {s}: {set_label(model, p, varied)}")
            rows = []
            for k, d in enumerate(recs[s]["modes"]):
                kind = "overdamped" if m.overdamped[s, k] else ""
                rows.append([k + 1, d["name"], d["f_undamped_hz"], d["f_n_hz"], d["f_damped_hz"], d["damping_ratio"],
                             kind, _components(d["shape"], m.energy[s, k], units)])
            print(tables.text_table([("#", "", ""), ("mode", "", ""), ("f undamped", "Hz", ".3f"), ("f_n", "Hz", ".3f"),
                                     ("f_d", "Hz", ".3f"), ("zeta", "", ".3f"), ("", "", ""),
                                     ("shape (coordinates with >= 1% of the kinetic energy)", "", "")], rows))
        if len(sets) > 20:
            print(f"\n... {len(sets) - 20} more sets (--json lists them all)")
    if plot_dir:
        from ..core.modes import strut_geometry
        from ..render import modes as draw
        shown = min(len(sets), MAX_PLOTTED_SETS)
        with files.staged_dir(plot_dir) as stage:
            written = [f for s in range(shown)
                       for f in draw.mode_pictures(model, strut_geometry(model, sets[s]), m, (s,), stage,
                                                   prefix=f"set{s}_" if len(sets) > 1 else "")]
        out(f"wrote {len(written)} mode pictures to {plot_dir}" +
            (f" (sets 0-{shown - 1} of {len(sets)})" if shown < len(sets) else ""))
    return 0


def add(sub) -> None:
    m = sub.add_parser("modes", help="natural frequencies, damping ratios and shapes of either model")
    common.add_params(m)
    common.add_model(m)
    m.add_argument("--json", action="store_true", help="print a list, one object per parameter set: "
                   "{parameters, modes: [{f_undamped_hz, f_n_hz, f_damped_hz, damping_ratio, overdamped, name, shape}]}")
    m.add_argument("--plot", metavar="DIR", help="write a picture of each mode shape into DIR")
    m.set_defaults(func=run)
