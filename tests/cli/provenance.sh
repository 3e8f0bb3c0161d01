#!/usr/bin/env bash
# Provenance (issue #12, point 4): `wetdem --version` names the version and the git commit the
# binary was built from (and a modified tree), and summary.json, snapshots and checkpoints record
# the same; a restarted run lists every binary that advanced it (run_commits).
#   provenance.sh --mpiexec MPIEXEC --wetdem WETDEM --case CASE.toml --source SRC_DIR --out DIR
set -euo pipefail
while (($#)); do
    case "$1" in
        --mpiexec) mpiexec=$2; shift 2 ;;
        --wetdem) wetdem=$2; shift 2 ;;
        --case) case_file=$2; shift 2 ;;
        --source) source_dir=$2; shift 2 ;;
        --out) out=$2; shift 2 ;;
        *) echo "provenance.sh: unknown argument $1" >&2; exit 2 ;;
    esac
done
fail() { echo "provenance.sh: FAIL: $*" >&2; exit 1; }
rm -rf "$out"; mkdir -p "$out"

# 1. --version: one line, exit 0, the commit of the source tree when it is a git checkout
line=$("$wetdem" --version) || fail "--version exited non-zero"
[[ $line =~ ^wetdem\ [0-9]+\.[0-9]+\.[0-9]+\ \(commit\ ([0-9a-f]{40}|unknown)(,\ modified\ tree)?\)$ ]] ||
    fail "unexpected --version line: '$line'"
commit=${BASH_REMATCH[1]}
label=$commit; [[ -n ${BASH_REMATCH[2]} ]] && label="$commit+modified"
# the commit must be the source tree's HEAD or one before it (validation/campaign commits results
# while a build stands; a commit that is not in the history at all is wrong)
if head=$(git -C "$source_dir" rev-parse HEAD 2>/dev/null); then
    git -C "$source_dir" merge-base --is-ancestor "$commit" "$head" 2>/dev/null ||
        fail "--version names commit $commit, which is not in the history of the source tree (HEAD $head)"
fi

# 2. a run of 200 steps with a checkpoint at step 100 and snapshots, then a restart from it
"$mpiexec" -n 2 --oversubscribe "$wetdem" "$case_file" --end-time 5e-4 --out "$out/run" \
    --set output.checkpoint_interval=100 --set time.output_interval=2.5e-4 >"$out/run.log" 2>&1 ||
    fail "the run failed: $(tail -3 "$out/run.log")"
grep -q "^wetdem 0" "$out/run.log" || fail "the run's log does not start with the build line"
"$mpiexec" -n 1 "$wetdem" --restart "$out/run/checkpoint_0000000100.h5" --end-time 5e-4 --out "$out/resumed" >"$out/resume.log" 2>&1 ||
    fail "the restart failed: $(tail -3 "$out/resume.log")"

/usr/bin/python3 - "$out" "$label" <<'PY'
import json, sys, h5py, numpy
out, label = sys.argv[1], sys.argv[2]
commit = label.split("+")[0]
def check(cond, what):
    if not cond:
        print("provenance.sh: FAIL: " + what, file=sys.stderr); sys.exit(1)
for d in ("run", "resumed"):
    s = json.load(open("%s/%s/summary.json" % (out, d)))
    check(s.get("git_commit") == commit, "%s/summary.json git_commit %r != %r" % (d, s.get("git_commit"), commit))
    check(s.get("git_tree_modified") == label.endswith("+modified"), "%s/summary.json git_tree_modified" % d)
    check(isinstance(s.get("wetdem_version"), str) and s["wetdem_version"].count(".") == 2, "%s: wetdem_version" % d)
    # the same binary made both parts: it is named once
    check(s.get("run_commits") == label, "%s/summary.json run_commits %r != %r" % (d, s.get("run_commits"), label))
for path in ("run/snapshot_000000.h5", "run/checkpoint_0000000100.h5", "resumed/checkpoint_0000000200.h5",
             "resumed/maps.h5"):
    with h5py.File("%s/%s" % (out, path), "r") as f:
        if path.endswith("maps.h5"):
            f = f["maps"]
        got = f.attrs.get("git_commit")
        got = got.decode() if isinstance(got, bytes) else got
        check(got == label, "%s: git_commit attribute %r != %r" % (path, got, label))
        check("wetdem_version" in f.attrs, "%s: no wetdem_version attribute" % path)
        if "checkpoint" in path:
            rc = f.attrs["run_commits"]
            rc = rc.decode() if isinstance(rc, bytes) else rc
            check(rc.split() == [label], "%s: run_commits %r" % (path, rc))
# a checkpoint that an older binary advanced: its commit comes first in the resumed run's list
with h5py.File("%s/run/checkpoint_0000000100.h5" % out, "r+") as f:
    f.attrs["run_commits"] = numpy.bytes_(b"1111111111111111111111111111111111111111")  # fixed length, as wetdem writes
print("ok")
PY
"$mpiexec" -n 1 "$wetdem" --restart "$out/run/checkpoint_0000000100.h5" --end-time 5e-4 --out "$out/mixed" >"$out/mixed.log" 2>&1 ||
    fail "the restart from the edited checkpoint failed: $(tail -3 "$out/mixed.log")"
got=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["run_commits"])' "$out/mixed/summary.json")
[[ $got == "1111111111111111111111111111111111111111 $label" ]] || fail "run_commits after a restart by another binary: '$got'"
echo "provenance.sh: OK ($line)"
