# The campaign's run layout (validation/runs/...), reading each run present, and its window numbers.
"""Runs of the validation campaign and the numbers taken from their series over the angle window.

A wetdem run counts as present when its directory holds summary.json (a finished or stopped run);
a directory with only series.csv is "running". It is read through scripts/plot's Run class (the
same reading, Fr, Bo and grouping as the figures). Peer runs (LAMMPS, LIGGGHTS) hold summary.json
and series.csv with time,angle_of_repose_deg only.
The window is the last WINDOW s of each run's series, whatever its length.
"""
import importlib.machinery
import importlib.util
import json
import math
import os
import tomllib

import numpy as np

from . import stats

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WINDOW = 3.0           # s, the angle (and every series number) is averaged over the last WINDOW s
SETTLE = 0.125         # s, the protocol's settle time, when neither summary.json nor case.toml gives it
ROW = 0.01             # s between series rows (the protocol's output interval)


def load_plot():
    """scripts/plot as a module (it has no .py suffix)."""
    path = os.path.join(REPO, "scripts", "plot")
    loader = importlib.machinery.SourceFileLoader("wetdem_plot", path)
    spec = importlib.util.spec_from_loader("wetdem_plot", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


PLOT = load_plot()


def _g(v):
    return "%g" % v


# group -> (what it is, [run directory names]) in the order of the report
LAYOUT = [
    ("dry_rpm", "dry drum, 5-45 RPM (Figs. 2, 3)", ["drum.rpm=%d" % r for r in (5, 15, 25, 35, 45)]),
    ("wet_beta_cd", "wet drum at 25 RPM, beta x C_D (Figs. 4, 5)",
     ["liquid.beta=%s_liquid.distribution_coefficient=%s" % (_g(b), _g(c))
      for b in (0.03, 0.058, 0.1, 0.3, 0.6) for c in (0.0, 0.5, 1.0)]),
    ("wet_bond", "wet drum at 25 RPM, beta = 0.6, C_D = 0.5, Bo = 0.171, 0.342, 1.367 (Figs. 6, 7; "
     "Bo = 0.684 is wet_beta_cd/liquid.beta=0.6_liquid.distribution_coefficient=0.5)",
     ["liquid.surface_tension=%s" % s for s in ("0.0046475", "0.009295", "0.03718")]),
    ("dry_rolling", "dry drum at 25 RPM with the constant-torque rolling law",
     ["particle.rolling_model=constant_torque"]),
    ("dry_mesh", "dry drum at 25 RPM with its walls from an STL mesh (drivers/cases/drum_stl.toml; issue #17)",
     ["drum.analytic_walls=false"]),
    ("peers", "LAMMPS and LIGGGHTS, dry drum (wetdem's angle routine on their dumps)",
     ["lammps_rpm=5", "lammps_rpm=25", "lammps_rpm=45", "liggghts_rpm=25"]),
]
REFERENCE_WET = "wet_beta_cd/liquid.beta=0.6_liquid.distribution_coefficient=0.5"   # Bo = 0.684
MESH_DRUM = "dry_mesh/drum.analytic_walls=false"   # the STL drum, compared with dry_rpm/drum.rpm=25
ROLLING_DRUM = "dry_rolling/particle.rolling_model=constant_torque"   # the 25 RPM drum, constant-torque rolling


def expected():
    """Every run key 'group/name' of the campaign, in report order."""
    return [g + "/" + n for g, _, names in LAYOUT for n in names]


class Window:
    """Numbers of one series over its last WINDOW s."""

    def __init__(self, series, settle, end=None):
        t = series.get("time", np.array([]))
        self.last = float(t[-1]) if len(t) else math.nan
        self.end = end if end is not None and np.isfinite(end) else self.last
        self.settle = settle
        self.turned = self.end - settle
        self.start = self.last - WINDOW
        sel = t >= self.start - 1e-9
        self.rows = int(sel.sum())
        self.short = self.turned < WINDOW - 1e-9      # the window reaches into the spin-up or settling
        a = series.get("angle_of_repose_deg", np.full(len(t), math.nan))[sel]
        self.angle = stats.Mean(a)
        self.steady = stats.SteadyState(a)
        self.column = {k: v[sel] for k, v in series.items()}

    def mean_of(self, name):
        return stats.Mean(self.column[name]) if name in self.column else stats.Mean([])

    def ratio(self, num, den):
        if num not in self.column or den not in self.column:
            return stats.Mean([])
        d = self.column[den]
        with np.errstate(divide="ignore", invalid="ignore"):
            return stats.Mean(np.where(d > 0, self.column[num] / d, np.nan))


def case_settle(path):
    p = os.path.join(path, "case.toml")
    try:
        with open(p, "rb") as f:
            return float(tomllib.load(f)["drum"]["settle_time"])
    except (OSError, KeyError, TypeError, ValueError, tomllib.TOMLDecodeError):
        return math.nan


class WetdemRun:
    """A wetdem run: scripts/plot's Run plus the window numbers."""
    peer = False

    def __init__(self, key, path):
        self.key, self.path = key, path
        self.run = PLOT.Run(path)
        s = self.run.summary
        settle = PLOT.number(s, "settle_time")
        if not np.isfinite(settle):
            settle = case_settle(path)
        self.settle = settle if np.isfinite(settle) else SETTLE
        self.window = Window(self.run.series, self.settle, PLOT.number(s, "simulated_time"))
        self.bridges = self.window.mean_of("bridges")
        self.bridges_per_contact = self.window.ratio("bridges", "contacts")
        self.drift = PLOT.number(s, "liquid_relative_drift")
        self.code = "wetdem"
        self.version = str(s.get("wetdem_version", "")) or None
        self.commit = commits_label(s)


def commits_label(summary):
    """The commits that made a run, short: every binary that advanced it (run_commits, oldest
    first, "+modified" kept), else the one that wrote the summary (git_commit), else None."""
    commits = str(summary.get("run_commits", "")).split()
    if not commits and summary.get("git_commit"):
        commits = [str(summary["git_commit"]) + ("+modified" if summary.get("git_tree_modified") else "")]
    short = [c.split("+")[0][:10] + ("+modified" if c.endswith("+modified") else "") for c in commits]
    return ", ".join(short) or None


class PeerRun:
    """A LAMMPS or LIGGGHTS run: summary.json and series.csv (time, angle_of_repose_deg)."""
    peer = True

    def __init__(self, key, path):
        self.key, self.path = key, path
        with open(os.path.join(path, "summary.json")) as f:
            self.summary = json.load(f)
        s = self.summary
        series = PLOT.read_csv(os.path.join(path, "series.csv"))
        settle = PLOT.number(s, "settle_time")
        self.settle = settle if np.isfinite(settle) else SETTLE
        end = PLOT.number(s, "end_time")
        self.window = Window(series, self.settle, end if np.isfinite(end) else PLOT.number(s, "simulated_time"))
        self.code = str(s.get("code", key.split("/")[1].split("_")[0]))
        self.version = str(s.get("code_version", "")) or None
        self.commit = None
        self.drift = math.nan
        self.bridges = self.bridges_per_contact = stats.Mean([])
        self.rpm = PLOT.number(s, "rpm")
        self.rolling_model = s.get("rolling_model")


class Campaign:
    """The runs found under a runs directory: present (key -> run), running and pending keys."""

    def __init__(self, root):
        self.root = root
        self.present, self.running, self.pending, self.unreadable = {}, [], [], {}
        for key in expected():
            path = os.path.join(root, key)
            if os.path.isfile(os.path.join(path, "summary.json")):
                try:
                    cls = PeerRun if key.startswith("peers/") else WetdemRun
                    self.present[key] = cls(key, path)
                except (OSError, ValueError, KeyError) as e:
                    self.unreadable[key] = type(e).__name__
            elif os.path.isfile(os.path.join(path, "series.csv")):
                self.running.append(key)
            else:
                self.pending.append(key)

    def get(self, key):
        return self.present.get(key)

    def missing(self, keys):
        return [k for k in keys if k not in self.present]

    def angle_difference(self, a_key, b_key):
        """(angle a, angle b, d = a - b, SE of d) over the runs' windows; None if one is missing."""
        if self.missing([a_key, b_key]):
            return None
        a, b = self.get(a_key).window.angle, self.get(b_key).window.angle
        return (a, b) + stats.difference(a.mean, a.se, b.mean, b.se)


def dry_key(rpm):
    return "dry_rpm/drum.rpm=%d" % rpm


def peer_key(code, rpm):
    return "peers/%s_rpm=%d" % (code, rpm)


def beta_cd_key(beta, cd):
    return "wet_beta_cd/liquid.beta=%s_liquid.distribution_coefficient=%s" % (_g(beta), _g(cd))


BOND_KEYS = ["wet_bond/liquid.surface_tension=0.0046475", "wet_bond/liquid.surface_tension=0.009295",
             REFERENCE_WET, "wet_bond/liquid.surface_tension=0.03718"]     # Bo = 0.171, 0.342, 0.684, 1.367
BOND_NOMINAL = [0.171, 0.342, 0.684, 1.367]
