#!/usr/bin/python3
"""Helpers for benchmarks/scaling (stdlib only, run with /usr/bin/python3).

    scalinglib.py replicate SRC OUT K [--width W]
        K copies of the state SRC side by side along the drum axis y: copy k (0 <= k < K) is
        shifted by (k - (K-1)/2) * W (default W = 0.022 m, the drum width) and its ids are offset
        by k * N (N = the number of particles, or the largest id if that is larger); every other
        column is kept as it is written in SRC (a `film` column too). Comment lines are dropped.
        Prints the number of particles written.
    scalinglib.py add-row ROWS.tsv --run-dir DIR --log LOG --elapsed S [--field KEY=VALUE]...
        append one row: the --field values plus what DIR/summary.json, the --profile block of
        LOG and DIR/final.csv (sha1) say
    scalinglib.py merge MAIN.tsv NEW.tsv [--drop KEY]... [--drop-kind KIND]...
        replace MAIN's rows whose key (kind/variant/copies/ranks) is in NEW or is a --drop KEY,
        and drop all of MAIN's rows of each --drop-kind (the check runs go as one set)
    scalinglib.py check ROWS.tsv
        compare the final.csv of the check runs across rank counts (fills `same_as_ref`)
    scalinglib.py report TSV OUT.md [--results RESULTS.md] [--meta KEY=VALUE]...
        write the Markdown section (and put it into RESULTS.md between the section markers of
        benchlib.py), print it
    scalinglib.py estimate TSV --steps N --reps R --big-steps N --check-steps N --big-k K [--key KEY]... [--best]
        seconds a run with these settings would take, scaled from the rows of TSV (only the
        configurations KEY = kind/variant/copies/ranks if given; --best: at the best
        particle-steps/s of the rows per variant and rank count, for a quiet machine)
"""
import argparse
import collections
import csv
import datetime
import hashlib
import json
import os
import platform
import re
import statistics
import subprocess
import sys

from benchlib import SECTION_BEGIN, SECTION_END, cpu_model, fmt, read_tsv, write_tsv  # shared with benchmarks/run

COLUMNS = ["kind", "variant", "copies", "ranks", "rep", "steps", "particles", "ps_per_s",
           "loop_s", "elapsed_s", "halo_bytes_per_step", "imbalance", "rebalances", "contacts",
           "bridges", "liquid_relative_drift", "final_sha1", "same_as_ref", "profile",
           "date_utc", "load1", "state", "version", "priority", "command"]
PROFILE_HEAD = re.compile(r"^profile \(wall seconds, max over ranks; run ([0-9.eE+-]+) s\):")
PROFILE_LINE = re.compile(r"^\s+(\S.*?)\s+([0-9.eE+-]+)\s+([0-9.eE+-]+) %\s*$")


def die(msg):
    print("scalinglib: " + msg, file=sys.stderr)
    sys.exit(1)


def key_of(r):
    return "%s/%s/%s/%s" % (r["kind"], r["variant"], r["copies"], r["ranks"])


# ---- the lengthened drum ---------------------------------------------------------------------

def cmd_replicate(args):
    if args.copies < 1:
        die("K must be >= 1")
    with open(args.src) as f:
        lines = [l.rstrip("\r\n") for l in f]
    body = [l for l in lines if l.strip() and not l.lstrip().startswith("#")]
    if not body:
        die(args.src + ": empty")
    header = [h.strip() for h in body[0].split(",")]
    for need in ("id", "y"):
        if need not in header:
            die("%s: no '%s' column in the header" % (args.src, need))
    c_id, c_y = header.index("id"), header.index("y")
    c_r = header.index("radius") if "radius" in header else None
    rows = [l.split(",") for l in body[1:]]
    for i, r in enumerate(rows):
        if len(r) != len(header):
            die("%s: data line %d has %d fields, the header %d" % (args.src, i + 1, len(r), len(header)))
    n = len(rows)
    offset = max(n, max(int(r[c_id]) for r in rows))
    half = 0.5 * args.width
    worst = max(abs(float(r[c_y])) + (float(r[c_r]) if c_r is not None else 0.0) for r in rows)
    if worst > half * 1.001:
        print("scalinglib: warning: a particle of %s reaches |y| + r = %.6g m, beyond width/2 = %.6g m"
              % (args.src, worst, half), file=sys.stderr)
    with open(args.out + ".tmp", "w") as f:
        f.write("# %d copies along y of %s (shift (k - (K-1)/2) * %r m, ids + k * %d)\n"
                % (args.copies, os.path.abspath(args.src), args.width, offset))
        f.write(",".join(header) + "\n")
        for k in range(args.copies):
            shift = (k - (args.copies - 1) / 2.0) * args.width
            for r in rows:
                out = list(r)
                out[c_id] = str(int(r[c_id]) + k * offset)
                if shift != 0.0:
                    out[c_y] = "%.17g" % (float(r[c_y]) + shift)
                f.write(",".join(out) + "\n")
    os.replace(args.out + ".tmp", args.out)
    print(n * args.copies)


# ---- one run -> one row ----------------------------------------------------------------------

def parse_profile(log):
    """{phase: seconds} of the last --profile block of a wetdem log, in print order."""
    prof, inside = collections.OrderedDict(), False
    try:
        with open(log, errors="replace") as f:
            for line in f:
                if PROFILE_HEAD.match(line):
                    prof, inside = collections.OrderedDict(), True
                    continue
                m = PROFILE_LINE.match(line) if inside else None
                if m:
                    prof[m.group(1)] = float(m.group(2))
                else:
                    inside = False
    except OSError:
        pass
    return prof


def sha1(path):
    h = hashlib.sha1()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def cmd_add_row(args):
    row = dict(kv.split("=", 1) for kv in args.field)
    try:
        with open(os.path.join(args.run_dir, "summary.json")) as f:
            s = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        die("cannot read the summary of %s: %s" % (args.run_dir, e))
    if not isinstance(s.get("particle_steps_per_second"), (int, float)):
        die("no particle_steps_per_second in %s/summary.json" % args.run_dir)
    for k in ("halo_bytes_per_step", "imbalance", "rebalances", "contacts", "bridges",
              "liquid_relative_drift", "particles", "steps"):
        v = s.get(k)
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            row[k] = "%d" % v if isinstance(v, int) else repr(v)
    if s.get("liquid") is not True:
        row.pop("bridges", None)
        row.pop("liquid_relative_drift", None)
    row["ps_per_s"] = "%.6e" % s["particle_steps_per_second"]
    row["loop_s"] = "%.4f" % s.get("wall_seconds", 0.0)
    row["elapsed_s"] = "%.2f" % args.elapsed
    prof = parse_profile(args.log)
    row["profile"] = json.dumps(prof, separators=(",", ":")) if prof else ""
    final = os.path.join(args.run_dir, "final.csv")
    row["final_sha1"] = sha1(final) if os.path.exists(final) else ""
    row["date_utc"] = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    exists = os.path.exists(args.rows)
    with open(args.rows, "a", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, delimiter="\t", lineterminator="\n")
        if not exists:
            w.writeheader()
        w.writerow({k: row.get(k, "") for k in COLUMNS})
    print("%s particle-steps/s, halo %s B/step, imbalance %s%s"
          % (fmt(float(row["ps_per_s"])), row.get("halo_bytes_per_step", "?"),
             row.get("imbalance", "?"),
             ", bridges %s, liquid drift %s" % (row["bridges"], row["liquid_relative_drift"])
             if "bridges" in row else ""))


def cmd_check(args):
    """For the check runs of each variant: final.csv of every rank count against the smallest
    rank count's, byte for byte (the files are compared, the sha1 is only recorded)."""
    rows = read_tsv(args.rows)
    groups = collections.defaultdict(list)
    for r in rows:
        if r["kind"] == "check":
            groups[(r["variant"], r["copies"], r["steps"])].append(r)
    bad = 0
    for (variant, copies, steps), rs in sorted(groups.items()):
        rs.sort(key=lambda r: int(r["ranks"]))
        ref = rs[0]
        ref_file = os.path.join(args.run_root, run_name(ref), "final.csv")
        ref["same_as_ref"] = "reference"
        for r in rs[1:]:
            f = os.path.join(args.run_root, run_name(r), "final.csv")
            if not (os.path.exists(f) and os.path.exists(ref_file)):
                r["same_as_ref"] = "missing final.csv"
                bad += 1
                continue
            p = subprocess.run(["cmp", ref_file, f], capture_output=True, text=True)
            if p.returncode == 0:
                r["same_as_ref"] = "identical"
            else:
                r["same_as_ref"] = "DIFFERS: " + (p.stdout.strip() or p.stderr.strip()).replace("\t", " ")
                bad += 1
            print("check %s: final.csv on %s ranks vs %s rank(s): %s"
                  % (variant, r["ranks"], ref["ranks"], r["same_as_ref"]))
    write_tsv(args.rows, rows, COLUMNS)
    sys.exit(1 if bad else 0)


def run_name(r):
    return "%s_%s_k%s_np%s_r%s" % (r["kind"], r["variant"], r["copies"], r["ranks"], r["rep"])


def cmd_merge(args):
    new = read_tsv(args.new)
    keys = {key_of(r) for r in new} | set(args.drop)
    kept = [r for r in read_tsv(args.main)
            if key_of(r) not in keys and r["kind"] not in args.drop_kind]
    write_tsv(args.main, kept + new, COLUMNS)


# ---- the report ------------------------------------------------------------------------------

def stats_of(rows, kind, variant, copies, ranks):
    rs = [r for r in rows if r["kind"] == kind and r["variant"] == variant
          and r["copies"] == str(copies) and r["ranks"] == str(ranks)]
    if not rs:
        return None
    v = [float(r["ps_per_s"]) for r in rs]
    return dict(median=statistics.median(v), lo=min(v), hi=max(v), n=len(v), rows=rs,
                particles=int(rs[0]["particles"] or 0), steps=sorted({r["steps"] for r in rs}))


def cell(s):
    if not s:
        return "not measured"
    return "%s (%s - %s)" % (fmt(s["median"]), fmt(s["lo"]), fmt(s["hi"]))


def ratio(a, b, scale=1.0):
    return "%.2f" % (a["median"] / (scale * b["median"])) if a and b else "-"


def phase_median(rows):
    """{phase: median seconds} over the windows of one configuration, and the median loop s."""
    per = collections.OrderedDict()
    for r in rows:
        if r.get("profile"):
            for k, v in json.loads(r["profile"]).items():
                per.setdefault(k, []).append(v)
    loops = [float(r["loop_s"]) for r in rows if r.get("loop_s")]
    return ({k: statistics.median(v) for k, v in per.items()},
            statistics.median(loops) if loops else None)


def cmd_report(args):
    rows = read_tsv(args.tsv)
    meta = dict(kv.split("=", 1) for kv in args.meta)
    quick = meta.get("mode") == "quick"
    nproc = str(os.cpu_count())
    try:
        nproc = subprocess.run(["nproc"], capture_output=True, text=True).stdout.strip() or nproc
    except OSError:
        pass
    timed = [r for r in rows if r["kind"] == "timed"]
    big_k = meta.get("big_k", "16")
    L = [SECTION_BEGIN]
    L.append("## Scaling of wetdem (rotating drum)%s" % (" - QUICK MODE TEST" if quick else ""))
    L.append("")
    if quick:
        L.append("**QUICK MODE: a test of benchmarks/scaling, not a measurement.** A few hundred steps,")
        L.append("one window per configuration, at low priority on a shared machine: the numbers only")
        L.append("show that every part of the script runs.")
        L.append("")
    dates = sorted(r["date_utc"] for r in rows if r.get("date_utc"))
    loads = [float(r["load1"]) for r in rows if r.get("load1")]
    L.append("Written by `benchmarks/scaling` on %s; runs from %s to %s (UTC)."
             % (datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
                dates[0] if dates else "-", dates[-1] if dates else "-"))
    L.append("")
    L.append("**Machine:** `nproc` = %s, CPU: %s, kernel %s, sched_autogroup_enabled = %s; %s."
             % (nproc, cpu_model(), platform.release(), meta.get("autogroup_enabled", "?"),
                "; ".join(sorted({r["priority"] for r in rows if r.get("priority")})) or "priority not recorded"))
    if loads:
        L.append("1-minute load average at the start of the runs: %.2f - %.2f." % (min(loads), max(loads)))
    versions = sorted({r["version"] for r in rows if r.get("version")})
    L.append("wetdem: %s. Start state: %s." % (", ".join(versions) or "?",
                                               ", ".join(sorted({"`%s`" % r["state"] for r in rows if r.get("state")})) or "?"))
    L.append("")
    L.append("Every number is wetdem's `summary.json` of one run (`particle_steps_per_second` is")
    L.append("particles x steps / wall time of the time loop; `halo_bytes_per_step` is summed over the")
    L.append("ranks; `imbalance` is max/mean owned particles at the end). Each timed configuration runs")
    L.append("as separate windows, interleaved (window 1 of every configuration, then window 2, ...);")
    L.append("the tables give the median and, in brackets, min - max over the windows. The dry drum is")
    L.append("`%s`, the wet drum `%s` (from a start CSV without a film column every"
             % (meta.get("dry_case", "drivers/cases/drum.toml"), meta.get("wet_case", "drivers/cases/drum_wet.toml")))
    L.append("particle starts with the case's film, 5 % of its volume), both from the same start state")
    L.append("with the drum turning at 25 RPM from the first step.")
    L.append("")

    # Strong scaling.
    L.append("### Strong scaling (1 -> 2 ranks)")
    L.append("")
    L.append("Speed-up = median particle-steps/s on 2 ranks / median on 1 rank (2.00 = perfect);")
    L.append("efficiency = speed-up / 2. Issue 6's targets: speed-up >= 1.85 on the 6494-particle drum,")
    L.append(">= 1.95 on the 100 000-particle drum. `wet / dry cost` = dry / wet particle-steps/s")
    L.append("(the liquid model's cost per particle-step; issues 3 and 6: at most 1.3).")
    L.append("")
    L.append("| drum | particles | steps/window | windows | 1 rank: particle-steps/s | 2 ranks: particle-steps/s | speed-up | efficiency |")
    L.append("|---|---|---|---|---|---|---|---|")
    for label, variant, copies in (("dry", "dry", 1), ("wet", "wet", 1),
                                   ("dry, %s copies along the axis" % big_k, "dry", big_k)):
        s1 = stats_of(timed, "timed", variant, copies, 1)
        s2 = stats_of(timed, "timed", variant, copies, 2)
        if not s1 and not s2:
            continue
        ref = s1 or s2
        sp = ratio(s2, s1)
        eff = "%.0f %%" % (50.0 * s2["median"] / s1["median"]) if s1 and s2 else "-"
        L.append("| %s | %d | %s | %s | %s | %s | %s | %s |"
                 % (label, ref["particles"], ", ".join(ref["steps"]),
                    "/".join(str(s["n"]) for s in (s1, s2) if s), cell(s1), cell(s2), sp, eff))
    costs = []
    for k in (1, 2):
        d = stats_of(timed, "timed", "dry", 1, k)
        w = stats_of(timed, "timed", "wet", 1, k)
        if d and w:
            costs.append("%d rank%s %s" % (k, "" if k == 1 else "s", ratio(d, w)))
    if costs:
        L.append("")
        L.append("wet / dry cost (6494 particles): %s." % ", ".join(costs))
    L.append("")

    # Weak scaling.
    L.append("### Weak scaling (particles per rank fixed)")
    L.append("")
    L.append("The drum lengthened along its axis: K copies of the start state side by side along y")
    L.append("(copy k shifted by (k - (K-1)/2) x 0.022 m, ids offset by k x N), `drum.width` = K x 0.022 m.")
    L.append("K copies on 1 rank against 2K copies on 2 ranks; efficiency = particle-steps/s(2 ranks) /")
    L.append("(2 x particle-steps/s(1 rank)), 100 % = perfect (issue 6: >= 95 %, at about 25 000")
    L.append("particles per rank, i.e. K = 4).")
    L.append("")
    L.append("| particles per rank | 1 rank (K copies): particle-steps/s | 2 ranks (2K copies): particle-steps/s | efficiency |")
    L.append("|---|---|---|---|")
    weak_ks = sorted({int(r["copies"]) for r in timed if r["variant"] == "dry" and r["ranks"] == "1"})
    for k in weak_ks:
        s1 = stats_of(timed, "timed", "dry", k, 1)
        s2 = stats_of(timed, "timed", "dry", 2 * k, 2)
        if not s2:
            continue
        eff = "%.1f %%" % (100.0 * s2["median"] / (2.0 * s1["median"]))
        L.append("| %d (K = %d: %d on 1 rank, %d on 2) | %s | %s | %s |"
                 % (s1["particles"], k, s1["particles"], s2["particles"], cell(s1), cell(s2), eff))
    L.append("")

    # Halo, imbalance and the invariance check.
    checks = [r for r in rows if r["kind"] == "check"]
    if checks:
        st = sorted({r["steps"] for r in checks})
        L.append("### Halo volume, load imbalance and decomposition invariance (%s steps)" % ", ".join(st))
        L.append("")
        L.append("The same window of %s steps from the start state on each rank count (4 and 8 ranks"
                 % ", ".join(st))
        L.append("oversubscribe the %s cores: the wall times are meaningless, the other columns are not)."
                 % nproc)
        L.append("Halo bytes per step are summed over the ranks; per particle = divided by the particle")
        L.append("count. `final.csv` is compared byte for byte (`cmp`) with the run on the fewest ranks: wetdem")
        L.append("promises bit-identical results on any number of ranks.")
        L.append("")
        L.append("| drum | ranks | halo bytes/step | halo bytes per particle per step | imbalance | rebalances | final.csv (cmp with the fewest ranks) |")
        L.append("|---|---|---|---|---|---|---|")
        for r in sorted(checks, key=lambda r: (r["variant"], int(r["ranks"]))):
            n = int(r["particles"] or 0)
            halo = float(r["halo_bytes_per_step"] or 0)
            L.append("| %s | %s | %s | %s | %s | %s | %s |"
                     % (r["variant"], r["ranks"], "%.0f" % halo, "%.1f" % (halo / n) if n else "-",
                        "%.3f" % float(r["imbalance"]) if r.get("imbalance") else "-",
                        r.get("rebalances") or "-", r.get("same_as_ref") or "not compared"))
        L.append("")
        # Decomposition invariance of the timed windows too (same configuration, same steps).
        groups = collections.defaultdict(set)
        for r in timed:
            if r.get("final_sha1"):
                groups[(r["variant"], r["copies"], r["steps"])].add((r["ranks"], r["final_sha1"]))
        lines = []
        for (variant, copies, steps), s in sorted(groups.items()):
            ranks = sorted({x[0] for x in s}, key=int)
            if len(ranks) > 1 or len(s) > 1:
                same = len({x[1] for x in s}) == 1
                lines.append("%s drum, %s cop%s, %s steps, ranks %s: %s"
                             % (variant, copies, "y" if copies == "1" else "ies", steps,
                                "/".join(ranks), "all windows identical" if same else "**windows differ**"))
        if lines:
            L.append("The timed windows' final.csv (sha1) agree as well: " + "; ".join(lines) + ".")
            L.append("")

    # Profile.
    configs = [("dry 1 rank", "dry", 1, 1), ("dry 2 ranks", "dry", 1, 2),
               ("wet 1 rank", "wet", 1, 1), ("wet 2 ranks", "wet", 1, 2),
               ("dry x%s, 1 rank" % big_k, "dry", big_k, 1), ("dry x%s, 2 ranks" % big_k, "dry", big_k, 2)]
    prof = []
    for label, variant, copies, k in configs:
        s = stats_of(timed, "timed", variant, copies, k)
        if s:
            ph, loop = phase_median(s["rows"])
            if ph:
                prof.append((label, ph, loop, s))
    if prof:
        L.append("### Where the time goes (`--profile`)")
        L.append("")
        L.append("wetdem's `--profile` of the timed windows: seconds per phase, the maximum over the")
        L.append("ranks, median over the windows, and in brackets the share of the time loop (the median")
        L.append("wall time of the loop is the last row; the maxima over ranks need not add up to it).")
        L.append("`ns/particle-step` is the phase's seconds per particle per step (on 2 ranks the")
        L.append("slowest rank's time, over all particles).")
        L.append("")
        phases = []
        for _, ph, _, _ in prof:
            for p in ph:
                if p not in phases:
                    phases.append(p)
        L.append("| phase | " + " | ".join(p[0] for p in prof) + " |")
        L.append("|---|" + "---|" * len(prof))
        for p in phases:
            cells = []
            for _, ph, loop, s in prof:
                if p in ph:
                    sec = ph[p]
                    nsps = 1e9 * sec / (s["particles"] * int(s["steps"][0])) if s["particles"] else 0
                    cells.append("%.3g s (%.0f %%), %.3g ns" % (sec, 100.0 * sec / loop if loop else 0, nsps))
                else:
                    cells.append("-")
            L.append("| %s | %s |" % (p, " | ".join(cells)))
        L.append("| time loop | %s |" % " | ".join(
            "%.3g s, %.3g ns" % (loop, 1e9 * loop / (s["particles"] * int(s["steps"][0])))
            for _, _, loop, s in prof))
        L.append("")

    # Commands.
    L.append("### Commands")
    L.append("")
    L.append("```")
    if meta.get("invocation"):
        L.append(meta["invocation"])
    for line in meta.get("prep", "").split(" ;; "):
        if line.strip():
            L.append(line.strip())
    seen = set()
    for r in sorted(rows, key=lambda r: (r["kind"] != "check", r["variant"], int(r["copies"]),
                                         int(r["ranks"]), int(r["rep"]))):
        key = key_of(r)
        if key in seen:
            continue
        seen.add(key)
        L.append("# %s, %s drum, %s cop%s, %s rank%s, window %s:"
                 % (r["kind"], r["variant"], r["copies"], "y" if r["copies"] == "1" else "ies",
                    r["ranks"], "" if r["ranks"] == "1" else "s", r["rep"]))
        L.append(r["command"])
    L.append("```")
    L.append("")
    L.append("Raw rows (one per run, with the profile as JSON): `%s`." % meta.get("tsv", "benchmarks/scaling.tsv"))
    if meta.get("notes"):
        L.append("")
        for n in meta["notes"].split(" ;; "):
            if n.strip():
                L.append("- " + n.strip())
    L.append(SECTION_END)
    text = "\n".join(L) + "\n"
    with open(args.out + ".tmp", "w") as f:
        f.write(text)
    os.replace(args.out + ".tmp", args.out)
    if args.results:
        put_section(args.results, text)
    sys.stdout.write(text)


def put_section(path, text):
    """Replace the section between the markers in path (or append it; create path if missing)."""
    try:
        with open(path) as f:
            old = f.read()
    except OSError:
        old = ""
    i = old.find(SECTION_BEGIN)
    if i >= 0:
        j = old.find(SECTION_END, i)
        j = len(old) if j < 0 else j + len(SECTION_END)
        new = old[:i] + text.rstrip("\n") + old[j:]
    else:
        new = old + ("\n" if old and not old.endswith("\n") else "") + ("\n" if old else "") + text
    with open(path + ".tmp", "w") as f:
        f.write(new)
    os.replace(path + ".tmp", path)


def cmd_estimate(args):
    """Seconds for a run with the given settings: per configuration, the start-up time measured
    (elapsed - loop) plus the loop time scaled by the steps, times the windows. With --best, the
    loop runs at the best particle-steps/s any row shows for the same variant and rank count, and
    the start-up is the shortest of the rows with the same copies: an estimate for a quiet machine
    from rows timed on a loaded one (a rank that waits for the CPU makes a row useless)."""
    rows = read_tsv(args.tsv)
    total = 0.0
    per = collections.defaultdict(list)
    best_ps = collections.defaultdict(float)
    best_start = {}
    for r in rows:
        per[key_of(r)].append(r)
        k = (r["variant"], r["ranks"])
        best_ps[k] = max(best_ps[k], float(r["ps_per_s"]))
        st = max(0.0, float(r["elapsed_s"]) - float(r["loop_s"]))
        best_start[r["copies"]] = min(best_start.get(r["copies"], st), st)
    for key, rs in per.items():
        if args.key and key not in args.key:
            continue
        kind, copies = rs[0]["kind"], rs[0]["copies"]
        steps = int(rs[0]["steps"])
        n = int(rs[0]["particles"])
        if args.best:
            start = best_start[copies]
            loop = n * steps / best_ps[(rs[0]["variant"], rs[0]["ranks"])]
        else:
            loop = statistics.median(float(r["loop_s"]) for r in rs)
            start = statistics.median(max(0.0, float(r["elapsed_s"]) - float(r["loop_s"])) for r in rs)
        if kind == "check":
            want, windows = args.check_steps, 1
        elif copies == str(args.big_k):
            want, windows = args.big_steps, args.reps
        else:
            want, windows = args.steps, args.reps
        total += windows * (start + loop * want / steps)
    print("%.0f" % total)


def main():
    ap = argparse.ArgumentParser(description="helpers for benchmarks/scaling")
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("replicate"); p.add_argument("src"); p.add_argument("out")
    p.add_argument("copies", type=int); p.add_argument("--width", type=float, default=0.022)
    p.set_defaults(f=cmd_replicate)
    p = sub.add_parser("add-row"); p.add_argument("rows")
    p.add_argument("--run-dir", required=True); p.add_argument("--log", required=True)
    p.add_argument("--elapsed", type=float, required=True)
    p.add_argument("--field", action="append", default=[], help="KEY=VALUE")
    p.set_defaults(f=cmd_add_row)
    p = sub.add_parser("check"); p.add_argument("rows"); p.add_argument("--run-root", required=True)
    p.set_defaults(f=cmd_check)
    p = sub.add_parser("merge"); p.add_argument("main"); p.add_argument("new")
    p.add_argument("--drop", action="append", default=[], help="also remove the rows of this key")
    p.add_argument("--drop-kind", action="append", default=[], help="remove all old rows of this kind")
    p.set_defaults(f=cmd_merge)
    p = sub.add_parser("report"); p.add_argument("tsv"); p.add_argument("out")
    p.add_argument("--results", default="")
    p.add_argument("--meta", action="append", default=[], help="KEY=VALUE")
    p.set_defaults(f=cmd_report)
    p = sub.add_parser("estimate"); p.add_argument("tsv")
    for o in ("--steps", "--reps", "--big-steps", "--check-steps", "--big-k"):
        p.add_argument(o, type=int, required=True)
    p.add_argument("--key", action="append", default=[], help="only this configuration")
    p.add_argument("--best", action="store_true", help="at the best throughput of the rows")
    p.set_defaults(f=cmd_estimate)
    args = ap.parse_args()
    args.f(args)


if __name__ == "__main__":
    main()
