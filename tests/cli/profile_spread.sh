#!/usr/bin/env bash
# --profile on several ranks (issue #15): besides each phase's most time over the ranks it prints
# one line with the least and the most time a rank spent in the phases where an imbalance of the
# work shows (pairs, gather, walls, halo, liquid, rebuild), and one with the least and the most
# owned particles, listed pairs, touching pairs and bridged pairs apart a rank has at the end;
# least <= most each; on one rank neither line.
#   profile_spread.sh --mpiexec MPIEXEC --wetdem WETDEM --case CASE.toml --out DIR
set -euo pipefail
fail() { echo "profile_spread.sh: FAIL: $*" >&2; exit 1; }
declare -A arg=()
while (($# >= 2)); do
    [[ $1 =~ ^--(mpiexec|wetdem|case|out)$ ]] || { echo "profile_spread.sh: unknown argument $1" >&2; exit 2; }
    arg[${1#--}]=$2
    shift 2
done
(($# == 0 && ${#arg[@]} == 4)) || { echo "profile_spread.sh: see the header for the arguments" >&2; exit 2; }
mpiexec=${arg[mpiexec]} wetdem=${arg[wetdem]} case_file=${arg[case]} out=${arg[out]}
rm -rf "$out"; mkdir -p "$out"

"$mpiexec" -n 2 --oversubscribe "$wetdem" "$case_file" --out "$out/np2" --end-time 0.002 --profile >"$out/np2.log" 2>&1 ||
    { cat "$out/np2.log"; fail "the 2-rank run failed"; }
line=$(grep '^  least / most a rank spent (s): ' "$out/np2.log") || { cat "$out/np2.log"; fail "no spread line on 2 ranks"; }
[ "$(grep -c '^  least / most a rank spent' "$out/np2.log")" -eq 1 ] || fail "more than one spread line"
for phase in pairs gather walls halo liquid rebuild; do
    [[ $line =~ [:,]\ $phase\ ([0-9.]+)\ /\ ([0-9.]+) ]] || fail "no '$phase least / most' in: $line"
    awk -v a="${BASH_REMATCH[1]}" -v b="${BASH_REMATCH[2]}" 'BEGIN { exit !(a + 0 <= b + 0) }' ||
        fail "$phase: least ${BASH_REMATCH[1]} > most ${BASH_REMATCH[2]}"
done
work=$(grep '^  work at the end, least / most a rank has: ' "$out/np2.log") || fail "no work line on 2 ranks"
for count in "owned particles" "listed pairs" "touching pairs" "bridged pairs apart"; do
    [[ $work =~ $count\ ([0-9]+)\ /\ ([0-9]+) ]] || fail "no '$count least / most' in: $work"
    ((BASH_REMATCH[1] <= BASH_REMATCH[2])) || fail "$count: least ${BASH_REMATCH[1]} > most ${BASH_REMATCH[2]}"
done
[[ $work =~ owned\ particles\ ([0-9]+)\ /\ ([0-9]+) ]]
((BASH_REMATCH[1] > 0)) || fail "a rank without particles: $work"
"$mpiexec" -n 1 "$wetdem" "$case_file" --out "$out/np1" --end-time 0.002 --profile >"$out/np1.log" 2>&1 ||
    { cat "$out/np1.log"; fail "the 1-rank run failed"; }
grep -q '^profile (wall seconds' "$out/np1.log" || fail "no profile on 1 rank"
! grep -q 'least / most a rank' "$out/np1.log" || fail "a spread or work line on 1 rank"
echo "profile_spread.sh: OK ($line)"
