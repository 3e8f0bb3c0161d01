#!/usr/bin/python3
"""Fuzzing of wetdem's inputs (issue #13 point 6): seeded mutations of a case file, of a particle
CSV and of a checkpoint, each run on 2 ranks for a few steps.

    fuzz_inputs.py --wetdem build/wetdem --mpiexec mpiexec --out /tmp/fuzz [--seed 13]
                   [--cases 300] [--checkpoints 100] [--only case:17 | --only checkpoint:4 | --only regression:2]

The inputs are tests/fuzz/base_case.toml and base_particles.csv; the checkpoint is the one the
unmutated case writes at its end. Mutation N of a kind is drawn from random.Random("SEED:KIND:N")
(mutate_text.py, mutate_checkpoint.py) and printed as JSON operations; --only KIND:N runs that one
alone, --ops JSON --target toml|csv|checkpoint runs given operations. tests/fuzz/regressions.json
holds the operations of every mutation that found a bug; they run with every invocation.

A mutation passes when wetdem either
  - exits 0 with sane output: final.csv with the expected particle count and columns, every value
    finite, ids ascending, radius > 0, film and liquid >= 0; summary.json agreeing; series.csv
    finite (the angle of repose may be NaN), or
  - exits non-zero with exactly one line starting "wetdem: error" on stderr, and that line starts
    "wetdem: error: " (not "wetdem: error on rank N", the path of an unexpected exception),
and in either case within --timeout seconds and with no crash or sanitizer report. The last line
is "fuzz_inputs.py: OK: ..." when every mutation passed; otherwise each failure is listed with the
command that reproduces it and the exit code is 1.

Runs are bounded to a few steps: the case has time.end_time = 4 dt; when a mutation leaves a valid
end time and dt more than 40 steps apart (e.g. dt = 1e-300, a deleted end_time), --end-time = 4 dt of
the mutated case is passed (so the time keys are still read and checked by wetdem).
"""
import argparse
import concurrent.futures
import json
import math
import os
import random
import shutil
import signal
import subprocess
import sys
import time
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import mutate_checkpoint  # noqa: E402
import mutate_text  # noqa: E402

FINAL_COLUMNS = "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,film,liquid"
CRASH_SIGNATURES = ["Segmentation fault", "AddressSanitizer", "LeakSanitizer", "UndefinedBehaviorSanitizer",
                    "ThreadSanitizer", "runtime error:", "terminate called", "core dumped", "Aborted", "signal ",
                    "MPI_ABORT", "mpirun noticed", "exited on signal", "Floating point exception", "stack smashing",
                    "free(): ", "malloc(): ", "double free", "std::bad_alloc"]
MAX_STEPS = 40  # a mutated case whose end time is further away gets --end-time = 4 dt
DEFAULT_DT = 2.5e-6


class Verdict:
    def __init__(self, ok, what):
        self.ok, self.what = ok, what


# ---- running ------------------------------------------------------------------------------------

def run(cmd, timeout, cwd):
    """(exit code or None on timeout, stdout, stderr, seconds); a run past the timeout is killed."""
    env = dict(os.environ)
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
    env.setdefault("OMPI_MCA_btl_vader_single_copy_mechanism", "none")
    # mpiexec waits this long (1 s by default) before it kills the other ranks of a run in which
    # one exited non-zero: most mutations are refused, and that wait was 2/3 of their time (1.5 s
    # against 0.5 s for a refused case file on 2 ranks). The error line is printed before exit.
    env.setdefault("OMPI_MCA_odls_base_sigkill_timeout", "0")
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, cwd=cwd, env=env, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, start_new_session=True)
    try:
        out, err = p.communicate(timeout=timeout)
        rc = p.returncode
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)  # mpiexec and its ranks: the session this call started
        out, err = p.communicate()
        rc = None
    return rc, out.decode("utf-8", "replace"), err.decode("utf-8", "replace"), time.monotonic() - t0


# ---- judging ------------------------------------------------------------------------------------

def finite_csv(path, allow_nan=()):
    """(header, rows as float lists) of a CSV of numbers; raises ValueError for a bad one."""
    with open(path) as fh:
        lines = [l.rstrip("\n") for l in fh if l.strip() and not l.startswith("#")]
    if not lines:
        raise ValueError("%s is empty" % os.path.basename(path))
    header = lines[0].split(",")
    rows = []
    for k, line in enumerate(lines[1:], start=2):
        fields = line.split(",")
        if len(fields) != len(header):
            raise ValueError("%s row %d has %d fields, the header %d" % (os.path.basename(path), k, len(fields), len(header)))
        values = [float(f) for f in fields]
        for name, v in zip(header, values):
            if not math.isfinite(v) and name not in allow_nan:
                raise ValueError("%s row %d: %s = %r" % (os.path.basename(path), k, name, v))
        rows.append(values)
    return header, rows


def check_outputs(run_dir, expected_particles):
    """'' when a finished run's outputs are sane, else what is wrong."""
    final = os.path.join(run_dir, "final.csv")
    if not os.path.exists(final):
        return "exit 0 but no final.csv"
    try:
        header, rows = finite_csv(final)
        if ",".join(header) != FINAL_COLUMNS:
            return "final.csv header is %s" % ",".join(header)
        if not rows:
            return "final.csv has no particles"
        if expected_particles is not None and len(rows) != expected_particles:
            return "final.csv has %d particles, the input %d" % (len(rows), expected_particles)
        col = {name: k for k, name in enumerate(header)}
        for a, b in zip(rows, rows[1:]):
            if not a[0] < b[0]:
                return "final.csv ids not ascending (%r then %r)" % (a[0], b[0])
        for r in rows:
            if not (r[col["radius"]] > 0 and r[col["film"]] >= 0 and r[col["liquid"]] >= 0):
                return "final.csv particle %d has radius %r film %r liquid %r" % (r[0], r[col["radius"]], r[col["film"]], r[col["liquid"]])
        with open(os.path.join(run_dir, "summary.json")) as fh:
            summary = json.load(fh)
        if summary.get("particles") != len(rows):
            return "summary.json particles = %r, final.csv %d" % (summary.get("particles"), len(rows))
        for key in ("simulated_time", "kinetic_energy", "liquid_final", "liquid_relative_drift"):
            v = summary.get(key)
            if not isinstance(v, (int, float)) or not math.isfinite(v):
                return "summary.json %s = %r" % (key, v)
        if abs(summary["liquid_relative_drift"]) > 1e-9:
            return "summary.json liquid_relative_drift = %r" % summary["liquid_relative_drift"]
        finite_csv(os.path.join(run_dir, "series.csv"), allow_nan=("angle_of_repose_deg",))
    except (OSError, ValueError, KeyError) as e:
        return "bad output: %s" % e
    return ""


def judge(rc, out, err, run_dir, expected_particles):
    if rc is None:
        return Verdict(False, "no exit within the timeout (a hang?)")
    for sig in CRASH_SIGNATURES:
        if sig in err or sig in out:
            return Verdict(False, "crash signature %r (exit %d)" % (sig, rc))
    error_lines = [l for l in err.splitlines() if l.startswith("wetdem: error")]
    if rc != 0:
        if len(error_lines) != 1:
            return Verdict(False, "exit %d with %d 'wetdem: error' lines: %s" % (rc, len(error_lines), error_lines[:3] or err[-300:]))
        if not error_lines[0].startswith("wetdem: error: "):
            return Verdict(False, "exit %d through the unexpected-exception path: %s" % (rc, error_lines[0]))
        return Verdict(True, "refused: " + error_lines[0][len("wetdem: error: "):])
    if error_lines:
        return Verdict(False, "exit 0 with an error line: %s" % error_lines[0])
    problem = check_outputs(run_dir, expected_particles)
    return Verdict(not problem, problem or "ran")


# ---- the mutated inputs -------------------------------------------------------------------------

def read_latin1(path):
    with open(path, encoding="latin-1", newline="") as fh:
        return fh.read()


def write_latin1(path, text):
    with open(path, "w", encoding="latin-1", errors="replace", newline="") as fh:
        fh.write(text)


def csv_rows(text):
    lines = [l for l in text.split("\n") if l.strip(" \t\r") and not l.strip(" \t\r").startswith("#")]
    return max(len(lines) - 1, 0)


def case_plan(case_text, csv_text):
    """(extra command-line arguments, expected particle count or None) for a mutated case."""
    try:
        doc = tomllib.loads(case_text)
    except (tomllib.TOMLDecodeError, ValueError):
        return ["--end-time", repr(4 * DEFAULT_DT)], None  # wetdem refuses it too (or reads it otherwise: stay short)
    t = doc.get("time") if isinstance(doc.get("time"), dict) else {}
    number = lambda v: isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
    dt = t.get("dt", DEFAULT_DT)
    end = t.get("end_time", 1.5)
    args = []
    if number(dt) and dt > 0 and number(end) and end >= 0 and end / dt > MAX_STEPS:
        args = ["--end-time", repr(4 * dt)]
    init = doc.get("init") if isinstance(doc.get("init"), dict) else {}
    from_csv = init.get("source") == "csv" and init.get("csv_file") == "particles.csv"
    return args, (csv_rows(csv_text) if from_csv else None)


class Fuzzer:
    def __init__(self, a):
        self.a = a
        self.wetdem = [a.mpiexec, "-n", str(a.np), "--oversubscribe", a.wetdem]
        self.base_case = read_latin1(os.path.join(HERE, "base_case.toml"))
        self.base_csv = read_latin1(os.path.join(HERE, "base_particles.csv"))
        self.results = []  # (label, verdict, seconds, reproduce)

    def case_dir(self, label):
        d = os.path.join(self.a.out, label.replace(":", "_"))
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)
        return d

    def finish(self, label, ops, target, rc, out, err, secs, run_dir, expected, reproduce):
        v = judge(rc, out, err, run_dir, expected)
        self.results.append((label, v, secs, reproduce))
        print("%-15s %-10s %5.2fs %s %s | %s" % (label, target, secs, "PASS" if v.ok else "FAIL", v.what[:150],
                                                json.dumps(ops)[:400]), flush=True)
        d = os.path.dirname(run_dir)
        if v.ok and not self.a.keep:
            shutil.rmtree(d, ignore_errors=True)
        else:
            with open(os.path.join(d, "ops.json"), "w") as fh:
                json.dump({"target": target, "ops": ops}, fh)
            for name, text in (("stdout.txt", out), ("stderr.txt", err)):
                with open(os.path.join(d, name), "w") as fh:
                    fh.write(text)
        return v

    def run_case(self, label, target, ops, reproduce):
        d = self.case_dir(label)
        case_text, csv_text = self.base_case, self.base_csv
        if target == "toml":
            case_text = mutate_text.apply_ops(case_text, ops, "toml")
        else:
            csv_text = mutate_text.apply_ops(csv_text, ops, "csv")
        write_latin1(os.path.join(d, "case.toml"), case_text)
        write_latin1(os.path.join(d, "particles.csv"), csv_text)
        extra, expected = case_plan(case_text, csv_text)
        run_dir = os.path.join(d, "run")
        rc, out, err, secs = run(self.wetdem + ["case.toml", "--out", run_dir] + extra, self.a.timeout, d)
        return self.finish(label, ops, target, rc, out, err, secs, run_dir, expected, reproduce)

    def run_checkpoint(self, label, ops, reproduce):
        d = self.case_dir(label)
        path = os.path.join(d, "mutated.h5")
        shutil.copyfile(self.checkpoint, path)
        note = ""
        try:
            mutate_checkpoint.apply_ops(path, ops)
        except Exception as e:  # an earlier raw mutation may leave nothing h5py can edit
            note = " (h5py could not apply every operation: %s)" % str(e).splitlines()[0][:80]
        expected = None
        try:
            import h5py
            with h5py.File(path, "r") as f:
                expected = int(f.attrs["particles"])
        except Exception:
            pass
        run_dir = os.path.join(d, "run")
        end = repr(self.checkpoint_time + 4 * DEFAULT_DT)
        rc, out, err, secs = run(self.wetdem + ["--restart", path, "--out", run_dir, "--end-time", end], self.a.timeout, d)
        return self.finish(label, ops, "checkpoint" + note, rc, out, err, secs, run_dir, expected, reproduce)

    # ---- the base run and its checkpoint ----
    def prepare_base(self):
        d = self.case_dir("base")
        write_latin1(os.path.join(d, "case.toml"), self.base_case)
        write_latin1(os.path.join(d, "particles.csv"), self.base_csv)
        run_dir = os.path.join(d, "run")
        rc, out, err, secs = run(self.wetdem + ["case.toml", "--out", run_dir], 10 * self.a.timeout, d)
        v = judge(rc, out, err, run_dir, csv_rows(self.base_csv))
        if not v.ok or v.what != "ran":
            sys.exit("fuzz_inputs.py: FAILED: the unmutated case does not run (%s)\n%s\n%s" % (v.what, out, err))
        points = sorted(f for f in os.listdir(run_dir) if f.startswith("checkpoint_") and f.endswith(".h5"))
        if not points:
            sys.exit("fuzz_inputs.py: FAILED: the unmutated case wrote no checkpoint")
        self.checkpoint = os.path.join(d, "base_checkpoint.h5")
        shutil.copyfile(os.path.join(run_dir, points[-1]), self.checkpoint)
        import h5py
        with h5py.File(self.checkpoint, "r") as f:
            self.checkpoint_time = float(f.attrs["time"])
            contacts = int(f.attrs["contacts"])
        bad = mutate_checkpoint.verify_checksums(self.checkpoint)
        if bad or contacts == 0:
            sys.exit("fuzz_inputs.py: FAILED: checksum_of disagrees with wetdem on %s, or no contacts (%d)" % (bad, contacts))
        self.layout = mutate_checkpoint.layout_of(self.checkpoint)
        print("base case: ran in %.2f s; checkpoint %s at t = %r s, %d contacts, checksums reproduced"
              % (secs, points[-1], self.checkpoint_time, contacts), flush=True)
        v = self.run_checkpoint("base:restart", [], "")
        if not v.ok or v.what != "ran":
            sys.exit("fuzz_inputs.py: FAILED: the unmutated checkpoint does not restart (%s)" % v.what)


def case_ops(seed, index, fuzzer):
    rng = random.Random("%d:case:%d" % (seed, index))
    target = "toml" if rng.random() < 0.55 else "csv"
    base = fuzzer.base_case if target == "toml" else fuzzer.base_csv
    return target, mutate_text.choose_ops(rng, base, target)


def checkpoint_ops(seed, index, fuzzer):
    return mutate_checkpoint.choose_ops(random.Random("%d:checkpoint:%d" % (seed, index)), fuzzer.layout)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--wetdem", required=True)
    p.add_argument("--mpiexec", default="mpiexec")
    p.add_argument("--out", required=True, help="work directory (failed mutations are kept there)")
    p.add_argument("--seed", type=int, default=13)
    p.add_argument("--cases", type=int, default=300, help="mutations of the case file and the CSV")
    p.add_argument("--checkpoints", type=int, default=100, help="mutations of the checkpoint")
    p.add_argument("--np", type=int, default=2)
    p.add_argument("--timeout", type=float, default=10.0, help="seconds per run")
    p.add_argument("--jobs", type=int, default=1,
                   help="mutations run at once (each on --np ranks; their order in the log then varies)")
    p.add_argument("--only", help="one mutation: case:N, checkpoint:N or regression:N")
    p.add_argument("--ops", help="JSON operations to apply (with --target)")
    p.add_argument("--target", choices=["toml", "csv", "checkpoint"])
    p.add_argument("--regressions", default=os.path.join(HERE, "regressions.json"))
    p.add_argument("--keep", action="store_true", help="keep the directories of passing mutations too")
    a = p.parse_args()
    a.out = os.path.abspath(a.out)
    a.wetdem = os.path.abspath(a.wetdem) if os.path.exists(a.wetdem) else a.wetdem
    os.makedirs(a.out, exist_ok=True)

    with open(a.regressions) as fh:
        regressions = json.load(fh)
    f = Fuzzer(a)
    t0 = time.monotonic()
    f.prepare_base()
    me = [sys.executable, os.path.abspath(__file__), "--wetdem", a.wetdem, "--mpiexec", a.mpiexec, "--out", a.out,
          "--seed", str(a.seed)]
    jobs = []  # (label, target, ops)
    if a.ops:
        jobs.append(("given", a.target, json.loads(a.ops)))
    wanted = a.only.split(":") if a.only else None
    for i in range(a.cases):
        if wanted is None and a.ops is None or wanted == ["case", str(i)]:
            jobs.append(("case:%d" % i,) + case_ops(a.seed, i, f))
    for i in range(a.checkpoints):
        if wanted is None and a.ops is None or wanted == ["checkpoint", str(i)]:
            jobs.append(("checkpoint:%d" % i, "checkpoint", checkpoint_ops(a.seed, i, f)))
    for i, r in enumerate(regressions):
        if wanted is None and a.ops is None or wanted == ["regression", str(i)]:
            jobs.append(("regression:%d" % i, r["target"], r["ops"]))
    if (wanted or a.ops) and not jobs:
        sys.exit("fuzz_inputs.py: nothing to run for --only %s" % a.only)

    print("fuzz_inputs.py: seed %d, %d mutations on %d ranks, timeout %g s; reproduce one with: %s --only KIND:N"
          % (a.seed, len(jobs), a.np, a.timeout, " ".join(me)), flush=True)
    def run_one(job):
        label, target, ops = job
        reproduce = " ".join(me + ["--only", label]) if label != "given" else ""
        if target == "checkpoint":
            f.run_checkpoint(label, ops, reproduce)
        else:
            f.run_case(label, target, ops, reproduce)

    # each mutation has its own directory: they may run side by side
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        list(pool.map(run_one, jobs))  # re-raises a driver error of any mutation

    total = time.monotonic() - t0
    results = [r for r in f.results if not r[0].startswith("base")]
    times = [r[2] for r in results]
    failed = [r for r in results if not r[1].ok]
    ran = sum(1 for r in results if r[1].ok and r[1].what == "ran")
    print("fuzz_inputs.py: %d mutations in %.1f s (%.2f s per run on average, %.2f s at most): %d ran, %d refused, %d failed"
          % (len(times), total, sum(times) / max(len(times), 1), max(times, default=0.0), ran,
             len(results) - ran - len(failed), len(failed)))
    for label, v, _, reproduce in failed:
        print("FAILED %s: %s\n    reproduce: %s" % (label, v.what, reproduce))
    if failed:
        print("fuzz_inputs.py: FAILED: %d of %d mutations" % (len(failed), len(results)))
        return 1
    print("fuzz_inputs.py: OK: %d mutations (seed %d), each ran sanely or was refused in one line" % (len(times), a.seed))
    return 0


if __name__ == "__main__":
    sys.exit(main())
