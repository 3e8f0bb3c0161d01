#!/usr/bin/env bash
# Decomposition invariance of the real executable (issue #7): run a case on NP ranks and check
# that final.csv is byte for byte the final.csv of a reference run (usually the 1-rank run).
#
#   compare_runs.sh --mpiexec MPIEXEC --wetdem WETDEM --case CASE.toml --np N --out DIR
#                   [--ref REF_DIR] [--max-liquid-drift X] [--min-summary KEY=VALUE]...
#                   [-- extra wetdem arguments...]
#
# Without --ref the script only runs the case (the reference run itself, a ctest fixture).
# With --ref it compares DIR/final.csv with REF_DIR/final.csv exactly (no tolerance) and, on a
# difference, names the first differing line, the particle id and the differing columns; it
# also checks that the integer columns of series.csv (particles, contacts, bridges) agree row
# by row, which tests the intermediate states as well.
# With --max-liquid-drift X it checks |liquid_relative_drift| < X in DIR/summary.json; with
# --min-summary KEY=VALUE that DIR/summary.json's number KEY is at least VALUE (that the run did
# what the test is about, e.g. wall_bridges=1).
# Values are compared as text (awk would compare numeric-looking fields as numbers).
# Exit code: 0 on success, 1 on any difference or failed check, 2 on a usage error.
set -u

mpiexec="" wetdem="" case_file="" np="" out="" ref="" max_drift="" minima=()
while [ $# -gt 0 ]; do
    case "$1" in
        --mpiexec) mpiexec="$2"; shift 2 ;;
        --wetdem) wetdem="$2"; shift 2 ;;
        --case) case_file="$2"; shift 2 ;;
        --np) np="$2"; shift 2 ;;
        --out) out="$2"; shift 2 ;;
        --ref) ref="$2"; shift 2 ;;
        --max-liquid-drift) max_drift="$2"; shift 2 ;;
        --min-summary) minima+=("$2"); shift 2 ;;
        --) shift; break ;;
        *) echo "compare_runs.sh: unknown argument '$1'" >&2; exit 2 ;;
    esac
done
if [ -z "$mpiexec" ] || [ -z "$wetdem" ] || [ -z "$case_file" ] || [ -z "$np" ] || [ -z "$out" ]; then
    echo "compare_runs.sh: --mpiexec, --wetdem, --case, --np and --out are required" >&2
    exit 2
fi

fail() { echo "compare_runs.sh: FAILED: $*" >&2; exit 1; }

# 1. the run; a stale result must never be compared
rm -rf "$out"
cmd=("$mpiexec" -n "$np" --oversubscribe "$wetdem" "$case_file" --out "$out" "$@")
echo "compare_runs.sh: ${cmd[*]}"
start=$(date +%s.%N)
"${cmd[@]}"
rc=$?
end=$(date +%s.%N)
echo "compare_runs.sh: np=$np finished with exit code $rc in $(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }') s"
[ "$rc" -eq 0 ] || fail "wetdem on $np ranks exited with code $rc"
[ -s "$out/final.csv" ] || fail "no $out/final.csv"
[ -s "$out/summary.json" ] || fail "no $out/summary.json"

# 2. liquid conservation
if [ -n "$max_drift" ]; then
    drift=$(sed -n 's/.*"liquid_relative_drift"[[:space:]]*:[[:space:]]*\([^,}[:space:]]*\).*/\1/p' "$out/summary.json" | head -n 1)
    [ -n "$drift" ] || fail "no liquid_relative_drift in $out/summary.json"
    awk -v d="$drift" -v m="$max_drift" 'BEGIN { d += 0; if (d < 0) d = -d; exit !(d < m + 0) }' ||
        fail "np=$np: |liquid_relative_drift| = |$drift| is not below $max_drift ($out/summary.json)"
    echo "compare_runs.sh: np=$np: liquid_relative_drift = $drift (limit $max_drift)"
fi

for pair in ${minima[@]+"${minima[@]}"}; do
    key=${pair%%=*} least=${pair#*=}
    value=$(sed -n 's/.*"'"$key"'"[[:space:]]*:[[:space:]]*\([^,}[:space:]]*\).*/\1/p' "$out/summary.json" | head -n 1)
    [ -n "$value" ] || fail "no $key in $out/summary.json"
    awk -v v="$value" -v m="$least" 'BEGIN { exit !(v + 0 >= m + 0) }' ||
        fail "np=$np: $key = $value is below $least ($out/summary.json)"
    echo "compare_runs.sh: np=$np: $key = $value (at least $least)"
done

[ -n "$ref" ] || exit 0

# 3. final.csv byte for byte
[ -s "$ref/final.csv" ] || fail "no reference $ref/final.csv (did the reference run fail?)"
if ! cmp -s "$ref/final.csv" "$out/final.csv"; then
    echo "compare_runs.sh: $out/final.csv differs from $ref/final.csv" >&2
    cmp "$ref/final.csv" "$out/final.csv" >&2
    awk -F, -v np="$np" '
        NR == FNR { ref[FNR] = $0; n_ref = FNR; next }
        { n_out = FNR }
        !found && (ref[FNR] "") != ($0 "") {
            found = 1
            split(ref[FNR], r, ",")
            if (FNR == 1) { printf "first difference: the header (line 1)\n  ref: %s\n  np%s: %s\n", ref[1], np, $0; next }
            printf "first differing particle: line %d, id %s (np%s id %s)\n", FNR, r[1], np, $1
            for (k = 1; k <= NF || k in r; ++k)
                if ((r[k] "") != ($k "")) printf "  %-7s ref %-26s np%s %s\n", (k in head ? head[k] : "col" k), r[k], np, $k
            print "  ref line: " ref[FNR]
            print "  np" np " line: " $0
        }
        FNR == 1 { for (k = 1; k <= NF; ++k) head[k] = $k }
        END {
            if (n_ref != n_out) printf "line counts differ: ref %d, np%s %d\n", n_ref, np, n_out
        }' "$ref/final.csv" "$out/final.csv" >&2
    n_diff=$(awk 'NR == FNR { ref[FNR] = $0; next } (ref[FNR] "") != ($0 "") { ++n } END { print n + 0 }' "$ref/final.csv" "$out/final.csv")
    fail "np=$np: final.csv is not bit-identical to the reference ($n_diff differing lines)"
fi
echo "compare_runs.sh: np=$np: final.csv is bit-identical to $ref/final.csv ($(($(wc -l < "$out/final.csv") - 1)) particles)"

# 4. integer columns of series.csv, row by row
if [ -s "$ref/series.csv" ] && [ -s "$out/series.csv" ]; then
    awk -F, -v np="$np" '
        FNR == 1 { for (k = 1; k <= NF; ++k) col[FILENAME == ARGV[1], $k] = k; next }
        function pick(line, name, is_ref,   f, k) {
            k = col[is_ref, name]; if (!k) return "(none)"
            split(line, f, ","); return f[k]
        }
        NR == FNR { ref[FNR] = $0; n_ref = FNR; next }
        {
            n_out = FNR
            if (bad) next
            split("particles contacts bridges", names, " ")
            for (i = 1; i <= 3; ++i) {
                a = pick(ref[FNR], names[i], 1); b = pick($0, names[i], 0)
                if ((a "") != (b "")) {
                    printf "series.csv row %d (time %s): %s ref %s, np%s %s\n", FNR - 1, pick($0, "time", 0), names[i], a, np, b
                    bad = 1
                }
            }
        }
        END {
            if (n_ref != n_out) { printf "series.csv row counts differ: ref %d, np%s %d\n", n_ref, np, n_out; bad = 1 }
            exit bad
        }' "$ref/series.csv" "$out/series.csv" >&2 ||
        fail "np=$np: series.csv integer columns differ from the reference"
    echo "compare_runs.sh: np=$np: series.csv particles/contacts/bridges agree with the reference on every row"
fi
exit 0
