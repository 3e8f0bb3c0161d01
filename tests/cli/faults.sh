#!/usr/bin/env bash
# Faults of the real executable (issue #13 point 5). Each mode is one ctest entry:
#
#   faults.sh kill-rank --mpiexec M --wetdem W --case WET.toml --out DIR --dt DT [--np 2] [--np-restart 3]
#       kill -9 of one rank mid-run, while checkpoints are written every few steps: mpiexec must end
#       the run (within 60 s, non-zero), the newest checkpoint_*.h5 left behind must be complete,
#       and a plain --restart from it on NP_RESTART ranks must end with the same final.csv bytes
#       as a run that was never interrupted.
#   faults.sh full-disk --limit tmpfs|ulimit --file checkpoint|snapshot --mpiexec M --wetdem W
#                       --case WET.toml --out DIR --dt DT
#       a run writes checkpoint 50, then is restarted from it into the same directory on a disk that
#       has room for one more checkpoint / snapshot at most (a tmpfs of a computed size, needs root)
#       or under a file-size limit (ulimit -f, set for the ranks only: mpiexec's own shared memory
#       needs large files): one "wetdem: error:" line saying there is no room, a non-zero exit
#       within 60 s, no *.tmp left, and checkpoint 50 still loads and continues exactly.
# Exit code: 0 on success, 1 on a failure, 2 on a usage error.
set -u

mode="${1:-}"
shift || true
mpiexec="" wetdem="" case_file="" out="" dt="" np=2 np2=3 limit="" file=""
while [ $# -gt 0 ]; do
    case "$1" in
        --mpiexec) mpiexec="$2"; shift 2 ;;
        --wetdem) wetdem="$2"; shift 2 ;;
        --case) case_file="$2"; shift 2 ;;
        --out) out="$2"; shift 2 ;;
        --dt) dt="$2"; shift 2 ;;
        --np) np="$2"; shift 2 ;;
        --np-restart) np2="$2"; shift 2 ;;
        --limit) limit="$2"; shift 2 ;;
        --file) file="$2"; shift 2 ;;
        *) echo "faults.sh: unknown argument '$1'" >&2; exit 2 ;;
    esac
done
[ -n "$mpiexec" ] && [ -n "$wetdem" ] && [ -n "$case_file" ] && [ -n "$out" ] && [ -n "$dt" ] ||
    { echo "faults.sh: see the header for the arguments" >&2; exit 2; }
fail() { echo "faults.sh $mode: FAILED: $*" >&2; exit 1; }
time_of() { awk -v n="$1" -v dt="$dt" 'BEGIN { printf "%.17g", n * dt }'; }
checkpoint_of() { printf "checkpoint_%010d.h5" "$1"; }
# the step of the newest checkpoint_*.h5 in directory $1 (0 when there is none); only the newest two
# are kept, so a given step's file can be gone again before a poll sees it
newest_checkpoint_step() {
    local newest
    newest=$(cd "$1" 2>/dev/null && ls checkpoint_*.h5 2>/dev/null | sort | tail -n 1)
    [ -n "$newest" ] || { echo 0; return; }
    newest=${newest#checkpoint_}
    echo $((10#${newest%.h5}))
}
quiet=(--set output.snapshot_interval=0 --set time.output_interval="$(time_of 10)")

# run_bounded SECONDS LOG CMD...: runs CMD in the background; fails when it is still running
# after SECONDS (a hang), killing it and its children. Sets $rc.
run_bounded() {
    local seconds="$1" log="$2"
    shift 2
    "$@" >"$log" 2>&1 </dev/null &
    local pid=$! waited=0
    while kill -0 "$pid" 2>/dev/null && [ "$waited" -lt $((seconds * 10)) ]; do sleep 0.1; waited=$((waited + 1)); done
    if kill -0 "$pid" 2>/dev/null; then
        pkill -9 -P "$pid"; kill -9 "$pid"
        cat "$log"
        fail "still running after $seconds s: a hang"
    fi
    wait "$pid"
    rc=$?
}

# one "wetdem: error: ..." line containing $2 in log $1
expect_one_error() {
    local n
    n=$(grep -c '^wetdem: error' "$1")
    [ "$n" -eq 1 ] || { cat "$1"; fail "$n lines start with 'wetdem: error' (expected 1)"; }
    grep '^wetdem: error' "$1" | grep -q '^wetdem: error: ' || { cat "$1"; fail "not the 'wetdem: error: ' form"; }
    grep '^wetdem: error' "$1" | grep -qF -- "$2" || { cat "$1"; fail "the error line does not say '$2'"; }
    echo "faults.sh $mode: $(grep '^wetdem: error' "$1")"
}

# the run that is never interrupted: final.csv at END_STEPS on one rank
reference() {
    "$mpiexec" -n 1 "$wetdem" "$case_file" --out "$out/reference" --end-time "$(time_of "$1")" "${quiet[@]}" \
        >"$out/reference.log" 2>&1 || { cat "$out/reference.log"; fail "the reference run failed"; }
}

# --restart from checkpoint $1 on $2 ranks into $3 [extra args] must reproduce the reference's final.csv
restart_matches_reference() {
    run_bounded 120 "$out/restart.log" "$mpiexec" -n "$2" --oversubscribe "$wetdem" --restart "$1" --out "$3" "${@:4}"
    [ "$rc" -eq 0 ] || { cat "$out/restart.log"; fail "the restart from $1 on $2 ranks exited with $rc"; }
    cmp "$out/reference/final.csv" "$3/final.csv" || fail "final.csv after the restart from $1 differs from the uninterrupted run"
    echo "faults.sh $mode: the restart from $(basename "$1") on $2 ranks ends with the uninterrupted run's final.csv"
}

rm -rf "$out"
mkdir -p "$out" || fail "cannot create $out"

case "$mode" in
kill-rank)
    steps=400 every=5
    reference "$steps"
    # checkpoints every 5 steps: the kill lands while one is being written more often than not
    "$mpiexec" -n "$np" --oversubscribe "$wetdem" "$case_file" --out "$out/run" --end-time "$(time_of "$steps")" \
        --set output.checkpoint_interval="$every" "${quiet[@]}" >"$out/run.log" 2>&1 </dev/null &
    pid=$!
    for _ in $(seq 1 1200); do  # up to 120 s for the run to be under way
        [ "$(newest_checkpoint_step "$out/run")" -ge 100 ] && break
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.1
    done
    # then, for the hardest case, the moment a checkpoint is being written (a *.tmp is there);
    # a checkpoint can be written faster than this loop looks, so it stops looking once the run
    # is half done, and the kill lands mid-run all the same (200 steps, ~1 s, before the end)
    for _ in $(seq 1 2000); do
        compgen -G "$out/run/*.tmp" >/dev/null && break
        [ "$(newest_checkpoint_step "$out/run")" -ge $((steps / 2)) ] && break
        sleep 0.005
    done
    ranks=$(pgrep -P "$pid")
    [ "$(wc -w <<<"$ranks")" -eq "$np" ] || { cat "$out/run.log"; fail "expected $np rank processes under mpiexec, found: $ranks"; }
    victim=$(tr ' ' '\n' <<<"$ranks" | sort -n | tail -n 1)
    kill -9 "$victim"
    echo "faults.sh $mode: kill -9 of rank process $victim; in the directory: $(cd "$out/run" && ls checkpoint_* | tr '\n' ' ')"
    waited=0
    while kill -0 "$pid" 2>/dev/null && [ "$waited" -lt 600 ]; do sleep 0.1; waited=$((waited + 1)); done
    if kill -0 "$pid" 2>/dev/null; then
        pkill -9 -P "$pid"; kill -9 "$pid"
        fail "mpiexec did not end the run within 60 s of the kill"
    fi
    wait "$pid"
    rc=$?
    [ "$rc" -ne 0 ] || fail "the killed run exited with 0"
    newest=$(ls "$out"/run/checkpoint_*.h5 | sort | tail -n 1)
    [ "$(basename "$newest")" != "$(checkpoint_of "$steps")" ] || fail "the run ended before the kill"
    echo "faults.sh $mode: mpiexec ended the run with $rc after $((waited / 10)) s; newest checkpoint $(basename "$newest")$(ls "$out"/run/*.tmp >/dev/null 2>&1 && echo ", a half-written one beside it")"
    restart_matches_reference "$newest" "$np2" "$out/run"
    ;;
full-disk)
    case "$limit:$file" in tmpfs:checkpoint | tmpfs:snapshot | ulimit:checkpoint | ulimit:snapshot) ;;
        *) echo "faults.sh: --limit tmpfs|ulimit and --file checkpoint|snapshot are required" >&2; exit 2 ;;
    esac
    reference 100
    # the sizes of a checkpoint and a snapshot of this case, measured on the ordinary disk
    "$mpiexec" -n "$np" --oversubscribe "$wetdem" "$case_file" --out "$out/sizes" --end-time "$(time_of 50)" \
        --set output.snapshot_interval="$(time_of 50)" "${quiet[@]:2}" >"$out/sizes.log" 2>&1 ||
        { cat "$out/sizes.log"; fail "the run that measures file sizes failed"; }
    kib() { echo $((($(stat -c %s "$1") + 1023) / 1024)); }
    checkpoint_kib=$(kib "$out/sizes/$(checkpoint_of 50)")
    snapshot_kib=$(kib "$(ls "$out"/sizes/snapshot_*.h5 | tail -n 1)")
    series_kib=$(($(kib "$out/sizes/series.h5") + $(kib "$out/sizes/series.csv") + 64))
    disk="$out/disk"
    mkdir -p "$disk"
    if [ "$limit" = tmpfs ]; then
        # room for checkpoint 50 and the series, then for about half a checkpoint / 1.5 snapshots more
        if [ "$file" = checkpoint ]; then size=$((series_kib + checkpoint_kib * 3 / 2)); else size=$((series_kib + checkpoint_kib + snapshot_kib * 3 / 2)); fi
        mount -t tmpfs -o size="${size}k" tmpfs "$disk" || fail "cannot mount a tmpfs (needs root)"
        trap 'umount "$disk" 2>/dev/null' EXIT
        expected="no room on the disk"
        wrap=()
    else
        # a limit below the file written next, above everything else
        if [ "$file" = checkpoint ]; then size=$((checkpoint_kib / 2)); else size=$((snapshot_kib / 2)); fi
        [ "$size" -gt "$series_kib" ] || fail "the case's files are too small for a file-size limit test"
        expected="file-size limit (ulimit -f)"
        wrap=(bash -c 'ulimit -f "$0" && exec "$@"' "$size")
    fi
    echo "faults.sh $mode: checkpoint $checkpoint_kib KiB, snapshot $snapshot_kib KiB; $limit of $size KiB"
    # 1. checkpoint 50 on that disk (no limit yet for ulimit)
    "$mpiexec" -n "$np" --oversubscribe "$wetdem" "$case_file" --out "$disk/run" --end-time "$(time_of 50)" "${quiet[@]}" \
        >"$out/first.log" 2>&1 || { cat "$out/first.log"; fail "the run that writes checkpoint 50 failed"; }
    saved="$disk/run/$(checkpoint_of 50)"
    cp "$saved" "$out/saved.h5"
    # 2. the restart that runs out of room writing the next checkpoint or snapshot
    if [ "$file" = checkpoint ]; then next=(--set output.checkpoint_interval=50); else next=(--set output.snapshot_interval="$(time_of 25)"); fi
    run_bounded 60 "$out/full.log" "$mpiexec" -n "$np" --oversubscribe "${wrap[@]}" "$wetdem" --restart "$saved" \
        --out "$disk/run" --end-time "$(time_of 100)" "${next[@]}"
    [ "$rc" -ne 0 ] || { cat "$out/full.log"; fail "the run exited with 0 though its $file could not be written"; }
    expect_one_error "$out/full.log" "$expected"
    grep '^wetdem: error' "$out/full.log" | grep -q "$file '" || fail "the error is not about the $file"
    ls "$disk"/run/*.tmp >/dev/null 2>&1 && fail "a half-written file was left behind: $(ls "$disk"/run/*.tmp)"
    cmp -s "$saved" "$out/saved.h5" || fail "checkpoint 50 was changed"
    # 3. the previous checkpoint still loads, and continues exactly (on the ordinary disk)
    restart_matches_reference "$saved" "$np2" "$out/resumed" --end-time "$(time_of 100)"
    ;;
*)
    echo "faults.sh: the first argument is kill-rank or full-disk" >&2
    exit 2
    ;;
esac
echo "faults.sh $mode: OK"
exit 0
