# The paper's Figs. 2-7 from the campaign's runs, drawn by scripts/plot with standard-error bars.
"""Each figure is scripts/plot's own function, given the runs of one sweep (so that its grouping has
nothing to choose) with the angle replaced by the window mean and its error bar by the autocorrelation
standard error (runs.Window)."""
import contextlib
import io
import os

from .runs import PLOT, REFERENCE_WET

FIGURES = ["fig2_angle_vs_rpm.png", "fig2_surface_profiles.png", "fig3_flow_maps.png", "fig4_angle_vs_beta.png",
           "fig5_bridge_pdf.png", "fig6_angle_vs_capillary_force.png", "fig7_maps.png", "angle_series.png"]


def unique(runs):
    """The runs without repeats (the Bo = 0.684 point of the Bond sweep is a run of wet_beta_cd)."""
    seen, out = set(), []
    for run in runs:
        if id(run) not in seen:
            seen.add(id(run))
            out.append(run)
    return out


def _runs(campaign, group, extra=()):
    keys = sorted(k for k in campaign.present if k.startswith(group + "/")) + [k for k in extra if k in campaign.present]
    out = []
    for k in keys:
        r = campaign.get(k)
        run = r.run
        run.angle, run.angle_err = r.window.angle.mean, r.window.angle.se
        run.window_start = r.window.start
        out.append(run)
    return out


def draw(campaign, out):
    """Write every figure the present runs allow into out; returns the file names written (sorted)."""
    PLOT.ERROR_BARS = "autocorrelation standard error of the window mean"
    dry = _runs(campaign, "dry_rpm")
    beta_cd = _runs(campaign, "wet_beta_cd")
    bond = _runs(campaign, "wet_bond", [REFERENCE_WET])
    jobs = [(PLOT.fig2, dry), (PLOT.fig3, dry), (PLOT.fig4, beta_cd + dry), (PLOT.fig5, beta_cd),
            (PLOT.fig6, bond + dry), (PLOT.fig7, bond), (PLOT.angle_series, unique(dry + beta_cd + bond))]
    written = []
    for fn, runs in jobs:
        if not runs:
            continue
        try:
            with contextlib.redirect_stderr(io.StringIO()):
                written += fn(runs, out)
        except PLOT.Skip:
            pass
    return sorted(os.path.basename(p) for p in written)
