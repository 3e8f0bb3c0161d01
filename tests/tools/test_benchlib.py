#!/usr/bin/python3
"""benchmarks/benchlib.py: the peak-memory reader and the history of headline figures (issue #15
item 4). Exits non-zero on the first wrong value."""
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

    # a results table: the dry drum twice the LAMMPS rate on 1 rank, wet 1.25 times dearer
    rows = []
    for code, k, ps, top in [("wetdem", 1, 8e6, 60000), ("wetdem", 2, 1.5e7, 35000), ("wetdem wet", 1, 6.4e6, 65000),
                             ("wetdem wet", 2, 1.2e7, 38000), ("LAMMPS", 1, 4e6, 36000), ("LAMMPS", 2, 7.5e6, 20000)]:
        for rep in (1, 2, 3):
            rows.append({"code": code, "ranks": str(k), "rep": str(rep), "steps": "20000", "particles": "6494",
                         "ps_per_s": "%g" % (ps * (0.9 + 0.1 * rep)), "version": "wetdem test",
                         "rss_max_kib": str(top), "rss_sum_kib": str(top * k)})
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

    # the report shows the memory table and the history
    out = os.path.join(tmp, "RESULTS.md")
    run("report", tsv, out, "--history", history)
    text = open(out).read()
    expect("## Peak memory" in text and "| LAMMPS | 1 | 35.2 | 35.2 | 5677 |" in text, "memory table row")
    expect(text.count("| wetdem test | 2.000 | 2.000 |") == 2, "history table rows")
print("test_benchlib: all checks passed")
