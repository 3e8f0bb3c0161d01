#!/usr/bin/env bash
# Exact restart of the real executable (issue #4): run a case for STEPS steps on NP ranks with a
# checkpoint half way, resume from that checkpoint on NP_RESTART ranks in another directory, and
# require that final.csv and the particle and contact data of the two final checkpoints are
# identical byte for byte (h5diff, no tolerance), as are maps.h5 and the summary's angle of repose
# when the case has them, and that the restarted series.h5 and snapshots continue from the checkpoint.
#
#   restart_exact.sh --mpiexec MPIEXEC --wetdem WETDEM --case CASE.toml --out DIR --steps STEPS
#                    --dt DT --np NP --np-restart NP_RESTART [--max-liquid-drift X] [-- extra wetdem args]
# Exit code: 0 on success, 1 on a difference or a failed run, 2 on a usage error.
set -u

mpiexec="" wetdem="" case_file="" out="" steps="" dt="" np="" np2="" max_drift=""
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
        --max-liquid-drift) max_drift="$2"; shift 2 ;;
        --) shift; break ;;
        *) echo "restart_exact.sh: unknown argument '$1'" >&2; exit 2 ;;
    esac
done
if [ -z "$mpiexec" ] || [ -z "$wetdem" ] || [ -z "$case_file" ] || [ -z "$out" ] || [ -z "$steps" ] ||
   [ -z "$dt" ] || [ -z "$np" ] || [ -z "$np2" ] || [ $((steps % 2)) -ne 0 ]; then
    echo "restart_exact.sh: --mpiexec --wetdem --case --out --steps (even) --dt --np --np-restart are required" >&2
    exit 2
fi
fail() { echo "restart_exact.sh: FAILED: $*" >&2; exit 1; }

half=$((steps / 2))
end_time=$(awk -v n="$steps" -v dt="$dt" 'BEGIN { printf "%.17g", n * dt }')
checkpoint=$(printf "checkpoint_%010d.h5" "$half")
final_checkpoint=$(printf "checkpoint_%010d.h5" "$steps")
rm -rf "$out"
mkdir -p "$out" || fail "cannot create $out"

# 1. the run that never stops (checkpoints at STEPS/2 and at the end)
"$mpiexec" -n "$np" --oversubscribe "$wetdem" "$case_file" --out "$out/straight" --end-time "$end_time" \
    --set output.checkpoint_interval="$half" "$@" >"$out/straight.log" 2>&1 || { cat "$out/straight.log"; fail "the straight run on $np ranks failed"; }
[ -s "$out/straight/$checkpoint" ] || fail "no half-way checkpoint $out/straight/$checkpoint"

# 2. the resumed run, elsewhere, on NP_RESTART ranks
"$mpiexec" -n "$np2" --oversubscribe "$wetdem" --restart "$out/straight/$checkpoint" --out "$out/resumed" \
    --end-time "$end_time" >"$out/resumed.log" 2>&1 || { cat "$out/resumed.log"; fail "the restart on $np2 ranks failed"; }
echo "restart_exact.sh: $(tail -n 1 "$out/resumed.log")"

# 3. identical results
cmp "$out/straight/final.csv" "$out/resumed/final.csv" || fail "final.csv of the restart ($np -> $np2 ranks) differs"
groups="/particles /contacts"
# mesh walls (issue #17): their contact histories too
h5ls "$out/straight/$final_checkpoint" 2>/dev/null | grep -q '^mesh_contacts ' && groups="$groups /mesh_contacts"
for group in $groups; do
    h5diff "$out/straight/$final_checkpoint" "$out/resumed/$final_checkpoint" "$group" "$group" >"$out/h5diff.log" 2>&1 ||
        { head -n 20 "$out/h5diff.log"; fail "the final checkpoints differ in $group"; }
done
# the observables (issue #5): the maps sampled before the checkpoint travel in it
if [ -f "$out/straight/maps.h5" ]; then
    [ -f "$out/resumed/maps.h5" ] || fail "the restart wrote no maps.h5"
    h5diff "$out/straight/maps.h5" "$out/resumed/maps.h5" >"$out/h5diff_maps.log" 2>&1 ||
        { head -n 20 "$out/h5diff_maps.log"; fail "maps.h5 of the restart differs"; }
    for key in angle_of_repose_deg angle_of_repose_std_deg angle_samples map_samples; do
        a=$(grep "\"$key\"" "$out/straight/summary.json")
        b=$(grep "\"$key\"" "$out/resumed/summary.json")
        [ -n "$a" ] && [ "$a" = "$b" ] || fail "summary.json $key differs after the restart: '$a' vs '$b'"
    done
    echo "restart_exact.sh: maps.h5 and the angle of repose are identical ($(grep '"map_samples"' "$out/resumed/summary.json" | tr -d ' ,'))"
fi
for attribute in step time liquid_initial wall_angle case_text; do
    a=$(h5dump -a "/$attribute" "$out/straight/$final_checkpoint" | grep -v HDF5)
    b=$(h5dump -a "/$attribute" "$out/resumed/$final_checkpoint" | grep -v HDF5)
    [ "$a" = "$b" ] || fail "attribute $attribute of the final checkpoints differs"
done
if [ -n "$max_drift" ]; then
    drift=$(sed -n 's/.*"liquid_relative_drift"[[:space:]]*:[[:space:]]*\([^,}[:space:]]*\).*/\1/p' "$out/resumed/summary.json" | head -n 1)
    awk -v d="$drift" -v m="$max_drift" 'BEGIN { d += 0; if (d < 0) d = -d; exit !(d < m + 0) }' ||
        fail "|liquid_relative_drift| = |$drift| of the restart is not below $max_drift"
    echo "restart_exact.sh: liquid_relative_drift after the restart: $drift"
fi
# the restart starts where the checkpoint stopped: no row or snapshot before it
first_time=$(sed -n 2p "$out/resumed/series.csv" | cut -d, -f1)
awk -v t="$first_time" -v h="$half" -v dt="$dt" 'BEGIN { exit !(t + 0 > h * dt * (1 + 1e-12)) }' ||
    fail "the restart's first series row (t = $first_time) is not after the checkpoint"
echo "restart_exact.sh: OK: $np -> $np2 ranks, $half + $half steps, final.csv and checkpoint data identical"
exit 0
