#!/usr/bin/env bash
# A run stopped by a signal leaves a valid checkpoint from which the run finishes (issue #4):
# start mpiexec in the background on a long run, send SIGNAL (TERM by default) to mpiexec once the
# run is under way, and check that
#   1. the ranks stop with the message "stopped by SIG..." and a checkpoint_*.h5 (no .tmp left),
#   2. `wetdem --restart` from that checkpoint runs to a later end time and exits with 0.
#
#   restart_sigterm.sh --mpiexec MPIEXEC --wetdem WETDEM --case CASE.toml --out DIR --dt DT
#                      [--np NP] [--signal TERM|INT|USR1] [--after-steps N]
# On SIGTERM or SIGINT, Open MPI's mpiexec waits odls_base_sigkill_timeout seconds (1 by
# default), sends SIGTERM to the ranks, waits as long again and sends SIGKILL: the ranks have that
# long to finish their step and write the checkpoint. It is set to 3 s here so that a loaded test
# machine does not turn a slow checkpoint into a failure. SIGUSR1 is forwarded at once, no kill.
set -u

mpiexec="" wetdem="" case_file="" out="" dt="" np=2 sig=TERM after=200
while [ $# -gt 0 ]; do
    case "$1" in
        --mpiexec) mpiexec="$2"; shift 2 ;;
        --wetdem) wetdem="$2"; shift 2 ;;
        --case) case_file="$2"; shift 2 ;;
        --out) out="$2"; shift 2 ;;
        --dt) dt="$2"; shift 2 ;;
        --np) np="$2"; shift 2 ;;
        --signal) sig="$2"; shift 2 ;;
        --after-steps) after="$2"; shift 2 ;;
        *) echo "restart_sigterm.sh: unknown argument '$1'" >&2; exit 2 ;;
    esac
done
if [ -z "$mpiexec" ] || [ -z "$wetdem" ] || [ -z "$case_file" ] || [ -z "$out" ] || [ -z "$dt" ]; then
    echo "restart_sigterm.sh: --mpiexec --wetdem --case --out --dt are required" >&2
    exit 2
fi
fail() { echo "restart_sigterm.sh: FAILED: $*" >&2; exit 1; }
export OMPI_MCA_odls_base_sigkill_timeout=3

rm -rf "$out"
mkdir -p "$out" || fail "cannot create $out"

# 1. a long run in the background; the signal once its first output rows are written
"$mpiexec" -n "$np" --oversubscribe "$wetdem" "$case_file" --out "$out/run" --end-time 100 \
    --set time.output_interval=2.5e-4 --set output.snapshot_interval=0 >"$out/run.log" 2>&1 &
pid=$!
for _ in $(seq 1 600); do  # up to 60 s
    [ -f "$out/run/series.csv" ] && [ "$(wc -l <"$out/run/series.csv")" -ge 3 ] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
done
kill -0 "$pid" 2>/dev/null || { cat "$out/run.log"; fail "the run ended before the signal"; }
echo "restart_sigterm.sh: sending SIG$sig to mpiexec (pid $pid)"
kill -s "$sig" "$pid"
wait "$pid"
rc=$?
cat "$out/run.log"
echo "restart_sigterm.sh: the stopped run exited with code $rc"
grep -q "stopped by SIG$sig" "$out/run.log" || fail "no 'stopped by SIG$sig' message"
[ "$rc" -ne 0 ] || fail "a run stopped by a signal must not exit with 0"
checkpoint=$(ls "$out"/run/checkpoint_*.h5 2>/dev/null | tail -n 1)
[ -n "$checkpoint" ] || fail "no checkpoint in $out/run"
ls "$out"/run/*.tmp >/dev/null 2>&1 && fail "a temporary file was left behind"
[ "$(grep -c '^wetdem: error' "$out/run.log")" -eq 0 ] || fail "the stop printed an error"

# 2. the run finishes from the checkpoint
step=$(basename "$checkpoint" .h5 | sed 's/^checkpoint_0*//')
end_time=$(awk -v n="${step:-0}" -v k="$after" -v dt="$dt" 'BEGIN { printf "%.17g", (n + k) * dt }')
echo "restart_sigterm.sh: resuming from $checkpoint (step $step) to t = $end_time s"
"$mpiexec" -n "$np" --oversubscribe "$wetdem" --restart "$checkpoint" --out "$out/run" --end-time "$end_time" \
    >"$out/resume.log" 2>&1
rc=$?
cat "$out/resume.log"
[ "$rc" -eq 0 ] || fail "the restart exited with code $rc"
[ -s "$out/run/final.csv" ] || fail "the restart wrote no final.csv"
grep -q "^wetdem: $after steps" "$out/resume.log" || fail "the restart did not run $after steps"
echo "restart_sigterm.sh: OK: SIG$sig at step $step, checkpoint valid, the run finished"
exit 0
