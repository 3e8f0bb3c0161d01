#!/usr/bin/python3
"""Plot a wetdem drum run: the bed cross-section and the kinetic energy over time.

    /usr/bin/python3 scripts/plot_bed.py RUN_DIR [--radius R | --case CASE.toml] [--color speed|film]
                                         [--out-dir DIR]

Reads RUN_DIR/final.csv (header id,x,y,z,vx,vy,vz,wx,wy,wz,radius,film), RUN_DIR/series.csv
(columns include time and kinetic_energy) and, if present, RUN_DIR/summary.json.
Writes RUN_DIR/bed.png and RUN_DIR/kinetic_energy.png (or into --out-dir) and prints their paths.

The drum axis is y, gravity points along -z and the drum centre is the origin, so the bed is drawn
in the x-z plane: every particle as a circle of its own radius (all axial positions overlaid, the
nearest to the viewer on top), coloured by its speed |v|, with the drum outline. The drum radius
comes from --radius, else from summary.json, else from drum.radius of --case, else 0.0605 m (the
reference drum).

Use /usr/bin/python3: the python3 found first on PATH may lack matplotlib.
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after use("Agg"))
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402

DEFAULT_RADIUS = 0.0605  # m, reference drum (PAPER.md)


def read_csv_columns(path):
    """Return {column name: numpy array of floats}; lines starting with '#' are skipped."""
    with open(path, newline="") as f:
        rows = [line for line in f if line.strip() and not line.lstrip().startswith("#")]
    reader = csv.reader(rows)
    try:
        header = [h.strip() for h in next(reader)]
    except StopIteration:
        sys.exit("plot_bed: %s is empty" % path)
    data = [[] for _ in header]
    for lineno, row in enumerate(reader, start=2):
        if len(row) != len(header):
            sys.exit("plot_bed: %s line %d has %d fields, header has %d"
                     % (path, lineno, len(row), len(header)))
        for k, v in enumerate(row):
            data[k].append(float(v))
    return {h: np.asarray(d, dtype=float) for h, d in zip(header, data)}


def require(cols, names, path):
    missing = [n for n in names if n not in cols]
    if missing:
        sys.exit("plot_bed: %s lacks column(s) %s (has %s)"
                 % (path, ", ".join(missing), ", ".join(cols)))


def find_number(obj, keys):
    """Depth-first search of nested dicts for the first numeric value under one of `keys`."""
    if isinstance(obj, dict):
        for k in keys:
            v = obj.get(k)
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                return float(v)
        for v in obj.values():
            found = find_number(v, keys)
            if found is not None:
                return found
    return None


def drum_radius_from_summary(summary):
    """Accept {"drum": {"radius": R}}, {"drum_radius": R} or {"drum_radius_m": R}."""
    if not isinstance(summary, dict):
        return None
    drum = summary.get("drum")
    if isinstance(drum, dict):
        r = find_number(drum, ["radius", "radius_m", "R"])
        if r is not None:
            return r
    return find_number(summary, ["drum_radius", "drum_radius_m"])


def drum_radius_from_case(path):
    """drum.radius of a case file, or None (no such key, or no tomllib before Python 3.11)."""
    try:
        import tomllib
    except ImportError:
        return None
    try:
        with open(path, "rb") as f:
            case = tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError) as e:
        print("plot_bed: ignoring case file %s (%s)" % (path, e), file=sys.stderr)
        return None
    r = case.get("drum", {}).get("radius")
    return float(r) if isinstance(r, (int, float)) and not isinstance(r, bool) else None


def plot_bed(final, path_png, radius, color, title):
    x, y, z, r = final["x"], final["y"], final["z"], final["radius"]
    if color == "speed":
        values = np.sqrt(final["vx"] ** 2 + final["vy"] ** 2 + final["vz"] ** 2)
        label, cmap = "speed |v| (m/s)", "viridis"
    else:
        values = final["film"]
        label, cmap = "film volume (m$^3$)", "Blues"
    # With x to the right and z up, a right-handed viewer sits on the -y side. Draw the far
    # particles (large y) first so those nearest the viewer (small y) end up on top.
    order = np.argsort(-y, kind="stable")
    mm = 1e3
    fig, ax = plt.subplots(figsize=(6.4, 6.0))
    circles = EllipseCollection(widths=2 * r[order] * mm, heights=2 * r[order] * mm,
                                angles=np.zeros(len(order)), units="xy",
                                offsets=np.column_stack([x[order] * mm, z[order] * mm]),
                                offset_transform=ax.transData, cmap=cmap,
                                edgecolors="k", linewidths=0.1)
    circles.set_array(values[order])
    if len(values) and np.ptp(values) == 0:
        circles.set_clim(values[0] - 0.5 if values[0] == 0 else 0.9 * values[0],
                         values[0] + 0.5 if values[0] == 0 else 1.1 * values[0])
    ax.add_collection(circles)
    t = np.linspace(0.0, 2.0 * math.pi, 721)
    ax.plot(radius * mm * np.cos(t), radius * mm * np.sin(t), color="0.2", linewidth=1.2)
    lim = 1.05 * radius * mm
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("z (mm)")
    ax.set_title(title, fontsize=10)
    fig.colorbar(circles, ax=ax, label=label, shrink=0.85)
    fig.tight_layout()
    fig.savefig(path_png, dpi=150)
    plt.close(fig)


def plot_energy(series, path_png, title):
    t, ke = series["time"], series["kinetic_energy"]
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    ax.plot(t, ke, color="C0", linewidth=1.2)
    if len(ke) and np.all(ke > 0):
        ax.set_yscale("log")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("kinetic energy (J)")
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path_png, dpi=150)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run_dir", help="output directory of a wetdem run (--out DIR)")
    ap.add_argument("--radius", type=float, default=None,
                    help="drum radius in m (default: from summary.json, else %g)" % DEFAULT_RADIUS)
    ap.add_argument("--case", default=None,
                    help="case file (TOML) whose drum.radius is used when summary.json has none")
    ap.add_argument("--color", choices=["speed", "film"], default="speed",
                    help="what the circles' colour shows (default speed)")
    ap.add_argument("--out-dir", default=None, help="where to write the PNGs (default RUN_DIR)")
    args = ap.parse_args()

    final_path = os.path.join(args.run_dir, "final.csv")
    series_path = os.path.join(args.run_dir, "series.csv")
    summary_path = os.path.join(args.run_dir, "summary.json")
    for p in (final_path, series_path):
        if not os.path.isfile(p):
            sys.exit("plot_bed: %s not found" % p)

    summary = None
    if os.path.isfile(summary_path):
        with open(summary_path) as f:
            try:
                summary = json.load(f)
            except json.JSONDecodeError as e:
                print("plot_bed: ignoring unreadable %s (%s)" % (summary_path, e), file=sys.stderr)
    radius = args.radius
    if radius is None:
        radius = drum_radius_from_summary(summary)
    if radius is None and args.case:
        radius = drum_radius_from_case(args.case)
    if radius is None:
        radius = DEFAULT_RADIUS

    final = read_csv_columns(final_path)
    require(final, ["x", "y", "z", "vx", "vy", "vz", "radius"]
            + (["film"] if args.color == "film" else []), final_path)
    series = read_csv_columns(series_path)
    require(series, ["time", "kinetic_energy"], series_path)

    out_dir = args.out_dir or args.run_dir
    os.makedirs(out_dir, exist_ok=True)
    bed_png = os.path.join(out_dir, "bed.png")
    ke_png = os.path.join(out_dir, "kinetic_energy.png")

    t_end = series["time"][-1] if len(series["time"]) else float("nan")
    run_name = os.path.basename(os.path.normpath(args.run_dir))
    plot_bed(final, bed_png, radius, args.color,
             "%s: %d particles, t = %.4g s\ndrum R = %.1f mm, seen along its axis (y)"
             % (run_name, len(final["x"]), t_end, radius * 1e3))
    plot_energy(series, ke_png, "%s: kinetic energy" % run_name)
    print(bed_png)
    print(ke_png)


if __name__ == "__main__":
    main()
