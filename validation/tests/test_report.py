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
    a row with a steady-state check in the runs table; (d'') the cross-code table has its six rows
    (the like-for-like wetdem constant_torque − LIGGGHTS among them), each with a verdict; (d''') --readme writes
    README's headline block in place (the 25 RPM angle, the run count, the cross-code rows), --check
    catches an edited block, a file without markers is refused; (e) --check passes on a fresh output,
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
from reportlib.runs import WINDOW, expected  # noqa: E402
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


EXPECTED = expected()


def dry25_angle(runs):
    """(mean, SE) of the synthetic 25 RPM dry run's angle over its last WINDOW s, from its series.csv."""
    with open(os.path.join(runs, "dry_rpm", "drum.rpm=25", "series.csv")) as f:
        head = f.readline().strip().split(",")
        rows = [ln.strip().split(",") for ln in f if ln.strip()]
    t = np.array([float(r[head.index("time")]) for r in rows])
    a = np.array([float(r[head.index("angle_of_repose_deg")]) for r in rows])
    sel = (t >= t[-1] - WINDOW - 1e-9) & np.isfinite(a)
    m = stats.Mean(a[sel])
    return m.mean, m.se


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


CROSS_ROWS = ["wetdem − LAMMPS, 5 RPM", "wetdem − LAMMPS, 25 RPM", "wetdem − LAMMPS, 45 RPM",
              "wetdem − LIGGGHTS, 25 RPM", "wetdem constant_torque − LIGGGHTS, 25 RPM (like for like)",
              "constant_torque − epsd2 (wetdem), 25 RPM"]


def cross_code_verdicts(path):
    """{comparison label (without the peer's rolling note): verdict} of "Cross-code comparison"."""
    text = open(path, encoding="utf-8").read()
    part = text.split("## Cross-code comparison and rolling model")[1].split("\n## ")[0]
    rows = [re.split(r"(?<!\\)\|", ln) for ln in part.splitlines()
            if ln.startswith("| ") and not ln.startswith("| comparison |")]
    return {re.sub(r" \(\w+ rolling: [^)]*\)$", "", r[1].strip()): r[-2].strip() for r in rows}


def check_cross_code(report_md):
    """Every cross-code row, the like-for-like LIGGGHTS one included, is there with a verdict."""
    vs = cross_code_verdicts(report_md)
    if sorted(vs) != sorted(CROSS_ROWS):
        fail("cross-code rows %s, expected %s" % (sorted(vs), sorted(CROSS_ROWS)))
    bad = {k: v for k, v in vs.items() if not re.match(r"^\*\*(agree|differ|inconclusive)\*\*", v)}
    if bad:
        fail("cross-code rows without a verdict: %s" % bad)
    print("  cross-code: %d rows with a verdict, the like-for-like LIGGGHTS row included" % len(vs))


HEADLINE_BEGIN = "<!-- validation headline: begin (written by validation/report; do not edit) -->"
HEADLINE_END = "<!-- validation headline: end -->"


def check_headline(runs, out):
    """(d'''): --readme writes the headline block between its markers from the runs (text around it
    kept), --check catches an edited block, and a file without the markers is refused in one line."""
    readme = os.path.join(out, "README_headline.md")
    with open(readme, "w", encoding="utf-8") as f:
        f.write("# before\n\n%s\nstale\n%s\n\n# after\n" % (HEADLINE_BEGIN, HEADLINE_END))
    rc, log = report(runs, os.path.join(out, "headline_out"), "--readme", readme)
    if rc:
        fail("report --readme failed:\n" + log)
    text = open(readme, encoding="utf-8").read()
    if not text.startswith("# before\n\n" + HEADLINE_BEGIN) or not text.endswith(HEADLINE_END + "\n\n# after\n") \
            or "stale" in text:
        fail("the headline block is not replaced in place:\n" + text)
    dry25 = "%.2f ± %.2f°" % (dry25_angle(runs))
    n_runs = len([k for k in EXPECTED if os.path.isfile(os.path.join(runs, k, "summary.json"))])
    for want in ("%d of %d runs done" % (n_runs, len(EXPECTED)), dry25,
                 "| wetdem − LIGGGHTS at 25 RPM, both constant-torque rolling (like for like) |",
                 "| STL mesh drum − analytic drum (wetdem), 25 RPM |"):
        if want not in text:
            fail("the headline lacks %r:\n%s" % (want, text))
    rc, log = report(runs, os.path.join(out, "headline_out"), "--readme", readme, "--check")
    if rc:
        fail("--check fails on a freshly written headline:\n" + log)
    with open(readme, "w", encoding="utf-8") as f:
        f.write(text.replace(dry25, "99.99 ± 0.01°"))
    rc, log = report(runs, os.path.join(out, "headline_out"), "--readme", readme, "--check")
    if rc == 0 or "README_headline.md: its validation headline differs" not in log:
        fail("--check passes an edited headline:\n" + log)
    with open(readme, "w", encoding="utf-8") as f:
        f.write("# no markers\n")
    rc, log = report(runs, os.path.join(out, "headline_out"), "--readme", readme)
    lines = [ln for ln in log.splitlines() if ln.strip()]
    if rc == 0 or len(lines) != 1 or not lines[0].startswith("validation/report: error:") or "markers" not in lines[0]:
        fail("a README without headline markers is not refused in one error line:\n" + log)
    print("  headline: written in place (%s at 25 RPM), stale block caught by --check, no markers refused"
          % dry25)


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
    check_cross_code(os.path.join(one, "REPORT.md"))
    check_headline(runs, out)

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
