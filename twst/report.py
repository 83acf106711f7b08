"""The HTML report: one page (index.html) with its PNGs beside it."""
from __future__ import annotations

import html
from pathlib import Path

import numpy as np

from . import claims as claims_mod
from . import bump, files, info, plots

CSS = """body{font-family:system-ui,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:1em 0;font-size:0.9em}td,th{border:1px solid #ccc;padding:4px 8px;
vertical-align:top;text-align:left}th{background:#f3f3f3}.reproduced,.confirmed{color:#176117;font-weight:600}
.not-reproduced,.erratum{color:#a11;font-weight:600}.not-checkable,.definition{color:#666;font-weight:600}
img{max-width:100%;border:1px solid #ddd;margin:0.5em 0}.figs{display:grid;grid-template-columns:1fr 1fr;gap:1em}
.warn{background:#fff4e5;border-left:4px solid #e08a00;padding:0.6em 1em}code{background:#f5f5f5;padding:0 3px}"""


def _e(x) -> str:
    return html.escape(str(x))


def _table(header, rows, classes=None) -> str:
    out = ["<table><tr>" + "".join(f"<th>{_e(h)}</th>" for h in header) + "</tr>"]
    for i, r in enumerate(rows):
        cells = []
        for j, v in enumerate(r):
            cls = classes(i, j, v) if classes else ""
            cells.append(f"<td class='{cls}'>{_e(v)}</td>" if cls else f"<td>{_e(v)}</td>")
        out.append("<tr>" + "".join(cells) + "</tr>")
    return "\n".join(out) + "</table>"


def resonance_speeds(sw) -> list:
    """Speed over the bump at which each spring and load resonates (body amplitude peak)."""
    rows = []
    k2, c = sw.rows[0]["k2_N_m"], sw.rows[0]["c_N_s_m"]
    m2 = max({r["m2_kg"] for r in sw.rows})
    L = sw.params.bump.get("length")
    for k1 in sorted({r["k1_N_m"] for r in sw.rows}):
        label = next(r["k1_label"] for r in sw.rows if r["k1_N_m"] == k1)
        cells = [f"{label} {k1:,.0f}".strip()]
        for m1 in sorted({r["m1_kg"] for r in sw.rows}):
            w = claims_mod.peak_frequency([m1, m2, k1, k2, c])
            cells.append(f"{w:.2f} rad/s = {bump.kmh_from_omega(w, L):.1f} km/h" if L else f"{w:.2f} rad/s")
        rows.append(cells)
    return rows


def limits_rows(sw) -> list:
    groups = {}
    for r in sw.rows:
        groups.setdefault((r["omega_rad_s"], r["m2_kg"], r["k1_N_m"], r["k1_label"]), []).append(r)
    out = []
    for (w, m2, k1, label), rs in sorted(groups.items()):
        out.append([w, m2, f"{label} {k1:,.0f}".strip(), f"{sum(r['tyre_leaves_road'] for r in rs)} of {len(rs)}",
                    f"{min(r['tyre_force_ratio'] for r in rs):.2f}-{max(r['tyre_force_ratio'] for r in rs):.2f}",
                    f"{max(r['suspension_travel_m'] for r in rs):.3f}"])
    return out


def crossing_rows(ps, sw) -> tuple:
    """Single-bump transients for every spring and load at the heaviest wheel,
    each frequency's speed: (table rows, linear and lift-off crossings of the headline case)."""
    from . import transient
    corner = ps.values("corner")
    m2 = max(corner["m2"])
    L, H = ps.bump["length"], ps.bump["height"]
    sets = [(k1, m1) for k1 in corner["k1"] for m1 in corner["m1"]]
    p = np.array([[m1, m2, k1, corner["k2"][0], corner["c"][0]] for k1, m1 in sets])
    rows, headline = [], None
    for w in sw.omegas:
        v = bump.speed_from_omega(w, L)
        lin = transient.cross(p, v, H, L, liftoff=False)
        lift = transient.cross(p, v, H, L, liftoff=True)
        for s, (k1, m1) in enumerate(sets):
            label = next((r["k1_label"] for r in sw.rows if r["k1_N_m"] == k1), "")
            rows.append([f"{w:.2f} ({bump.kmh(v):.1f} km/h)", f"{label} {k1:,.0f}".strip(), m1,
                         f"{lin.body[s].max():.3f}", f"{lift.body[s].max():.3f}",
                         f"{lift.body[s].max() - lift.body[s].min():.3f}", f"{lift.airborne_time[s]:.3f}"])
        if headline is None or abs(w - 15.95) < abs(headline[0] - 15.95):
            last = len(sets) - 1  # stiffest spring, heaviest load: the paper's worst case
            headline = (w, lin.pick(last), lift.pick(last), sets[last])
    return rows, headline


def write(out: Path, ps, sw, claims) -> None:
    from .commands import sweep_figures, summary_lines
    figs = sorted((p.name for p in sweep_figures(sw, out)),
                  key=lambda n: (int(n[3:-4]) if n.startswith("fig") and n[3:-4].isdigit() else 99, n))
    heavy = max(r["m1_kg"] for r in sw.rows)
    ke = max(r["k1_N_m"] for r in sw.rows)
    m2 = max(r["m2_kg"] for r in sw.rows)
    w6 = min(sw.omegas, key=lambda w: abs(w - 15.95))
    plots.one_cycle(ps, w6, heavy, m2, ke, out / "fig6.png")
    cross_rows, (w_h, c_lin, c_lift, (k_h, m_h)) = crossing_rows(ps, sw)
    plots.crossing(c_lin, c_lift, f"k1 = {k_h:,.0f} N/m, m1 = {m_h:g} kg, m2 = {m2:g} kg, "
                   f"{bump.kmh_from_omega(w_h, ps.bump['length']):.1f} km/h", out / "crossing.png")
    rec = info.verification()
    parts = [f"<!doctype html><html><head><meta charset='utf-8'><title>twst report: {_e(ps.title)}</title>"
             f"<style>{CSS}</style></head><body>",
             "<h1>Vibration of the three-wheeled scooter taxi over a speed bump</h1>",
             f"<p>Parameters: <b>{_e(ps.title)}</b> ({_e(ps.path)}). Every number below comes from the compiled "
             f"generated code (source hash <code>{_e(rec['source_hash'])}</code>).</p>",
             "<h2>Summary</h2><ul>" + "".join(f"<li>{_e(x)}</li>" for x in summary_lines(ps, sw, claims)) + "</ul>",
             f"<p class='warn'><b>Limit of the linear model.</b> Over this bump {_e(claims_mod.liftoff_summary(sw))}. "
             "Past that point the wheel is airborne: the linear equations, which assume the tyre always pushes, "
             "no longer describe the vehicle, and the paper's amplitude-based conclusions are outside the model's "
             "validity. A model with tyre lift-off (a unilateral tyre spring) is needed to judge rollover.</p>",
             "<h2>Claims of the paper</h2>",
             _table(["claim", "model computes", "verdict", "detail"],
                    [[c.claim, c.computed, c.verdict, c.detail] for c in claims],
                    classes=lambda i, j, v: str(v).replace(" ", "-") if j == 2 else ""),
             "<h2>Figures 6-10 reproduced</h2>",
             "<p>Phase: lag of the response behind the road displacement under the tyre, both positive upward, "
             "degrees. Amplitudes are for the bump's oscillating part, road amplitude "
             f"H/2 = {sw.road_amplitude:.3f} m, and are <i>not</i> reduced by 0.08 m as the paper's figures are.</p>",
             f"<p>Figure 6 case (the paper does not name one): k1 = {ke:,.0f} N/m, m1 = {heavy} kg, "
             f"m2 = {m2} kg, {w6} rad/s.</p>", "<div class='figs'>",
             "<img src='fig6.png' alt='Figure 6'>",
             *[f"<img src='{f}' alt='{f}'>" for f in figs if f.startswith("fig")],
             "</div><h3>Tyre force against static wheel load</h3><div class='figs'>",
             *[f"<img src='{f}' alt='{f}'>" for f in figs if f.startswith("tyre")],
             "</div><h2>Limits of the linear model, per spring</h2>",
             _table(["omega [rad/s]", "m2 [kg]", "spring [N/m]", "tyre leaves road", "tyre force / static load",
                     "max suspension travel, peak to peak [m]"], limits_rows(sw)),
             "<h2>Where each spring resonates</h2><p>Body amplitude peak, heaviest wheel, as a speed over this "
             "bump: the speeds to avoid.</p>",
             _table(["spring"] + [f"m1 = {m} kg" for m in sorted({r['m1_kg'] for r in sw.rows})],
                    resonance_speeds(sw)),
             "<h2>Beyond the paper: one bump, crossed in time</h2>",
             "<p>A speed bump is a single event, not the endless sine the steady state assumes. Here the corner "
             "rolls onto the bump at constant speed and off again (eq. (10) with its time variable), integrated in "
             "time from the compiled state space, once with the linear tyre and once with a tyre that can push "
             "but not pull (total force clipped at zero). Heaviest wheel.</p>",
             "<img src='crossing.png' alt='bump crossing'>",
             _table(["omega [rad/s] (speed)", "spring [N/m]", "m1 [kg]", "peak body rise, linear [m]",
                     "peak body rise, lift-off [m]", "body peak to peak, lift-off [m]", "tyre off the road [s]"],
                    cross_rows),
             "<h2>Verification of the paper's equations</h2>",
             "<p>From <code>twst check</code> (recorded by <code>make derive</code>): each printed equation parsed "
             "from the paper's LaTeX and compared exactly with the equations derived from the model's energies.</p>",
             _table(["eq.", "verdict", "detail"], [[e["id"], e["status"], e["detail"]] for e in rec["equations"]],
                    classes=lambda i, j, v: str(v) if j == 1 else ""),
             "<h2>Parameters</h2>",
             _table(["table", "parameter", "value(s)", "source"],
                    [[t, n, ", ".join(f"{v:g}" for v in vals), ps.sources.get((t, n), "")]
                     for t, m in ps.models.items() for n, vals in m.items()]),
             "</body></html>"]
    files.write_text(out / "index.html", "\n".join(parts) + "\n")
