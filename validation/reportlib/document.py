# Writes REPORT.md: protocol, per-run table, claims, cross-code comparison, definitions, figures.
"""The text is a function of the run files only: no dates, no absolute paths, runs in layout order,
fixed float formats."""
import math

import numpy as np

from . import claims as C
from . import maps as M
from . import runs as R
from . import stats
from .figures import FIGURES

FIGURE_TEXT = {
    "fig2_angle_vs_rpm.png": "Fig. 2: dry angle of repose vs RPM and Fr",
    "fig2_surface_profiles.png": "Fig. 2/3: free surface of the time-averaged dry beds",
    "fig3_flow_maps.png": "Fig. 3: flow speed and granular temperature, dry, per RPM",
    "fig4_angle_vs_beta.png": "Fig. 4: angle vs β per C_D",
    "fig5_bridge_pdf.png": "Fig. 5: bridge-volume PDF per β, C_D = 0.5 and 1",
    "fig6_angle_vs_capillary_force.png": "Fig. 6: angle vs capillary force and Bo",
    "fig7_maps.png": "Fig. 7: flow speed, granular temperature, strain rate, liquid per particle, per Bo",
    "angle_series.png": "angle of repose over time, every wetdem run, window start dotted",
}


def f(x, nd):
    return "n/a" if x is None or not np.isfinite(x) else "%.*f" % (nd, x)


def pm(m, nd, nd_se=None):
    if not np.isfinite(m.mean):
        return "n/a"
    return "%s ± %s" % (f(m.mean, nd), f(m.se, nd if nd_se is None else nd_se))


def cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(cell(c) for c in row) + " |" for row in rows]
    return out


def run_row(r):
    w = r.window
    a = w.angle
    steady = w.steady
    if np.isfinite(steady.d):
        check = "%s: %s° vs 2 SE %s°" % ("pass" if steady.passed else "FAIL", f(steady.d, 2), f(stats.K_SIGMA * steady.se, 2))
    else:
        check = "n/a"
    tau = f(a.tau * R.ROW, 3) + ("" if a.reliable else " (window cut: unreliable)") if np.isfinite(a.tau) else "n/a"
    turned = f(w.turned, 3) + (" (< 3 s: window includes the spin-up)" if w.short else "")
    wet = (not r.peer) and r.run.wet
    drift = "%.1e" % r.drift if wet and np.isfinite(r.drift) else "—"
    bridges = pm(r.bridges, 0) if wet else "—"
    code = r.code + ((" " + r.version) if r.version else "")
    commit = r.commit or "—"
    return [r.key, code, turned, "%s–%s" % (f(w.start, 2), f(w.last, 2)), str(a.n), pm(a, 2), tau, check,
            drift, bridges, commit]


def cross_code(c):
    rows = []
    pairs = [("wetdem − LAMMPS, %d RPM" % rpm, R.dry_key(rpm), R.peer_key("lammps", rpm)) for rpm in (5, 25, 45)]
    pairs += [("wetdem − LIGGGHTS, 25 RPM", R.dry_key(25), R.peer_key("liggghts", 25)),
              ("wetdem constant_torque − LIGGGHTS, 25 RPM (like for like)", R.ROLLING_DRUM, R.peer_key("liggghts", 25)),
              ("constant_torque − epsd2 (wetdem), 25 RPM", R.ROLLING_DRUM, R.dry_key(25))]
    for label, a_key, b_key in pairs:
        missing = c.missing([a_key, b_key])
        if missing:
            rows.append([label, "", "", "", "pending: needs " + ", ".join(missing)])
            continue
        a, b, d, se = c.angle_difference(a_key, b_key)
        if not np.isfinite(d) or not np.isfinite(se):
            verdict = "**inconclusive**: no angle"
        elif stats.agree(d, se):
            verdict = "**agree**: |d| %s° ≤ 2 SE %s°" % (f(abs(d), 2), f(stats.K_SIGMA * se, 2))
        else:
            verdict = "**differ**: |d| %s° > 2 SE %s°" % (f(abs(d), 2), f(stats.K_SIGMA * se, 2))
        peer = c.get(b_key)
        note = ""
        if peer.peer and peer.rolling_model:
            note = " (%s rolling: %s)" % (peer.code, peer.rolling_model)
        rows.append([label + note, pm(a, 2), pm(b, 2), "%s ± %s°" % (f(d, 2), f(se, 2)), verdict])
    return rows


def mesh_rows(claims):
    """The rows of "Mesh walls (issue #17)": claim, runs, both angles, d, verdict."""
    rows = []
    for m in claims.mesh:
        runs = "`%s` vs `%s`" % (m.key, m.reference)
        if m.angle is None:
            rows.append([m.claim, runs, "", "", "", m.verdict.text()])
        else:
            rows.append([m.claim, runs, pm(m.angle, 2), pm(m.reference_angle, 2), str(m.d), m.verdict.text()])
    return rows


PROTOCOL = """\
- The paper's full drum (R = 60.5 mm, w = 22 mm, 6494 beads of r = 1.25 mm): beads settle for 0.125 s
  with the drum at rest, then it turns; end time 4.125 s (some runs are longer). The paper ran 10 s and
  averaged the angle over the last 6 s.
- **Angle of repose**: the mean of series.csv `angle_of_repose_deg` over the **last %g s of each
  run's series**, whatever its length (rows every %g s; NaN rows, where no surface was found, dropped).
  "Turned for" is the end time minus the settle time (summary.json `settle_time`, else case.toml
  `drum.settle_time`, else 0.125 s). The same window gives the bridge counts of the wet runs and the
  bridge-volume histogram numbers.
- **Maps** (maps.h5) are wetdem's averages over the last 0.3 s of each run; Fig. 5 (scripts/plot) shows
  the histogram rows of the last 0.3 s, the numbers in the claims use the %g-s window.
- Peers (LAMMPS, LIGGGHTS): their series.csv is wetdem's angle routine applied to their dumps every
  0.01 s; the same %g-s window and statistics.
""" % (R.WINDOW, R.ROW, R.WINDOW, R.WINDOW)

STATISTICS = """\
Series numbers (`validation/reportlib/stats.py`): the rows of the window are correlated, so the standard
error of their mean is not std/√N. With C(t) = (1/N) Σ (x_i − x̄)(x_{i+t} − x̄) and ρ(t) = C(t)/C(0), the
integrated autocorrelation time is τ_int = 1/2 + Σ_{t=1}^{M} ρ(t) with Sokal's automatic window, the
smallest M ≥ 5 τ_int(M) (cut at N/2 and flagged unreliable if none); **SE = s √(2 τ_int / N)**,
s² = C(0). τ_int is given in seconds (rows × %g s). **Steady-state check**: the means of the first
and second half of the window, each with its own SE; pass when |difference| ≤ 2 √(SE₁² + SE₂²).
A difference of two runs d = a − b has SE √(SE_a² + SE_b²); two runs **agree** when |d| ≤ 2 SE.
Ratios propagate relative SEs in quadrature.
""" % R.ROW

MEASURES = """\
- **Surface frame**: a straight line fitted (least squares) to the averaged free surface
  (`/maps/surface_x`, `/maps/surface_z`) without the points within %d bins of the drum wall; t its unit
  tangent pointing downhill (towards the foot of the avalanche), n the unit normal out of the bed, P0 the
  foot of the perpendicular from the drum centre onto the line. A point has s = (p − P0)·t and
  h = (p − P0)·n; the profile spans s_c ± L and **u = (s − s_c)/L** runs from −1 (top) to +1 (foot).
- **S-shape**: h = c0 + c1 u + c2 u² + c3 u³ fitted to the same profile points; **c3** (mm) is the
  deviation the cubic term makes at the profile's ends. Its SE is the fit's (residual variance ×
  (AᵀA)⁻¹; the points come from neighbouring bins and are not independent: rough). **Flat**: |c3| below
  half a bead diameter (d/2 = 1.25 mm, the surface is found on a grid of one diameter) beyond 2 SE;
  **S-shaped**: |c3| above d/2 beyond 2 SE.
- **Normal line**: the line through P0 + s_off t along −n, sampled every bin/4 (nearest bin). Along it
  the **surface** is where `solid_fraction` first reaches half of the bulk value (its 90th percentile
  over the map), the **surface flow speed** is the largest `flow_speed` within %d bins below it, and the
  **flowing-layer thickness** is the depth below the surface where `flow_speed` first falls below
  **%g ×** the surface flow speed. The **strain-rate maximum depth** is the depth of the largest
  `strain_rate` within twice the thickness. Taken on the line through the drum centre (s_off = s_c).
- **Flowing layer (region)**: the bins with `flow_speed` ≥ %g × its 95th percentile over the map. Its
  **granular temperature** and **strain rate** are `particle_count`-weighted means over those bins;
  **uniformity** of the strain rate is its weighted coefficient of variation there (lower = more uniform).
- **Peak location** (granular temperature, strain rate): u of the maximum of the map smoothed by a 3 × 3
  box over occupied bins; **at the foot** when u ≥ %g (the lowest quarter of the surface).
- **Liquid core vs outer**: e = distance of a bin to the bed's edge, min(R − |x|, depth below the fitted
  surface line); core = bins with e in the top third of the bed's bins, outer = the bottom third;
  **C = (L_core − L_outer) / L_bed** with L the `particle_count`-weighted `liquid_per_particle`. C > 0:
  liquid in the core; C < 0: in the outer region.
- **Bridge volumes** (bridge_volume_histogram.csv, 40 bins of V_b/V_max, rows of the window): per row the
  **top-bin fraction** (bridges in [0.975, 1]), the mean and the **skewness** of V_b/V_max (bin centres);
  window means with their autocorrelation SE. **Single peak at V_max**: top-bin fraction ≥ %g;
  **smooth**: top-bin fraction < %g; **right-skewed**: skewness > 0. **Bridge at every contact**:
  series `bridges` / `contacts` (touching particle pairs; a bridge outlives its contact until rupture,
  so the ratio can exceed 1) ≥ %g.
- **Uncertainty of map numbers ("halves")**: maps.h5 holds a single 0.3-s average, so there is no
  statistical error. Each map number is taken again on the upper and the lower half of the surface (the
  normal lines at s_c ∓ L/4; the region's bins with s < s_c and s ≥ s_c) and its uncertainty is half
  the difference of the two, floored at the sampling step bin/4 for depths and at one bin for peak
  locations. This is the along-surface variation of the measure, a rough stand-in for an error bar.
- **Verdicts**: a claimed difference, trend or threshold is **reproduced** when it has the claimed sign
  beyond 2 combined SE, **not reproduced** when it has the opposite sign beyond 2 SE, **inconclusive**
  otherwise (the reason gives the numbers). A trend is judged on its last − first setting, and is not
  reproduced if two neighbouring settings reverse it beyond 2 SE.
""" % (M.WALL_MARGIN, M.SURFACE_DEPTH, M.LAYER_FRACTION, M.LAYER_FRACTION, C.FOOT, C.PEAK_AT_VMAX,
       C.SMOOTH_TOP, C.EVERY_CONTACT)


def write(campaign, claims, figures, path):
    c = campaign
    lines = ["# wetdem validation report", "",
             "Generated by `validation/report` from the run files under `validation/runs/` (do not edit; "
             "regenerate with `validation/report`, check with `validation/report --check`). The paper and "
             "its claims: `../shared/PAPER.md` (\"What the paper reports\").", "",
             "## Protocol", "", PROTOCOL.rstrip(), "",
             "## Runs", ""]
    n_all = len(R.expected())
    lines.append("%d of %d runs present, %d running (series.csv but no summary.json), %d pending."
                 % (len(c.present), n_all, len(c.running), len(c.pending) + len(c.unreadable)))
    lines.append("")
    for g, what, _ in R.LAYOUT:
        lines.append("- `%s`: %s" % (g, what))
    lines.append("")
    header = ["run", "code", "turned for (s)", "window (s)", "samples", "angle (°)", "τ_int (s)",
              "steady state (2nd − 1st half)", "liquid drift", "bridges", "code commits (every binary that advanced the run)"]
    rows = [run_row(c.present[k]) for k in R.expected() if k in c.present]
    lines += table(header, rows) if rows else ["No run has finished yet."]
    lines.append("")
    absent = [(k, "running") for k in c.running] + [(k, "pending") for k in c.pending] + \
             [(k, "unreadable summary.json (%s)" % e) for k, e in sorted(c.unreadable.items())]
    if absent:
        order = {k: i for i, k in enumerate(R.expected())}
        lines.append("Not yet available:")
        lines.append("")
        lines += ["- `%s`: %s" % (k, s) for k, s in sorted(absent, key=lambda a: order[a[0]])]
        lines.append("")
    lines += ["## Claims of the paper", "",
              "One row per checkable claim of \"What the paper reports\" (PAPER.md) and per number of the "
              "paper's text; \"(text)\" marks claims from the paper's text only. Measures and verdict "
              "rules: see \"Measures\" below. Angles ± their autocorrelation SE; map numbers ± their rough "
              "\"halves\" uncertainty.", ""]
    counts = {}
    rows = []
    for i, row in enumerate(claims.rows, 1):
        counts[row.verdict.kind] = counts.get(row.verdict.kind, 0) + 1
        rows.append([str(i), row.fig, row.claim, row.measured or "—", row.verdict.text()])
    lines += table(["#", "fig.", "claim", "measured", "verdict"], rows)
    lines.append("")
    lines.append("Verdicts: " + ", ".join("%s %d" % (k, counts.get(k, 0)) for k in
                                          ("reproduced", "not reproduced", "inconclusive", "pending")) + ".")
    lines += ["", "## Cross-code comparison and rolling model", "",
              "Angle of repose over each run's last %g s; d = first − second, SE = √(SE₁² + SE₂²)." % R.WINDOW, ""]
    lines += table(["comparison", "first (°)", "second (°)", "d (°)", "verdict"], cross_code(c))
    lines += ["", "## Mesh walls (issue #17)", "",
              "Not a claim of the paper: issue #17 (item 4) asks that the paper's drum with its walls from an STL "
              "mesh (`drivers/cases/drum_stl.toml`: `drivers/cases/drum.stl` from `scripts/make_drum_stl`, the shell "
              "and both end plates; the physical parameters of `drum.toml`) give the analytic drum's dry 25 RPM angle "
              "within 2 combined standard errors over the same window. Angle of repose over each run's last %g s ± "
              "its autocorrelation SE; d = STL − analytic, SE = √(SE₁² + SE₂²); **reproduced** when |d| ≤ 2 SE, "
              "**not reproduced** otherwise. The runs' lengths and steady-state checks are in \"Runs\" above."
              % R.WINDOW, ""]
    lines += table(["claim", "runs", "STL mesh (°)", "analytic (°)", "d (°)", "verdict"], mesh_rows(claims))
    lines += ["", "## Statistics", "", STATISTICS.rstrip(), "", "## Measures", "", MEASURES.rstrip(), "",
              "## Figures", "",
              "Drawn by `scripts/plot` from the runs present (error bars: autocorrelation SE of the window "
              "mean; the angle is the window mean)."]
    lines.append("")
    for name in FIGURES:
        if name in figures:
            lines.append("- [%s](%s)" % (FIGURE_TEXT[name], name))
        else:
            lines.append("- %s: pending (no runs to draw it from)" % FIGURE_TEXT[name])
    text = "\n".join(lines) + "\n"
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(text)
    return text
