#!/usr/bin/python3
# Test of validation/report (ctest validation_report): statistics, determinism, synthetic campaign, --check.
"""    validation/tests/test_report.py --out DIR

(a) AR(1) series with known rho: tau_int and SE within 5 % of (1 + rho) / (2 (1 - rho)) and
    sigma sqrt(2 tau / N) (N = 200000), and +-2 SE covers the true mean in 88-99 % of 400 windows of
    300 rows (the campaign's window length); (b) white noise: tau_int in [0.5, 0.55], SE within 5 % of
    s / sqrt(N); the steady-state check passes a stationary series and fails a drifting one;
(c) the report of a synthetic campaign (tests/cli/fake_run.py --validation-set) is byte-identical
    (REPORT.md and PNGs) when generated twice; (d) it has every figure and every claim row a verdict
    (reproduced / not reproduced / inconclusive); a subset of runs makes the claims that lack runs
    "pending", an empty runs directory makes them all pending; (d') the "Mesh walls (issue #17)" row:
    the synthetic STL drum (the 25 RPM drum with its own noise) is "reproduced", the same with its
    angle series raised by 3 degrees "not reproduced", and it is pending without its run; its run has
    a row with a steady-state check in the runs table; (e) --check passes on a fresh output,
    fails on a changed REPORT.md, a changed or stale PNG, and passes on the committed validation/ files.
Prints "test_report.py: OK" at the end.
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
VALIDATION = os.path.dirname(HERE)
REPO = os.path.dirname(VALIDATION)
sys.path.insert(0, VALIDATION)
from reportlib import stats  # noqa: E402
from reportlib.figures import FIGURES  # noqa: E402

PY = "/usr/bin/python3"
REPORT = os.path.join(VALIDATION, "report")


def fail(msg):
    print("test_report.py: FAILED: " + msg, file=sys.stderr)
    sys.exit(1)


def ar1(rho, n, rng):
    e = rng.standard_normal(n)
    x = np.empty(n)
    x[0] = e[0] / math.sqrt(1.0 - rho * rho)
    for i in range(1, n):
        x[i] = rho * x[i - 1] + e[i]
    return x


def check_statistics():
    rng = np.random.default_rng(2024)
    for rho in (0.5, 0.8):
        n = 200000
        m = stats.Mean(ar1(rho, n, rng))
        tau = (1 + rho) / (2 * (1 - rho))
        se = math.sqrt(1.0 / (1 - rho * rho)) * math.sqrt(2 * tau / n)
        print("  AR(1) rho = %.1f: tau %.3f (exact %.3f), SE %.3e (exact %.3e)" % (rho, m.tau, tau, m.se, se))
        if abs(m.tau / tau - 1) > 0.05 or abs(m.se / se - 1) > 0.05 or not m.reliable:
            fail("AR(1) rho = %g: tau %g vs %g, SE %g vs %g" % (rho, m.tau, tau, m.se, se))
    cover = np.mean([abs(m.mean) <= 2 * m.se for m in (stats.Mean(ar1(0.8, 300, rng)) for _ in range(400))])
    print("  AR(1) rho = 0.8, 300 rows: +-2 SE covers the mean in %.3f of 400 windows" % cover)
    if not 0.88 <= cover <= 0.99:
        fail("coverage %g of +-2 SE outside [0.88, 0.99]" % cover)
    x = rng.standard_normal(100000)
    m = stats.Mean(x)
    print("  white noise: tau %.3f, SE / (s/sqrt N) %.3f" % (m.tau, m.se / (x.std() / math.sqrt(len(x)))))
    if not 0.5 <= m.tau <= 0.55 or abs(m.se / (x.std() / math.sqrt(len(x))) - 1) > 0.05:
        fail("white noise: tau %g" % m.tau)
    if not stats.SteadyState(ar1(0.8, 300, rng)).passed:
        fail("a stationary AR(1) series failed the steady-state check")
    if stats.SteadyState(ar1(0.8, 300, rng) + np.linspace(0, 8, 300)).passed:
        fail("a drifting series passed the steady-state check")
    if stats.Mean(np.full(50, 2.0)).se != 0.0:
        fail("a constant series has a non-zero SE")


def report(runs, out, *extra):
    r = subprocess.run(["nice", "-n", "19", REPORT, "--runs", runs, "--out", out] + list(extra),
                       capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def claim_verdicts(path):
    text = open(path, encoding="utf-8").read()
    part = text.split("## Claims of the paper")[1].split("\n## ")[0]
    rows = [ln for ln in part.splitlines() if re.match(r"^\| \d+ \|", ln)]
    return [re.split(r"(?<!\\)\|", ln)[-2].strip() for ln in rows]


MESH_RUN = "dry_mesh/drum.analytic_walls=false"


def mesh_verdicts(path):
    """The verdicts of the "Mesh walls (issue #17)" table."""
    text = open(path, encoding="utf-8").read()
    if "## Mesh walls (issue #17)" not in text:
        fail("%s has no section 'Mesh walls (issue #17)'" % path)
    part = text.split("## Mesh walls (issue #17)")[1].split("\n## ")[0]
    rows = [ln for ln in part.splitlines() if ln.startswith("| ") and not ln.startswith("| claim |")]
    return [re.split(r"(?<!\\)\|", ln)[-2].strip() for ln in rows]


def shift_angle(series_csv, offset):
    """Adds offset (degrees) to the angle_of_repose_deg column of a series.csv, in place."""
    with open(series_csv) as f:
        lines = f.read().splitlines()
    col = lines[0].split(",").index("angle_of_repose_deg")
    out = [lines[0]]
    for ln in lines[1:]:
        cells = ln.split(",")
        if cells[col] != "nan":
            cells[col] = repr(float(cells[col]) + offset)
        out.append(",".join(cells))
    with open(series_csv, "w") as f:
        f.write("\n".join(out) + "\n")


def check_mesh_row(runs, out):
    """(d'): the issue #17 row on the synthetic campaign, a shifted STL drum and a missing one."""
    report_md = os.path.join(out, "one", "REPORT.md")
    text = open(report_md, encoding="utf-8").read()
    vs = mesh_verdicts(report_md)
    if len(vs) != 1 or not vs[0].startswith("**reproduced**"):
        fail("the STL drum (same angle as the analytic one up to noise) is not reproduced: %s" % vs)
    row = [ln for ln in text.split("## Runs")[1].split("\n## ")[0].splitlines() if ln.startswith("| %s |" % MESH_RUN)]
    if len(row) != 1 or "| pass: " not in row[0]:
        fail("the runs table has no row with a steady-state check for %s: %s" % (MESH_RUN, row))
    shifted = os.path.join(out, "mesh_shifted")
    shutil.copytree(runs, shifted)
    shift_angle(os.path.join(shifted, MESH_RUN, "series.csv"), 3.0)
    rc, log = report(shifted, os.path.join(out, "mesh_shifted_out"))
    if rc:
        fail("report with a shifted STL drum failed:\n" + log)
    vs = mesh_verdicts(os.path.join(out, "mesh_shifted_out", "REPORT.md"))
    if len(vs) != 1 or not vs[0].startswith("**not reproduced**"):
        fail("an STL drum 3 degrees steeper than the analytic one is not 'not reproduced': %s" % vs)
    print("  mesh walls (issue #17): reproduced on the synthetic set, not reproduced 3 degrees off")


def same_files(a, b):
    for name in ["REPORT.md"] + FIGURES:
        pa, pb = os.path.join(a, name), os.path.join(b, name)
        if os.path.exists(pa) != os.path.exists(pb):
            fail("%s exists in only one of two identical generations" % name)
        if os.path.exists(pa) and open(pa, "rb").read() != open(pb, "rb").read():
            fail("%s differs between two generations from the same files" % name)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    out = ap.parse_args().out
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)

    print("test_report.py: (a, b) statistics")
    check_statistics()

    print("test_report.py: (c, d) synthetic campaign")
    runs = os.path.join(out, "runs")
    subprocess.run([PY, os.path.join(REPO, "tests", "cli", "fake_run.py"), "--validation-set", runs], check=True)
    one, two = os.path.join(out, "one"), os.path.join(out, "two")
    for d in (one, two):
        rc, log = report(runs, d)
        if rc:
            fail("report failed:\n" + log)
    same_files(one, two)
    missing = [f for f in FIGURES if not os.path.isfile(os.path.join(one, f))]
    if missing:
        fail("figures not written: " + " ".join(missing))
    verdicts = claim_verdicts(os.path.join(one, "REPORT.md"))
    bad = [v for v in verdicts if not re.match(r"^\*\*(reproduced|not reproduced|inconclusive)\*\*", v)]
    if len(verdicts) < 25 or bad:
        fail("%d claim rows, without a verdict: %s" % (len(verdicts), bad[:3]))
    print("  %d claim rows, all with a verdict; %d figures; two generations identical" % (len(verdicts), len(FIGURES)))
    check_mesh_row(runs, out)

    subset = os.path.join(out, "subset")
    shutil.copytree(runs, subset)
    shutil.rmtree(os.path.join(subset, "dry_rpm", "drum.rpm=5"))
    os.remove(os.path.join(subset, "wet_bond", "liquid.surface_tension=0.03718", "summary.json"))
    shutil.rmtree(os.path.join(subset, MESH_RUN))
    rc, log = report(subset, os.path.join(out, "subset_out"))
    if rc:
        fail("report on a subset failed:\n" + log)
    text = open(os.path.join(out, "subset_out", "REPORT.md"), encoding="utf-8").read()
    pend = [v for v in claim_verdicts(os.path.join(out, "subset_out", "REPORT.md")) if v.startswith("pending")]
    if not pend or "`dry_rpm/drum.rpm=5`: pending" not in text or \
            "`wet_bond/liquid.surface_tension=0.03718`: running" not in text or "`%s`: pending" % MESH_RUN not in text:
        fail("a subset of runs does not list the missing ones as pending / running")
    if mesh_verdicts(os.path.join(out, "subset_out", "REPORT.md")) != ["pending: needs " + MESH_RUN]:
        fail("without its run the mesh-walls row is not pending")
    empty = os.path.join(out, "empty_runs")
    os.makedirs(empty)
    rc, log = report(empty, os.path.join(out, "empty_out"))
    vs = claim_verdicts(os.path.join(out, "empty_out", "REPORT.md")) if not rc else []
    if rc or not vs or any(not v.startswith("pending: needs") for v in vs + mesh_verdicts(
            os.path.join(out, "empty_out", "REPORT.md"))) or \
            any(os.path.exists(os.path.join(out, "empty_out", f)) for f in FIGURES):
        fail("an empty campaign: every claim must be pending and no figure drawn\n" + log)
    print("  subset: %d claims pending; empty campaign: all %d pending" % (len(pend), len(vs)))

    print("test_report.py: (e) --check")
    rc, log = report(runs, one, "--check")
    if rc:
        fail("--check fails on a fresh output:\n" + log)
    with open(os.path.join(one, "REPORT.md"), "a") as f:
        f.write("edited\n")
    rc, log = report(runs, one, "--check")
    if rc == 0 or "REPORT.md: differs" not in log:
        fail("--check passes a changed REPORT.md")
    shutil.copy(os.path.join(two, "REPORT.md"), os.path.join(one, "REPORT.md"))
    shutil.copy(os.path.join(two, "fig3_flow_maps.png"), os.path.join(one, "fig2_angle_vs_rpm.png"))
    rc, log = report(runs, one, "--check")
    if rc == 0 or "fig2_angle_vs_rpm.png: differs" not in log:
        fail("--check passes a changed PNG")
    rc, log = report(empty, os.path.join(out, "empty_out"), "--check")
    if rc:
        fail("--check fails on the empty campaign's fresh output:\n" + log)
    shutil.copy(os.path.join(two, "fig3_flow_maps.png"), os.path.join(out, "empty_out", "fig3_flow_maps.png"))
    rc, log = report(empty, os.path.join(out, "empty_out"), "--check")
    if rc == 0 or "should not be there" not in log:
        fail("--check passes a stale PNG")
    r = subprocess.run(["nice", "-n", "19", REPORT, "--check"], capture_output=True, text=True)
    if r.returncode:
        fail("validation/report --check: the committed REPORT.md / figures are out of date:\n" + r.stdout + r.stderr)
    print("  --check: fresh ok, edited REPORT.md / PNG and stale PNG caught, committed validation/ up to date")
    print("test_report.py: OK")


if __name__ == "__main__":
    main()
