#!/usr/bin/python3
"""Helpers for benchmarks/run (stdlib only, run with /usr/bin/python3).

    benchlib.py loop LOG                 -> "loop_s steps atoms procs" of the last "Loop time" line
    benchlib.py version LOG              -> the program's banner line (LAMMPS / LIGGGHTS version)
    benchlib.py thermo LOG               -> "step kinetic_energy" of the last thermo row
    benchlib.py data2csv DATA CSV        -> LAMMPS/LIGGGHTS 'sphere' data file to wetdem's CSV
                                            (id,x,y,z,vx,vy,vz,wx,wy,wz,radius); prints the count
    benchlib.py summary JSON             -> "particle_steps_per_second particles" of a wetdem run
    benchlib.py detail JSON [--log LOG]  -> "key=value ..." of a wetdem run (contacts, imbalance,
                                            halo bytes, and for a wet run bridges and liquid drift;
                                            audit=S%/N: the audits' share of the run at every N steps;
                                            with the run's stdout LOG of a --profile run, walls=S%
                                            and rebuild=S%: those phases' share of the run)
    benchlib.py header                   -> the results table's header line (COLUMNS, tab-separated)
    benchlib.py rss FILE                 -> "max sum" (KiB) of the ranks' peak resident set sizes
                                            that /usr/bin/time -a -f %M wrote to FILE
    benchlib.py history-add TSV HISTORY  -> append TSV's headline figures (ratios to LAMMPS, wet/dry
                                            cost, 1 -> 2 ranks, peak memory) to HISTORY
    benchlib.py merge MAIN.tsv NEW.tsv [--drop CODE]...
                                         -> replace MAIN's rows of the codes in NEW (and of every
                                            --drop CODE) by NEW's rows
    benchlib.py report TSV OUT.md [--title T] [--meta KEY=VALUE]... [--history HISTORY]
                                         -> print the table, write the Markdown report (with
                                            the peak memory and HISTORY's table); a
                                            section of OUT.md between SECTION_BEGIN and
                                            SECTION_END (benchmarks/scaling's) is kept
"""
import argparse
import collections
import csv
import datetime
import json
import os
import platform
import re
import statistics
import subprocess
import sys

LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
COLUMNS = ["code", "ranks", "rep", "steps", "particles", "loop_s", "ps_per_s",
           "date_utc", "load1", "start_state", "version", "command", "priority", "detail",
           "rss_max_kib", "rss_sum_kib"]
# The headline figures of each full run, one row per run (benchmarks/history.tsv), so that progress
# and regressions show in RESULTS.md.
HISTORY_COLUMNS = ["date_utc", "version", "dry_over_lammps_1", "dry_over_lammps_2", "wet_over_lammps_1",
                   "wet_over_lammps_2", "wet_dry_cost_1", "wet_dry_cost_2", "speedup_1_to_2", "dry_ps_1",
                   "dry_ps_2", "wet_ps_1", "wet_ps_2", "dry_rss_max_mib_1", "lammps_rss_max_mib_1"]
CODES = ["wetdem", "wetdem before", "wetdem mesh", "wetdem mesh before", "wetdem wet", "wetdem wet before",
         "LIGGGHTS", "LAMMPS"]
# The phases of wetdem's --profile (core/phase_timer.hpp's names) that detail reports, as KEY=S%
PROFILE_SHARES = {"walls": "walls", "rebuild": "rebuild (migrate, halo, neighbour list)"}
PROFILE_LINE = re.compile(r"^  (\S.*?)\s+([0-9.]+)\s+([0-9.]+) %$")
# benchmarks/scaling writes its section of RESULTS.md between these lines; report keeps it.
SECTION_BEGIN = "<!-- benchmarks/scaling: begin -->"
SECTION_END = "<!-- benchmarks/scaling: end -->"
# The peers' own steady-flow row (../shared/peers/RESULTS.md, t = 1.5 s, 20k steps, 1 run each).
PEER_REFERENCE = {("LIGGGHTS", 1): 2.89e6, ("LIGGGHTS", 2): 5.44e6,
                  ("LAMMPS", 1): 4.21e6, ("LAMMPS", 2): 7.72e6}


def die(msg):
    print("benchlib: " + msg, file=sys.stderr)
    sys.exit(1)


# ---- log and data files -------------------------------------------------------------------

def cmd_loop(args):
    last = None
    with open(args.log, errors="replace") as f:
        for line in f:
            m = LOOP.search(line)
            if m:
                last = m
    if not last:
        die("no 'Loop time' line in " + args.log)
    print(last.group(1), last.group(3), last.group(4), last.group(2))


def cmd_version(args):
    with open(args.log, errors="replace") as f:
        for line in f:
            if line.startswith(("LAMMPS (", "LIGGGHTS (")):
                print(line.strip())
                return
    print("unknown")


def cmd_thermo(args):
    """Last data row below a thermo header that starts with 'Step' and has a 'KinEng' column."""
    cols, last = None, None
    with open(args.log, errors="replace") as f:
        for line in f:
            words = line.split()
            if words and words[0] == "Step":
                cols = words
                continue
            if cols and len(words) == len(cols):
                try:
                    vals = [float(w) for w in words]
                except ValueError:
                    cols = None
                    continue
                last = dict(zip(cols, vals))
            elif cols and not line.startswith("WARNING"):
                cols = None
    if not last:
        die("no thermo rows in " + args.log)
    ke = last.get("KinEng", float("nan"))
    print(int(last["Step"]), "%.6e" % ke)


def cmd_data2csv(args):
    """Atoms (sphere style: id type diameter density x y z [ix iy iz]) + Velocities
    (id vx vy vz wx wy wz) -> CSV sorted by id."""
    atoms, vel, section = {}, {}, None
    with open(args.data) as f:
        for line in f:
            body = line.split("#", 1)[0].strip()
            if not body:
                continue
            head = body.split()[0]
            if head in ("Atoms", "Velocities"):
                section = head
                continue
            if head[0].isalpha():          # another section (Masses, Bonds, ...) or header line
                section = None
                continue
            if section == "Atoms":
                w = body.split()
                if len(w) < 7:
                    die("unexpected Atoms line (need id type diameter density x y z): " + body)
                atoms[int(w[0])] = (float(w[4]), float(w[5]), float(w[6]), 0.5 * float(w[2]))
            elif section == "Velocities":
                w = body.split()
                if len(w) < 7:
                    die("unexpected Velocities line (need id vx vy vz wx wy wz): " + body)
                vel[int(w[0])] = tuple(float(v) for v in w[1:7])
    if not atoms:
        die("no Atoms section in " + args.data)
    with open(args.csv, "w") as f:
        f.write("id,x,y,z,vx,vy,vz,wx,wy,wz,radius\n")
        for i in sorted(atoms):
            x, y, z, r = atoms[i]
            v = vel.get(i, (0.0,) * 6)
            f.write("%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n"
                    % ((i, x, y, z) + v + (r,)))
    print(len(atoms))


def find_key(obj, keys):
    if isinstance(obj, dict):
        for k in keys:
            v = obj.get(k)
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                return v
        for v in obj.values():
            found = find_key(v, keys)
            if found is not None:
                return found
    return None


def cmd_rss(args):
    """Peak resident set size of the ranks of one run, from the file /usr/bin/time -a -f %M wrote
    (one line per rank, KiB): prints "max sum" (KiB), or nothing when the file has no number."""
    try:
        with open(args.file) as f:
            values = [int(line) for line in f.read().split() if line.isdigit()]
    except OSError:
        values = []
    if values:
        print("%d %d" % (max(values), sum(values)))


def cmd_summary(args):
    try:
        with open(args.json) as f:
            s = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        die("cannot read %s: %s" % (args.json, e))
    ps = find_key(s, ["particle_steps_per_second"])
    if ps is None:
        die("no particle_steps_per_second in " + args.json)
    n = find_key(s, ["particles", "num_particles", "n_particles", "particle_count"])
    print("%.6e" % ps, int(n) if n is not None else 0)


def cmd_detail(args):
    try:
        with open(args.json) as f:
            s = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        die("cannot read %s: %s" % (args.json, e))
    keys = ["contacts", "imbalance", "halo_bytes_per_step", "rebalances"]
    if s.get("liquid") is True:
        keys += ["bridges", "liquid_relative_drift"]
    out = []
    for k in keys:
        v = s.get(k)
        if isinstance(v, bool) or v is None:
            continue
        out.append("%s=%s" % (k, ("%d" % v) if isinstance(v, int) else ("%.3g" % v)))
    # the audits' share of the run at its interval (issue #13: target < 1 %)
    audit, wall = s.get("audit_seconds"), s.get("wall_seconds")
    if isinstance(audit, (int, float)) and isinstance(wall, (int, float)) and wall > 0:
        out.append("audit=%.3g%%/%s" % (100.0 * audit / wall, s.get("audit_interval", "?")))
    shares = profile_shares(args.log) if args.log else {}
    for key, phase in PROFILE_SHARES.items():
        if phase in shares:
            out.append("%s=%.3g%%" % (key, shares[phase]))
    print(" ".join(out))


def profile_shares(log):
    """{phase name: per cent of the run} of the last "profile" block that wetdem --profile printed
    to LOG (the maximum over ranks of each phase's wall time over the run's); {} without one."""
    shares, inside = {}, False
    try:
        with open(log, errors="replace") as f:
            for line in f:
                if line.startswith("profile ("):
                    shares, inside = {}, True
                    continue
                m = PROFILE_LINE.match(line.rstrip("\n")) if inside else None
                if m:
                    shares[m.group(1)] = float(m.group(3))
                else:
                    inside = False
    except OSError:
        return {}
    return shares


def detail_share(row, key):
    """The KEY=S% value of a row's detail column (benchlib.py detail), or None."""
    m = re.search(r"(?:^| )%s=([0-9.eE+-]+)%%(?: |$)" % re.escape(key), row.get("detail") or "")
    return float(m.group(1)) if m else None


def kept_section(path):
    """Every block of path from a line "<!-- NAME: begin -->" to its "<!-- NAME: end -->" (both
    included), in file order: benchmarks/scaling's section (SECTION_BEGIN/END) and hand-written
    notes ("<!-- notes: begin -->" ... "<!-- notes: end -->"), which a rewrite must not lose."""
    try:
        with open(path) as f:
            lines = f.read().split("\n")
    except OSError:
        return []
    begin = re.compile(r"^<!-- (.+): begin -->$")
    kept, k = [], 0
    while k < len(lines):
        m = begin.match(lines[k])
        if not m:
            k += 1
            continue
        end = "<!-- %s: end -->" % m.group(1)
        j = lines.index(end, k) if end in lines[k:] else len(lines) - 1
        kept += lines[k:j + 1] + [""]
        k = j + 1
    return kept[:-1]


# ---- results table ------------------------------------------------------------------------

def read_tsv(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f, delimiter="\t"))


def write_tsv(path, rows, columns=COLUMNS):
    """Rows (dicts of strings) as a tab-separated file with the header `columns`; a missing or
    None value is written empty. Through path.tmp and a rename. (benchmarks/scalinglib.py uses it too.)"""
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, delimiter="\t", lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: "" if r.get(k) is None else r[k] for k in columns})
    os.replace(tmp, path)


def cmd_merge(args):
    new = read_tsv(args.new)
    codes = {r["code"] for r in new} | set(args.drop)
    kept = [r for r in read_tsv(args.main) if r["code"] not in codes]
    write_tsv(args.main, kept + new)


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def fmt(x):
    return "%.3g" % x if x is not None else "-"


def summarize(rows):
    """{(code, ranks): dict(median, lo, hi, n, steps, particles, rows)}"""
    groups = collections.defaultdict(list)
    for r in rows:
        groups[(r["code"], int(r["ranks"]))].append(r)
    out = {}
    for key, rs in groups.items():
        v = [float(r["ps_per_s"]) for r in rs]
        out[key] = dict(median=statistics.median(v), lo=min(v), hi=max(v), n=len(v),
                        steps=sorted({r["steps"] for r in rs}),
                        particles=sorted({r["particles"] for r in rs}), rows=rs)
    return out


def cost(stats, k, other, base="wetdem"):
    """The cost of code `other` relative to `base` on k ranks (the wet/dry cost: other = "wetdem
    wet"; the mesh/analytic cost: "wetdem mesh"): base's particle-steps/s over other's, the ratio
    of the medians, and in brackets min - max of the ratio of the paired windows (same window
    number: the two ran one after the other)."""
    d, w = stats.get((base, k)), stats.get((other, k))
    if not d or not w:
        return "-"
    dry = {r["rep"]: float(r["ps_per_s"]) for r in d["rows"]}
    paired = [dry[r["rep"]] / float(r["ps_per_s"]) for r in w["rows"]
              if r["rep"] in dry and float(r["ps_per_s"]) > 0]
    text = "%.2f" % (d["median"] / w["median"])
    if paired:
        text += " (%.2f - %.2f)" % (min(paired), max(paired))
    return text


def before_after_lines(stats, ranks):
    """Markdown table of a before/after run (benchmarks/run --before): the current build's
    throughput over the earlier build's, the ratio of the medians and, in brackets, min - max of
    the ratios of the paired windows (window i of "before" ran right after window i of the
    current build)."""
    L = ["After / before (benchmarks/run --before): throughput of the current build over the build",
         "before the change; 1.00 is no change, above 1 faster. In brackets min - max of the ratio",
         "over the paired windows (each window of the earlier build ran right after the same window",
         "of the current one).", "",
         "| case | ranks | after | before | after / before |", "|---|---|---|---|---|"]
    for case in ("wetdem", "wetdem mesh", "wetdem wet"):
        for k in ranks:
            a, b = stats.get((case, k)), stats.get((case + " before", k))
            if not a or not b:
                continue
            before = {r["rep"]: float(r["ps_per_s"]) for r in b["rows"]}
            paired = [float(r["ps_per_s"]) / before[r["rep"]] for r in a["rows"]
                      if r["rep"] in before and before[r["rep"]] > 0]
            text = "%.3f" % (a["median"] / b["median"])
            if paired:
                text += " (%.3f - %.3f)" % (min(paired), max(paired))
            print("after/before %-11s %d rank(s): %s" % (case, k, text))
            L.append("| %s | %d | %s | %s | %s |" % (CASE_LABEL[case], k,
                                                    fmt(a["median"]), fmt(b["median"]), text))
    return L + [""]


CASE_LABEL = {"wetdem": "dry", "wetdem mesh": "dry, mesh walls", "wetdem wet": "wet"}


def phase_shares(stats, codes, ranks):
    """[(code, ranks, cells)]: for every code and rank count whose rows have them, the median over
    the windows of each PROFILE_SHARES phase's share of the run, as text ("12.3 %", "-")."""
    out = []
    for c in codes:
        for k in ranks:
            s = stats.get((c, k))
            if not s:
                continue
            cells = []
            for key in PROFILE_SHARES:
                v = [x for x in (detail_share(r, key) for r in s["rows"]) if x is not None]
                cells.append("%.1f %%" % statistics.median(v) if v else "-")
            if any(x != "-" for x in cells):
                out.append((c, k, cells))
    return out


def wall_share_lines(stats, codes, ranks):
    """Markdown table of phase_shares (the walls and rebuild phases' share of the run), or nothing
    when no row has them."""
    shares = phase_shares(stats, codes, ranks)
    if not shares:
        return []
    L = ["Where wetdem's step goes at the walls (`--profile`, each phase's wall time, the maximum",
         "over the ranks, over the run's; median over the windows). `walls` is the analytic walls'",
         "and the meshes' contact forces and the meshes' re-binning between neighbour-list builds;",
         "the re-binning at a build counts in `rebuild` (with migration, halo and neighbour list).",
         "LIGGGHTS' mesh drum spends about 55-60 % of its step in the mesh wall, `move/mesh` and the",
         "integration (`../shared/peers/RESULTS.md`).", "",
         "| code | ranks | " + " | ".join(PROFILE_SHARES) + " |", "|---|---|" + "---|" * len(PROFILE_SHARES)]
    L += ["| %s | %d | %s |" % (c, k, " | ".join(cells)) for c, k, cells in shares]
    return L + [""]


def median_of(rows, column):
    """Median of a numeric column over rows that have it, or None."""
    v = [float(r[column]) for r in rows if r.get(column)]
    return statistics.median(v) if v else None


def memory_lines(stats, codes, ranks):
    """Markdown table of the peak resident set size per code and rank count: the median over
    the windows of the largest rank's peak and of the sum over the ranks, and the sum per
    particle (fixed part included: it separates from the per-particle part only across sizes)."""
    L = ["## Peak memory", "",
         "Resident set size at its peak (`/usr/bin/time -f %M` around each rank), median over the windows:",
         "the largest rank's, the sum over the ranks, and that sum per particle (the fixed part of a",
         "process, libraries and MPI buffers, included).", "",
         "| code | ranks | largest rank (MiB) | all ranks (MiB) | bytes per particle |", "|---|---|---|---|---|"]
    any_row = False
    for c in codes:
        for k in ranks:
            s = stats.get((c, k))
            if not s:
                continue
            top, total = median_of(s["rows"], "rss_max_kib"), median_of(s["rows"], "rss_sum_kib")
            if top is None or total is None:
                continue
            n = float(s["particles"][0]) if s["particles"] and s["particles"][0] else 0.0
            per = "%.0f" % (total * 1024.0 / n) if n > 0 else "-"
            L.append("| %s | %d | %.1f | %.1f | %s |" % (c, k, top / 1024.0, total / 1024.0, per))
            any_row = True
    return L + [""] if any_row else []


def headline(stats):
    """The history row of this report's medians (HISTORY_COLUMNS), values as text, "" if unmeasured."""
    def ps(code, k):
        s = stats.get((code, k))
        return s["median"] if s else None

    def ratio(a, b):
        return "%.3f" % (a / b) if a and b else ""

    def rss(code, k):
        s = stats.get((code, k))
        v = median_of(s["rows"], "rss_max_kib") if s else None
        return "%.1f" % (v / 1024.0) if v else ""

    dry = stats.get(("wetdem", 1)) or stats.get(("wetdem", 2))
    row = {"date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%MZ"),
           "version": dry["rows"][0]["version"] if dry else ""}
    for k in (1, 2):
        row["dry_over_lammps_%d" % k] = ratio(ps("wetdem", k), ps("LAMMPS", k))
        row["wet_over_lammps_%d" % k] = ratio(ps("wetdem wet", k), ps("LAMMPS", k))
        row["wet_dry_cost_%d" % k] = ratio(ps("wetdem", k), ps("wetdem wet", k))
        row["dry_ps_%d" % k] = fmt(ps("wetdem", k)) if ps("wetdem", k) else ""
        row["wet_ps_%d" % k] = fmt(ps("wetdem wet", k)) if ps("wetdem wet", k) else ""
    row["speedup_1_to_2"] = ratio(ps("wetdem", 2), ps("wetdem", 1))
    row["dry_rss_max_mib_1"] = rss("wetdem", 1)
    row["lammps_rss_max_mib_1"] = rss("LAMMPS", 1)
    return row


def cmd_history_add(args):
    """Appends this results table's headline figures to the history file."""
    stats = summarize(read_tsv(args.tsv))
    rows = read_tsv(args.history)
    rows.append(headline(stats))
    write_tsv(args.history, rows, HISTORY_COLUMNS)


def history_lines(path):
    """Markdown table of the history file (oldest first), or nothing when there is none."""
    rows = read_tsv(path)
    if not rows:
        return []
    L = ["## History of the headline figures", "",
         "One row per full `benchmarks/run` (`benchmarks/history.tsv`): wetdem's dry and wet drum over",
         "LAMMPS's dry drum, the wet/dry cost and the 1 -> 2 rank speed-up, each a ratio of medians",
         "measured in that one run.", "",
         "| date (UTC) | version | dry / LAMMPS, 1 rank | 2 ranks | wet / LAMMPS, 1 rank | 2 ranks | wet/dry cost, 1 rank | 2 ranks | 1 -> 2 ranks | peak RSS 1 rank, wetdem / LAMMPS (MiB) |",
         "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        mem = "%s / %s" % (r.get("dry_rss_max_mib_1") or "-", r.get("lammps_rss_max_mib_1") or "-")
        L.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % tuple(
            [r.get("date_utc") or "-", r.get("version") or "-"] +
            [r.get(c) or "-" for c in ("dry_over_lammps_1", "dry_over_lammps_2", "wet_over_lammps_1",
                                       "wet_over_lammps_2", "wet_dry_cost_1", "wet_dry_cost_2",
                                       "speedup_1_to_2")] + [mem]))
    return L + [""]


def cmd_report(args):
    rows = read_tsv(args.tsv)
    meta = dict(kv.split("=", 1) for kv in args.meta)
    stats = summarize(rows)
    ranks = sorted({k[1] for k in stats})
    codes = [c for c in CODES if any(k[0] == c for k in stats)]
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    try:
        nproc = subprocess.run(["nproc"], capture_output=True, text=True).stdout.strip()
    except OSError:
        nproc = str(os.cpu_count())

    # Plain-text table for the terminal.
    print("\n%-18s %5s %4s  %-10s %-23s %s" % ("code", "ranks", "runs", "median", "(min - max)",
                                             "particle-steps/s"))
    for c in codes:
        for k in ranks:
            s = stats.get((c, k))
            if s:
                print("%-18s %5d %4d  %-10s (%s - %s)" % (c, k, s["n"], fmt(s["median"]),
                                                         fmt(s["lo"]), fmt(s["hi"])))
    ratio_lines = []
    for k in ranks:
        parts = []
        for mine in ("wetdem", "wetdem wet"):
            w = stats.get((mine, k))
            for peer in ("LIGGGHTS", "LAMMPS"):
                p = stats.get((peer, k))
                parts.append("%.2f" % (w["median"] / p["median"]) if w and p else "-")
        parts.append(cost(stats, k, "wetdem wet"))
        parts.append(cost(stats, k, "wetdem mesh"))
        ratio_lines.append((k,) + tuple(parts))
    print("\nratios of medians: ranks  wetdem/LIGGGHTS  wetdem/LAMMPS  wet/LIGGGHTS  wet/LAMMPS"
          "  wet/dry cost (paired windows min - max)  mesh/analytic cost (the same)")
    for k, a, b, c, d, e, f in ratio_lines:
        print("                   %5d  %15s  %13s  %12s  %10s  %-39s  %s" % (k, a, b, c, d, e, f))
    for c, k, cells in phase_shares(stats, codes, ranks):
        print("share of the run (median): %-18s %d rank(s)  %s" % (
            c, k, "  ".join("%s %s" % pair for pair in zip(PROFILE_SHARES, cells))))

    # Markdown report.
    L = []
    L.append("# %s" % (args.title or "Throughput: wetdem against LIGGGHTS and LAMMPS (rotating drum)"))
    L.append("")
    if meta.get("mode") == "quick":
        L.append("**QUICK MODE: a test of the benchmark script, not a measurement.** Short windows from")
        L.append("a start state that has not settled (the lattice is still falling, with few contacts),")
        L.append("so the numbers are not comparable with a full run or with the peers' RESULTS.md.")
        L.append("")
    L.append("Written by `benchmarks/run` on %s." % now)
    L.append("")
    L.append("## Machine")
    L.append("- `nproc`: %s; CPU: %s" % (nproc, cpu_model()))
    L.append("- kernel %s; sched_autogroup_enabled = %s"
             % (platform.release(), meta.get("autogroup_enabled", "?")))
    for c in codes:
        pr = sorted({r.get("priority") or "not recorded" for r in rows if r["code"] == c})
        L.append("- %s timed with: %s" % (c, "; ".join(pr)))
    L.append("")
    L.append("## What was timed")
    L.append("- Drum of `../shared/peers` (R = 60.5 mm, w = 22 mm, axis y, gravity -z, 25 RPM,")
    L.append("  N = 6494 spheres of r = 1.25 mm, E = 63 MPa, e = 0.9, mu_s = 0.3, mu_r = 0.01,")
    L.append("  dt = %s s)." % meta.get("dt", "2.5e-6"))
    if meta.get("state"):
        L.append("- Start state of the last run: %s" % meta["state"])
    if any(k[0] == "wetdem wet" for k in stats):
        L.append("- wetdem wet: the same drum with `drivers/cases/drum_wet.toml` (liquid bridges with the")
        L.append("  Willett force, migration, beta = 0.6, C_D = 0.5, no wall bridges); every particle starts")
        L.append("  from the state CSV with the case's film of 5 % of its volume. By default the wet drum first")
        L.append("  turns for 0.5 s (`--wet-spinup`) and every wet window restarts from that run's checkpoint,")
        L.append("  so the bridges have built up; \"wetdem wet started from\" and the Notes say which it was.")
    if any(k[0] == "wetdem mesh" for k in stats):
        L.append("- wetdem mesh: the dry drum with its walls from an STL file, `drivers/cases/drum_stl.toml`")
        L.append("  (`drivers/cases/drum.stl`, 9900 triangles, turning at 25 RPM; no analytic walls), its")
        L.append("  windows from the same start state, each right after the same window of \"wetdem\"")
        L.append("  (`--set mesh.0.start_time=0.0` as `drum.settle_time=0.0`: the mesh turns from the first step).")
        L.append("  LIGGGHTS' drum is a mesh drum too (6480 triangles).")
    for c in codes:
        st = sorted({r.get("start_state") or "?" for r in rows if r["code"] == c})
        L.append("- %s started from: %s" % (c, ", ".join("`%s`" % x for x in st)))
    L.append("- Each window: a separate run of N steps from the start state; throughput =")
    L.append("  particles x steps / loop time. LIGGGHTS and LAMMPS: the `Loop time` of the second")
    L.append("  `run` of the peers' `in.drum_run` (after 1000 untimed warm-up steps). wetdem:")
    L.append("  `particle_steps_per_second` of the run's `summary.json`.")
    L.append("- Median over the windows, min - max in brackets.")
    L.append("")
    L.append("## Commands")
    L.append("```")
    for line in meta.get("commands", "").split(" ;; "):
        if line.strip():
            L.append(line.strip())
    seen = set()
    for c in codes:
        for k in ranks:
            s = stats.get((c, k))
            if s and (c, k) not in seen:
                seen.add((c, k))
                L.append("# %s, %d rank(s), window 1:" % (c, k))
                L.append(s["rows"][0]["command"])
    L.append("```")
    L.append("")
    L.append("## Particle-timesteps per second")
    L.append("")
    head = "| code | version | " + " | ".join("%d rank%s" % (k, "" if k == 1 else "s")
                                              for k in ranks) + " | steps/window | particles |"
    L.append(head)
    L.append("|" + "---|" * (len(ranks) + 4))
    for c in CODES:
        if c.endswith(" before") and c not in codes:   # only a --before run has these rows
            continue
        cells = []
        ver = "-"
        steps, parts = set(), set()
        for k in ranks:
            s = stats.get((c, k))
            if s:
                cells.append("%s (%s - %s), %d runs" % (fmt(s["median"]), fmt(s["lo"]),
                                                        fmt(s["hi"]), s["n"]))
                ver = s["rows"][0]["version"] or "-"
                steps.update(s["steps"])
                parts.update(s["particles"])
            else:
                cells.append("not measured")
        L.append("| %s | %s | %s | %s | %s |" % (c, ver, " | ".join(cells),
                                                  ", ".join(sorted(steps)) or "-",
                                                  ", ".join(sorted(parts)) or "-"))
    L.append("")
    L.append("Ratios of the medians. `wetdem / PEER` (and `wetdem wet / PEER`) is wetdem's dry (wet)")
    L.append("drum throughput over the peer's dry drum on the same number of ranks: above 1, wetdem is")
    L.append("faster (issue 6's goal: 3 on 1 rank against LAMMPS, liquid included). `wet / dry cost`")
    L.append("is wetdem's dry over its wet throughput, i.e. the time per particle-step with the liquid")
    L.append("model over the time without it: 1.30 means the liquid costs 30 % more (goal of issues 3 and")
    L.append("6: at most 1.3); in brackets min - max of that ratio over the paired windows (window i of")
    L.append("the wet drum ran right after window i of the dry one). `mesh / analytic cost` is the same")
    L.append("for the walls: the analytic drum's throughput over the STL mesh drum's (\"wetdem mesh\"),")
    L.append("the time per particle-step with the mesh walls over that with the analytic walls.")
    L.append("")
    L.append("| ranks | wetdem / LIGGGHTS | wetdem / LAMMPS | wetdem wet / LIGGGHTS | wetdem wet / LAMMPS | wet / dry cost | mesh / analytic cost |")
    L.append("|---|---|---|---|---|---|---|")
    for line in ratio_lines:
        L.append("| %d | %s | %s | %s | %s | %s | %s |" % line)
    L.append("")
    L += wall_share_lines(stats, codes, ranks)
    ref = ", ".join("%s %d rank%s %.3g" % (c, k, "" if k == 1 else "s", v)
                    for (c, k), v in sorted(PEER_REFERENCE.items()))
    if any(k[0].endswith(" before") for k in stats):
        L += before_after_lines(stats, ranks)
    L.append("For reference, the peers' own steady-flow row (`../shared/peers/RESULTS.md`, t = 1.5 s,")
    L.append("one 20k-step window each): %s." % ref)
    L.append("")
    L += memory_lines(stats, codes, ranks)
    if args.history:
        L += history_lines(args.history)
    L.append("## Every window")
    L.append("")
    L.append("| code | ranks | window | steps | particles | loop (s) | particle-steps/s | load (1 min) | date (UTC) | end of the window |")
    L.append("|---|---|---|---|---|---|---|---|---|---|")
    for c in CODES:
        for r in sorted((r for r in rows if r["code"] == c),
                        key=lambda r: (int(r["ranks"]), int(r["rep"]))):
            L.append("| %s | %s | %s | %s | %s | %s | %.3g | %s | %s | %s |"
                     % (c, r["ranks"], r["rep"], r["steps"], r["particles"], r["loop_s"] or "-",
                        float(r["ps_per_s"]), r["load1"], r["date_utc"], r.get("detail") or "-"))
    L.append("")
    if meta.get("notes"):
        L.append("## Notes")
        for n in meta["notes"].split(" ;; "):
            if n.strip():
                L.append("- " + n.strip())
        L.append("")
    kept = kept_section(args.out)
    if kept:
        L += kept + [""]
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(L))
    os.replace(tmp, args.out)


def main():
    ap = argparse.ArgumentParser(description="helpers for benchmarks/run")
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("loop"); p.add_argument("log"); p.set_defaults(f=cmd_loop)
    p = sub.add_parser("version"); p.add_argument("log"); p.set_defaults(f=cmd_version)
    p = sub.add_parser("thermo"); p.add_argument("log"); p.set_defaults(f=cmd_thermo)
    p = sub.add_parser("data2csv"); p.add_argument("data"); p.add_argument("csv")
    p.set_defaults(f=cmd_data2csv)
    p = sub.add_parser("summary"); p.add_argument("json"); p.set_defaults(f=cmd_summary)
    p = sub.add_parser("rss"); p.add_argument("file"); p.set_defaults(f=cmd_rss)
    p = sub.add_parser("header"); p.set_defaults(f=lambda args: print("\t".join(COLUMNS)))
    p = sub.add_parser("history-add"); p.add_argument("tsv"); p.add_argument("history")
    p.set_defaults(f=cmd_history_add)
    p = sub.add_parser("detail"); p.add_argument("json")
    p.add_argument("--log", default="", help="the run's stdout, for the shares of --profile's phases")
    p.set_defaults(f=cmd_detail)
    p = sub.add_parser("merge"); p.add_argument("main"); p.add_argument("new")
    p.add_argument("--drop", action="append", default=[], help="also remove this code's old rows")
    p.set_defaults(f=cmd_merge)
    p = sub.add_parser("report"); p.add_argument("tsv"); p.add_argument("out")
    p.add_argument("--title", default="")
    p.add_argument("--history", default="", help="history.tsv of the headline figures to show")
    p.add_argument("--meta", action="append", default=[], help="KEY=VALUE")
    p.set_defaults(f=cmd_report)
    args = ap.parse_args()
    args.f(args)


if __name__ == "__main__":
    main()
