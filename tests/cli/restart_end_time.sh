#!/usr/bin/env bash
# A plain --restart continues to the end time of the run it resumes (issue #13), wherever that
# end time came from: the case file's time.end_time, --set time.end_time=T or --end-time T.
# For each, a run of STEPS steps on NP ranks leaves a checkpoint half way; `--restart
# CHECKPOINT` on NP_RESTART ranks, with only safe overrides (--set output.progress_interval=...),
# must stop at step STEPS with the final.csv of the run that never stopped.
#
#   restart_end_time.sh --mpiexec MPIEXEC --wetdem WETDEM --case CASE.toml --out DIR --steps STEPS
#                       --dt DT --np NP --np-restart NP_RESTART
# Exit code: 0 on success, 1 on a failure, 2 on a usage error.
set -u

mpiexec="" wetdem="" case_file="" out="" steps="" dt="" np="" np2=""
while [ $# -gt 0 ]; do
    case "$1" in
        --mpiexec) mpiexec="$2"; shift 2 ;;
        --wetdem) wetdem="$2"; shift 2 ;;
        --case) case_file="$2"; shift 2 ;;
        --out) out="$2"; shift 2 ;;
        --steps) steps="$2"; shift 2 ;;
        --dt) dt="$2"; shift 2 ;;
        --np) np="$2"; shift 2 ;;
        --np-restart) np2="$2"; shift 2 ;;
        *) echo "restart_end_time.sh: unknown argument '$1'" >&2; exit 2 ;;
    esac
done
[ -n "$mpiexec" ] && [ -n "$wetdem" ] && [ -n "$case_file" ] && [ -n "$out" ] && [ -n "$steps" ] && [ -n "$dt" ] &&
    [ -n "$np" ] && [ -n "$np2" ] && [ $((steps % 2)) -eq 0 ] || { echo "restart_end_time.sh: see the header" >&2; exit 2; }
fail() { echo "restart_end_time.sh: FAILED: $*" >&2; exit 1; }

rm -rf "$out"
mkdir -p "$out" || fail "cannot create $out"
half=$((steps / 2))
end_time=$(awk -v n="$steps" -v dt="$dt" 'BEGIN { printf "%.17g", n * dt }')
checkpoint=$(printf "checkpoint_%010d.h5" "$half")
final_checkpoint=$(printf "checkpoint_%010d.h5" "$steps")
case_dir=$(cd "$(dirname "$case_file")" && pwd)

# the case file with its own end time (its relative CSV path made absolute)
sed -e "s|^end_time *=.*|end_time = $end_time|" \
    -e "s|^csv_file *= *\"\([^/\"][^\"]*\)\"|csv_file = \"$case_dir/\1\"|" "$case_file" >"$out/case.toml"
grep -q "^end_time = $end_time\$" "$out/case.toml" || fail "could not set time.end_time in a copy of $case_file"

run_mode() {  # name, then the arguments that give the end time
    local name="$1"
    shift
    local dir="$out/$name"
    "$mpiexec" -n "$np" --oversubscribe "$wetdem" "$@" --out "$dir/straight" --set output.checkpoint_interval="$half" \
        >"$dir.straight.log" 2>&1 || { cat "$dir.straight.log"; fail "$name: the run on $np ranks failed"; }
    [ -s "$dir/straight/$checkpoint" ] || fail "$name: no half-way checkpoint $checkpoint"
    "$mpiexec" -n "$np2" --oversubscribe "$wetdem" --restart "$dir/straight/$checkpoint" --out "$dir/resumed" \
        --set output.progress_interval=30 >"$dir.resumed.log" 2>&1 ||
        { cat "$dir.resumed.log"; fail "$name: the plain restart on $np2 ranks failed"; }
    [ -s "$dir/resumed/$final_checkpoint" ] ||
        fail "$name: the restart did not end at step $steps: $(ls "$dir/resumed" | grep checkpoint_ | tr '\n' ' ')"
    local later
    later=$(ls "$dir/resumed" | grep checkpoint_ | grep -v -e "$final_checkpoint" -e "$checkpoint")
    [ -z "$later" ] || fail "$name: the restart went past step $steps: $later"
    grep -q "\"steps\": $steps," "$dir/resumed/summary.json" || fail "$name: summary.json of the restart: $(grep '"steps"' "$dir/resumed/summary.json")"
    cmp -s "$dir/straight/final.csv" "$dir/resumed/final.csv" || fail "$name: final.csv of the restart differs"
    echo "restart_end_time.sh: $name: the plain restart ended at step $steps, final.csv identical"
}

mkdir -p "$out/case_file" "$out/set" "$out/end_time"
run_mode case_file "$out/case.toml"
run_mode set "$case_file" --set time.end_time="$end_time"
run_mode end_time "$case_file" --end-time "$end_time"
echo "restart_end_time.sh: OK: the case file's end time, --set time.end_time and --end-time all survive a plain --restart"
exit 0
