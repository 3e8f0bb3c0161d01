#!/usr/bin/python3
"""Write a synthetic wetdem run directory that follows the output contract, for testing scripts/plot.

    /usr/bin/python3 tests/cli/fake_run.py OUT_DIR [--rpm 25] [--wet] [--beta 0.6] [--cd 0.5]
                                           [--sigma 0.01859] [--end-time 1.0] [--no-maps] [--seed N]
    /usr/bin/python3 tests/cli/fake_run.py --paper-set DIR     # dry RPM sweep + beta x C_D + Bo sweep
    /usr/bin/python3 tests/cli/fake_run.py --validation-set DIR [--end-time 4.125]
                                           # the same in validation/runs's layout, + rolling, mesh and peer runs

The numbers are made up but shaped like the paper's (angle rising with RPM and Bo, a flowing layer
along a tilted, S-shaped surface at high RPM, bridge volumes peaked at V_max for small beta), so the
figures drawn from them can be looked at. Files written (see README "Figures and sweeps"):
summary.json, series.csv, bridge_volume_histogram.csv (wet), maps.h5 (unless --no-maps),
snapshot_000000.h5 and snapshot_000001.h5, final.csv, case.toml (drum section only).
"""
import argparse
import json
import math
import os

import h5py
import numpy as np

G = 9.81
N_BINS = 40


def surface_height(x, radius, angle_deg, s_amp):
    """z of the free surface at x: a line through (0, c) falling towards +x, plus an S-shaped term."""
    slope = math.tan(math.radians(angle_deg))
    u = x / radius
    return -0.18 * radius - slope * x + s_amp * radius * (u ** 3 - 0.6 * u)


def make_run(out, rpm=25.0, wet=False, beta=0.6, cd=0.5, sigma=0.01859, end_time=1.0,
             maps=True, seed=1, drum_radius=0.0605, drum_width=0.022, r=1.25e-3):
    os.makedirs(out, exist_ok=True)
    rng = np.random.default_rng(seed)
    rho, theta = 2500.0, 20.0
    omega = 2.0 * math.pi * rpm / 60.0
    froude = math.sqrt(omega ** 2 * drum_radius / G)
    cos_t = math.cos(math.radians(theta))
    bond = 3.0 * sigma * cos_t / (2.0 * r * r * rho * G) if wet else 0.0
    f_cap = 2.0 * math.pi * r * sigma * cos_t if wet else 0.0
    v_max = beta * r ** 3
    angle = 24.0 + 0.22 * rpm + (7.0 * bond if wet else 0.0) - (4.0 * beta * cd if wet else 0.0)
    s_amp = 0.9 * froude ** 2 / (1.0 + bond)
    layer = (0.08 + 0.25 * froude) * drum_radius / (1.0 + 0.3 * bond)
    settle = 0.1 * end_time
    window_start = settle + 0.4 * (end_time - settle)

    # --- series.csv -------------------------------------------------------------------------
    times = np.round(np.arange(0.0, end_time + 1e-9, 0.01), 10)
    n_part = 6494
    ang_series = np.where(times > settle + 0.05,
                          angle + 1.2 * rng.standard_normal(len(times)) - 8.0 * np.exp(-(times - settle) / 0.1),
                          np.nan)
    ang_win = ang_series[times >= window_start]
    ang_mean = float(np.nanmean(ang_win)) if np.any(np.isfinite(ang_win)) else float("nan")
    ang_std = float(np.nanstd(ang_win)) if np.any(np.isfinite(ang_win)) else float("nan")
    n_bridges = (9000 if cd < 0.75 else 2300) if wet else 0
    liquid_total = n_part * 0.05 * 4.0 / 3.0 * math.pi * r ** 3 if wet else 0.0
    bridge_vol = n_bridges * 0.5 * v_max if wet else 0.0
    header = ["time", "kinetic_energy", "particles", "contacts", "steps_per_second", "imbalance",
              "wall_angle_deg", "rebuilds", "total_liquid", "film_volume", "bridge_volume", "bridges",
              "mean_bridge_volume", "bridges_per_particle", "liquid_drift", "angle_of_repose_deg"]
    with open(os.path.join(out, "series.csv"), "w") as f:
        f.write(",".join(header) + "\n")
        for t, a in zip(times, ang_series):
            ke = 1e-4 * (1.0 + 0.1 * math.sin(20 * t))
            row = [t, ke, n_part, 16000, 1.0e4, 1.02, math.degrees(omega * max(t - settle, 0.0)), 10,
                   liquid_total, liquid_total - bridge_vol, bridge_vol, n_bridges,
                   bridge_vol / n_bridges if n_bridges else 0.0, n_bridges / n_part, 1e-15 if wet else 0.0, a]
            f.write(",".join("nan" if isinstance(v, float) and math.isnan(v) else repr(v) for v in row) + "\n")

    # --- bridge_volume_histogram.csv -----------------------------------------------------------
    if wet:
        edges = np.linspace(0.0, 1.0, N_BINS + 1)
        names = ["vb_over_vmax_%.3f_%.3f" % (lo, hi) for lo, hi in zip(edges[:-1], edges[1:])]
        centres = 0.5 * (edges[:-1] + edges[1:])
        if beta <= 0.06:
            shape = np.zeros(N_BINS)
            shape[-1] = 1.0
        else:
            k = 1.8 + 2.0 * (0.6 / beta)
            shape = centres ** (k - 1) * np.exp(-centres * k / 0.35)
            shape[-1] += 0.05 * shape.max()
        shape /= shape.sum()
        with open(os.path.join(out, "bridge_volume_histogram.csv"), "w") as f:
            f.write(",".join(["time"] + names) + "\n")
            for t in times:
                counts = rng.multinomial(n_bridges, shape) if t > 0 else np.zeros(N_BINS, int)
                f.write(",".join([repr(float(t))] + [str(int(c)) for c in counts]) + "\n")

    # --- maps.h5 --------------------------------------------------------------------------------
    if maps:
        b = 2.0 * r
        nx = int(round(2 * drum_radius / b))
        x = -drum_radius + b * (np.arange(nx) + 0.5)
        z = x.copy()
        X, Z = np.meshgrid(x, z)                       # shape (nz, nx)
        zs = surface_height(X, drum_radius, angle, s_amp)
        inside = X ** 2 + Z ** 2 < (drum_radius - 0.5 * r) ** 2
        depth = zs - Z                                 # > 0 below the surface
        bed = inside & (depth > -1.5 * r)
        phi = np.where(bed, 0.6 / (1.0 + np.exp(-depth / (0.6 * r))), np.nan)
        along = np.exp(-np.clip(depth, 0, None) / layer) * (1.0 - 0.5 * (X / drum_radius) ** 2)
        speed = np.where(bed, (0.02 + 0.6 * froude) * along + 1e-4, np.nan)
        tan_a = math.tan(math.radians(angle))
        ux, uz = 1.0 / math.sqrt(1 + tan_a ** 2), -tan_a / math.sqrt(1 + tan_a ** 2)
        foot = np.exp(-((X - 0.55 * drum_radius) / (0.25 * drum_radius)) ** 2)
        temp = np.where(bed, (0.02 * speed ** 2) * (1.0 + 3.0 * foot) + 1e-8, np.nan)
        gz, gx = np.gradient(np.nan_to_num(speed), b, b)
        strain = np.where(bed, np.hypot(gx, gz) / math.sqrt(2.0), np.nan)
        v_p = 4.0 / 3.0 * math.pi * r ** 3
        lpp = np.where(bed & wet, 0.05 * v_p * (0.6 + 0.8 * np.clip(depth / (0.5 * drum_radius), 0, 1)
                                                * (1 - bond) + 0.5 * bond * (X ** 2 + Z ** 2) / drum_radius ** 2),
                       np.nan if wet else 0.0)
        lpp = np.where(bed, lpp, np.nan)
        count = np.where(bed, phi * b * b * drum_width / v_p, np.nan)
        sx = np.linspace(-0.85, 0.85, 35) * drum_radius
        sz = surface_height(sx, drum_radius, angle, s_amp)
        keep = sx ** 2 + sz ** 2 < (0.97 * drum_radius) ** 2
        with h5py.File(os.path.join(out, "maps.h5"), "w") as h:
            g = h.create_group("maps")
            for name, arr in [("solid_fraction", phi), ("flow_speed", speed),
                              ("flow_velocity_x", speed * ux), ("flow_velocity_z", speed * uz),
                              ("granular_temperature", temp), ("strain_rate", strain),
                              ("liquid_per_particle", lpp), ("liquid_per_volume", lpp * phi / v_p),
                              ("bridges_per_particle", np.where(bed, 3.0 if wet else 0.0, np.nan)),
                              ("particle_count", count)]:
                g.create_dataset(name, data=np.asarray(arr, dtype=np.float64))
            g.create_dataset("x", data=x)
            g.create_dataset("z", data=z)
            g.create_dataset("surface_x", data=sx[keep])
            g.create_dataset("surface_z", data=sz[keep])
            g.attrs["window_start"] = max(end_time - 0.3, 0.0)
            g.attrs["window_end"] = end_time
            g.attrs["samples"] = 30
            g.attrs["bin"] = b
            g.attrs["drum_radius"] = drum_radius
            g.attrs["angle_of_repose_deg"] = angle

    # --- snapshots and final.csv ------------------------------------------------------------------
    pts = []
    step = 2.05 * r
    for zz in np.arange(-drum_radius + r, drum_radius, step * 0.866):
        shift = 0.5 * step if int(round((zz + drum_radius) / (step * 0.866))) % 2 else 0.0
        for xx in np.arange(-drum_radius + r + shift, drum_radius, step):
            if xx ** 2 + zz ** 2 < (drum_radius - r) ** 2 and zz < surface_height(xx, drum_radius, angle, s_amp):
                pts.append((xx, zz))
    pts = np.array(pts)
    n = len(pts)
    pos = np.column_stack([pts[:, 0], rng.uniform(-drum_width / 2 + r, drum_width / 2 - r, n), pts[:, 1]])
    depth_p = surface_height(pos[:, 0], drum_radius, angle, s_amp) - pos[:, 2]
    fs = (0.02 + 0.6 * froude) * np.exp(-depth_p / layer)
    vel = np.column_stack([omega * pos[:, 2] + fs, np.zeros(n), -omega * pos[:, 0] - fs * 0.5])
    v_p = 4.0 / 3.0 * math.pi * r ** 3
    liquid = (0.05 * v_p * (0.5 + rng.uniform(0, 1, n) * (1 + np.hypot(pos[:, 0], pos[:, 2]) / drum_radius * bond))
              if wet else np.zeros(n))
    for k, t in enumerate([0.0, end_time]):
        with h5py.File(os.path.join(out, "snapshot_%06d.h5" % k), "w") as h:
            h.attrs["time"] = t
            h.attrs["step"] = int(round(t / 2.5e-6))
            p = h.create_group("particles")
            p["id"] = np.arange(n, dtype=np.int64)
            p["position"] = pos
            p["velocity"] = vel
            p["radius"] = np.full(n, r)
            p["film"] = 0.6 * liquid
            p["liquid"] = liquid
            p["flow_velocity"] = np.column_stack([fs, np.zeros(n), -0.5 * fs])
            p["flow_speed"] = fs * math.sqrt(1.25)
            p["granular_temperature"] = 0.02 * fs ** 2
            p["bridges"] = np.full(n, 3 if wet else 0, dtype=np.int64)
    with open(os.path.join(out, "final.csv"), "w") as f:
        f.write("id,x,y,z,vx,vy,vz,wx,wy,wz,radius,film\n")
        for i in range(n):
            f.write("%d,%r,%r,%r,%r,%r,%r,0,0,0,%r,%r\n" % (i, *pos[i], *vel[i], r, 0.6 * liquid[i]))

    with open(os.path.join(out, "case.toml"), "w") as f:
        f.write("[drum]\nrpm = %r\nsettle_time = %r\n" % (float(rpm), float(settle)))

    # --- summary.json ---------------------------------------------------------------------------
    summary = {
        "scenario": "drum", "contact_model": "hertz_mindlin", "ranks": 2, "particles": n_part,
        "steps": int(round(end_time / 2.5e-6)), "dt": 2.5e-6, "simulated_time": end_time,
        "wall_seconds": 100.0, "particle_steps_per_second": 1e6, "kinetic_energy": 1e-4,
        "contacts": 16000, "liquid": bool(wet), "liquid_initial": liquid_total, "liquid_final": liquid_total,
        "liquid_relative_drift": 1e-15 if wet else 0.0, "film_volume": liquid_total - bridge_vol,
        "bridge_volume": bridge_vol, "bridges": n_bridges, "mean_bridge_volume": 0.5 * v_max if wet else 0.0,
        "wall_angle_deg": math.degrees(omega * (end_time - settle)) % 360.0,
        "rpm": rpm, "froude": froude, "bond": bond, "capillary_force_N": f_cap,
        "mean_bridge_force_N": 0.8 * f_cap, "beta": beta, "distribution_coefficient": cd,
        "surface_tension": sigma, "contact_angle_deg": theta, "bridge_max_volume": v_max if wet else 0.0,
        "drum_radius": drum_radius, "drum_width": drum_width, "particle_radius": r,
        "angle_of_repose_deg": ang_mean, "angle_of_repose_std_deg": ang_std,
        "angle_window_start": window_start, "angle_samples": int(np.sum(np.isfinite(ang_win))),
        "wetdem_version": "0.0.0-fake", "git_commit": "%040x" % seed, "git_tree_modified": False,
    }
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)


SWEEP_DIRS = {"rpm": "sweep_rpm", "beta_cd": "sweep_beta_cd", "bond": "sweep_bond"}
VALIDATION_DIRS = {"rpm": "dry_rpm", "beta_cd": "wet_beta_cd", "bond": "wet_bond"}
SIGMAS = [0.0046475, 0.009295, 0.01859, 0.03718]


def paper_set(root, end_time=1.0, dirs=SWEEP_DIRS, sigmas=SIGMAS):
    """The paper's three sweeps in synthetic form: root/sweep_rpm, root/sweep_beta_cd, root/sweep_bond."""
    for rpm in [5, 15, 25, 35, 45]:
        make_run(os.path.join(root, dirs["rpm"], "drum.rpm=%g" % rpm), rpm=rpm, end_time=end_time, seed=rpm)
    for beta in [0.03, 0.058, 0.1, 0.3, 0.6]:
        for cd in [0.0, 0.5, 1.0]:
            make_run(os.path.join(root, dirs["beta_cd"],
                                  "liquid.beta=%g_liquid.distribution_coefficient=%g" % (beta, cd)),
                     wet=True, beta=beta, cd=cd, end_time=end_time, seed=int(beta * 1000 + cd * 10))
    for sigma in sigmas:
        make_run(os.path.join(root, dirs["bond"], "liquid.surface_tension=%g" % sigma),
                 wet=True, sigma=sigma, end_time=end_time, seed=int(sigma * 1e4))


def make_peer(out, code, rpm, end_time, seed, settle=0.125):
    """A LAMMPS/LIGGGHTS run as validation/runs/peers holds it: summary.json and series.csv
    (time, angle_of_repose_deg every 0.01 s; an AR(1) series with coefficient 0.8 around the fake angle)."""
    os.makedirs(out, exist_ok=True)
    rng = np.random.default_rng(seed)
    times = np.round(np.arange(0.0, end_time + 1e-9, 0.01), 10)
    a = np.empty(len(times))
    a[0] = 0.0
    for i in range(1, len(times)):
        a[i] = 0.8 * a[i - 1] + 0.6 * rng.standard_normal()
    angle = 24.0 + 0.22 * rpm + a
    with open(os.path.join(out, "series.csv"), "w") as f:
        f.write("time,angle_of_repose_deg\n")
        for t, v in zip(times, angle):
            f.write("%r,%s\n" % (float(t), "nan" if t < settle + 0.05 else repr(float(v))))
    omega = 2.0 * math.pi * rpm / 60.0
    summary = {"code": code, "code_version": "fake-1", "rpm": rpm, "froude": math.sqrt(omega ** 2 * 0.0605 / G),
               "simulated_time": end_time, "end_time": end_time, "settle_time": settle,
               "rolling_model": "epsd2" if code == "lammps" else "cdt"}
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)


def validation_set(root, end_time=4.125):
    """validation/runs in synthetic form: dry_rpm, wet_beta_cd, wet_bond (without the Bo = 0.684 copy),
    dry_rolling, dry_mesh (the STL drum: the 25 RPM drum again, its own noise) and peers (see
    validation/reportlib/runs.py LAYOUT)."""
    paper_set(root, end_time, VALIDATION_DIRS, [s for s in SIGMAS if s != 0.01859])
    make_run(os.path.join(root, "dry_rolling", "particle.rolling_model=constant_torque"), rpm=25,
             end_time=end_time, seed=77)
    make_run(os.path.join(root, "dry_mesh", "drum.analytic_walls=false"), rpm=25, end_time=end_time, seed=17)
    for code, rpm in [("lammps", 5), ("lammps", 25), ("lammps", 45), ("liggghts", 25)]:
        make_peer(os.path.join(root, "peers", "%s_rpm=%d" % (code, rpm)), code, rpm, end_time,
                  seed=100 + rpm + (50 if code == "liggghts" else 0))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", nargs="?", help="run directory to write")
    ap.add_argument("--paper-set", metavar="DIR", help="write the three synthetic sweeps under DIR")
    ap.add_argument("--validation-set", metavar="DIR", help="write validation/runs's layout under DIR")
    ap.add_argument("--rpm", type=float, default=25.0)
    ap.add_argument("--wet", action="store_true")
    ap.add_argument("--beta", type=float, default=0.6)
    ap.add_argument("--cd", type=float, default=0.5)
    ap.add_argument("--sigma", type=float, default=0.01859)
    ap.add_argument("--end-time", type=float, default=None, help="default 1.0 (4.125 with --validation-set)")
    ap.add_argument("--no-maps", action="store_true")
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    end = a.end_time if a.end_time is not None else 1.0
    if a.paper_set:
        paper_set(a.paper_set, end)
    if a.validation_set:
        validation_set(a.validation_set, a.end_time if a.end_time is not None else 4.125)
    if a.out:
        make_run(a.out, rpm=a.rpm, wet=a.wet, beta=a.beta, cd=a.cd, sigma=a.sigma, end_time=end,
                 maps=not a.no_maps, seed=a.seed)
    if not a.out and not a.paper_set and not a.validation_set:
        ap.error("give OUT_DIR, --paper-set DIR or --validation-set DIR")


if __name__ == "__main__":
    main()
