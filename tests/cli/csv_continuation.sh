#!/usr/bin/env bash
# CSV continuation keeps every drop (issue #13): a wet run of STEPS steps on NP ranks writes
# final.csv; a second run started from that file (init.source = "csv") must begin with the total
# liquid the first one ended with (relative difference <= 1e-14), though most of it sat in bridges
# (the `liquid` column: film + bridge shares, read back as film), and conserve it over a few steps.
#
#   csv_continuation.sh --mpiexec MPIEXEC --wetdem WETDEM --case WET_CASE.toml --out DIR --np NP
#                       --steps STEPS --dt DT
# Exit code: 0 on success, 1 on a failure, 2 on a usage error.
set -u

mpiexec="" wetdem="" case_file="" out="" np="" steps="" dt=""
while [ $# -gt 0 ]; do
    case "$1" in
        --mpiexec) mpiexec="$2"; shift 2 ;;
        --wetdem) wetdem="$2"; shift 2 ;;
        --case) case_file="$2"; shift 2 ;;
        --out) out="$2"; shift 2 ;;
        --np) np="$2"; shift 2 ;;
        --steps) steps="$2"; shift 2 ;;
        --dt) dt="$2"; shift 2 ;;
        *) echo "csv_continuation.sh: unknown argument '$1'" >&2; exit 2 ;;
    esac
done
[ -n "$mpiexec" ] && [ -n "$wetdem" ] && [ -n "$case_file" ] && [ -n "$out" ] && [ -n "$np" ] && [ -n "$steps" ] &&
    [ -n "$dt" ] || { echo "csv_continuation.sh: see the header for the arguments" >&2; exit 2; }
fail() { echo "csv_continuation.sh: FAILED: $*" >&2; exit 1; }

rm -rf "$out"
mkdir -p "$out" || fail "cannot create $out"
end_time=$(awk -v n="$steps" -v dt="$dt" 'BEGIN { printf "%.17g", n * dt }')
short_end=$(awk -v dt="$dt" 'BEGIN { printf "%.17g", 20 * dt }')

# 1. the wet run that writes final.csv (its bridges hold most of the liquid at its end)
"$mpiexec" -n "$np" --oversubscribe "$wetdem" "$case_file" --out "$out/first" --end-time "$end_time" \
    >"$out/first.log" 2>&1 || { cat "$out/first.log"; fail "the first run on $np ranks failed"; }
head -n 1 "$out/first/final.csv" | grep -q ',film,liquid$' || fail "final.csv has no liquid column: $(head -n 1 "$out/first/final.csv")"

# 2. a run started from that final.csv, for 20 steps
"$mpiexec" -n "$np" --oversubscribe "$wetdem" "$case_file" --out "$out/continued" --end-time "$short_end" \
    --set init.csv_file="$out/first/final.csv" >"$out/continued.log" 2>&1 ||
    { cat "$out/continued.log"; fail "the continuation on $np ranks failed"; }

# 3. the same liquid at the seam, conserved afterwards
/usr/bin/python3 - "$out/first/summary.json" "$out/continued/summary.json" <<'PY' || fail "the liquid was not carried over"
import json, sys
first = json.load(open(sys.argv[1]))
cont = json.load(open(sys.argv[2]))
end, start = first["liquid_final"], cont["liquid_initial"]
in_bridges = first["bridge_volume"] / end
rel = abs(start - end) / end
print("csv_continuation.sh: first run ends with %.17g m^3 (%.1f %% in %d bridges), the continuation starts with "
      "%.17g m^3: relative difference %.3g; drift over its 20 steps %.3g"
      % (end, 100 * in_bridges, first["bridges"], start, rel, cont["liquid_relative_drift"]))
ok = True
if in_bridges < 0.1:
    print("csv_continuation.sh: only %.1f %% of the liquid was in bridges: the test would not see a loss" % (100 * in_bridges)); ok = False
if not rel <= 1e-14:
    print("csv_continuation.sh: the continuation does not start with the liquid the first run ended with"); ok = False
if not abs(cont["liquid_relative_drift"]) < 1e-12:
    print("csv_continuation.sh: the continuation does not conserve its liquid"); ok = False
if cont["bridges"] == 0:
    print("csv_continuation.sh: no bridge formed again in the continuation"); ok = False
sys.exit(0 if ok else 1)
PY
echo "csv_continuation.sh: OK: np=$np, $steps steps, then 20 steps from its final.csv"
exit 0
