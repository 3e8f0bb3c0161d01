#!/usr/bin/python3
"""benchmarks/benchlib.py: the peak-memory reader and the history of headline figures (issue #15
item 4), and the mesh drum's row with its cost over the analytic drum and the walls' share of the
step (issue #17 item 4). Exits non-zero on the first wrong value."""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
LIB = os.path.join(HERE, "..", "..", "benchmarks", "benchlib.py")
sys.path.insert(0, os.path.dirname(LIB))
import benchlib  # noqa: E402


def run(*args):
    return subprocess.run([sys.executable, LIB] + list(args), check=True, capture_output=True, text=True).stdout


def expect(cond, what):
    if not cond:
        sys.exit("test_benchlib: " + what)


with tempfile.TemporaryDirectory() as tmp:
    # the header benchmarks/run writes its rows under names every column, the memory ones included
    expect(run("header").rstrip("\n").split("\t") == benchlib.COLUMNS, "header: the COLUMNS")
    expect(benchlib.COLUMNS[-2:] == ["rss_max_kib", "rss_sum_kib"], "header: the memory columns last")

    # /usr/bin/time -a -f %M of two ranks: max and sum in KiB
    rss = os.path.join(tmp, "rss.txt")
    with open(rss, "w") as f:
        f.write("61234\n40000\n")
    expect(run("rss", rss).split() == ["61234", "101234"], "rss: max and sum of two ranks")
    expect(run("rss", os.path.join(tmp, "missing.txt")).strip() == "", "rss: nothing for a missing file")

    # detail: with the stdout of a --profile run, the walls and rebuild phases' share of the run
    summary, log = os.path.join(tmp, "summary.json"), os.path.join(tmp, "run.log")
    with open(summary, "w") as f:
        f.write('{"contacts": 100, "imbalance": 1.0, "wall_seconds": 10.0}')
    with open(log, "w") as f:
        f.write("wetdem: 2000 steps of 6494 particles on 1 ranks in 10.00 s: 1.299e+06 particle-steps/s\n"
                "profile (wall seconds, max over ranks; run 10.000 s):\n"
                "  %-42s %10.3f  %5.1f %%\n  %-42s %10.3f  %5.1f %%\n  %-42s %10.3f  %5.1f %%\n"
                "  migrations:  0 particles changed rank in the run\n"
                % ("pairs", 4.0, 40.0, "rebuild (migrate, halo, neighbour list)", 0.8, 8.0, "walls", 2.345, 23.45))
    expect(run("detail", summary, "--log", log).split() == ["contacts=100", "imbalance=1", "walls=23.4%", "rebuild=8%"],
           "detail: the walls and rebuild shares of --profile")
    expect(benchlib.profile_shares(os.path.join(tmp, "missing.log")) == {}, "detail: no shares without a log")
    expect(len(benchlib.profile_shares(log)) == 3, "detail: the profile block ends at its last phase line")

    # a results table: the dry drum twice the LAMMPS rate on 1 rank, wet 1.25 times dearer, the mesh
    # drum 1.6 times dearer than the analytic one, its walls 30 % of the run (the analytic 5 %)
    rows = []
    for code, k, ps, top in [("wetdem", 1, 8e6, 60000), ("wetdem", 2, 1.5e7, 35000), ("wetdem wet", 1, 6.4e6, 65000),
                             ("wetdem wet", 2, 1.2e7, 38000), ("LAMMPS", 1, 4e6, 36000), ("LAMMPS", 2, 7.5e6, 20000),
                             ("wetdem mesh", 1, 5e6, 62000), ("wetdem mesh", 2, 9.375e6, 36000)]:
        for rep in (1, 2, 3):
            walls = {"wetdem": 5.0, "wetdem mesh": 30.0}.get(code)
            rows.append({"code": code, "ranks": str(k), "rep": str(rep), "steps": "20000", "particles": "6494",
                         "ps_per_s": "%g" % (ps * (0.9 + 0.1 * rep)), "version": "wetdem test",
                         "rss_max_kib": str(top), "rss_sum_kib": str(top * k),
                         "detail": "contacts=9000 walls=%g%% rebuild=%g%%" % (walls + rep - 2, 4 + rep) if walls else ""})
    tsv, history = os.path.join(tmp, "results.tsv"), os.path.join(tmp, "history.tsv")
    benchlib.write_tsv(tsv, rows)
    run("history-add", tsv, history)
    run("history-add", tsv, history)
    h = benchlib.read_tsv(history)
    expect(len(h) == 2, "history-add appends one row per call")
    expect(h[0]["dry_over_lammps_1"] == "2.000" and h[0]["dry_over_lammps_2"] == "2.000", "dry / LAMMPS")
    expect(h[0]["wet_dry_cost_1"] == "1.250" and h[0]["wet_dry_cost_2"] == "1.250", "wet / dry cost")
    expect(h[0]["speedup_1_to_2"] == "1.875", "1 -> 2 rank speed-up")
    expect(h[0]["dry_rss_max_mib_1"] == "%.1f" % (60000 / 1024.0), "wetdem peak RSS")
    expect(h[0]["lammps_rss_max_mib_1"] == "%.1f" % (36000 / 1024.0), "LAMMPS peak RSS")
    expect(list(h[0]) == benchlib.HISTORY_COLUMNS, "history: the columns unchanged by the mesh rows")

    # the report shows the memory table and the history
    out = os.path.join(tmp, "RESULTS.md")
    run("report", tsv, out, "--history", history)
    text = open(out).read()
    expect("## Peak memory" in text and "| LAMMPS | 1 | 35.2 | 35.2 | 5677 |" in text, "memory table row")
    expect(text.count("| wetdem test | 2.000 | 2.000 |") == 2, "history table rows")
    expect("| wetdem mesh | wetdem test | 5.5e+06 (5e+06 - 6e+06), 3 runs | 1.03e+07" in text, "mesh row of the main table")
    expect("| 1 | - | 2.00 | - | 1.60 | 1.25 (1.25 - 1.25) | 1.60 (1.60 - 1.60) |" in text, "ratios: mesh / analytic cost")
    expect("| wetdem | 1 | 5.0 % | 6.0 % |" in text and "| wetdem mesh | 2 | 30.0 % | 6.0 % |" in text,
           "the walls and rebuild shares, median over the windows")
    expect("- wetdem mesh: the dry drum with its walls from an STL file" in text, "the mesh row's description")
    expect("wetdem before" not in text, "no rows of a --before run's codes")

    # without mesh rows: the ratios table keeps its columns, the mesh cost "-", no share table
    benchlib.write_tsv(tsv, [r for r in rows if r["code"] != "wetdem mesh"])
    run("report", tsv, out)
    text = open(out).read()
    expect("| 1 | - | 2.00 | - | 1.60 | 1.25 (1.25 - 1.25) | - |" in text, "ratios without the mesh drum")
    expect("| wetdem mesh | - | not measured | not measured | - | - |" in text, "mesh row not measured")
    expect("- wetdem mesh:" not in text, "no mesh description without its rows")
print("test_benchlib: all checks passed")
