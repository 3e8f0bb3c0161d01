#!/usr/bin/env bash
# The cross-code angle of repose (issue #12, point 7): tools/wetdem_angle applied to a wetdem
# snapshot gives the angle_of_repose_deg that the run wrote to series.csv at the snapshot's time,
# to all printed digits, through both converter paths of validation/peers/frames.py:
#   1. snapshot (HDF5) -> frames.py h5 -> wetdem_angle
#   2. snapshot -> frames.py to-dump (a LAMMPS 'dump custom id x y z radius' text file)
#      -> frames.py dump -> wetdem_angle            (the path the LAMMPS/LIGGGHTS dumps take)
# The run: tests/cli/drum_tiny.toml (222 beads, one rank), settled 0.05 s, turned to 0.07 s, a
# snapshot every 0.01 s (every one of them is also a series.csv row time).
#   peer_angle.sh --mpiexec MPIEXEC --wetdem WETDEM --angle WETDEM_ANGLE --out DIR
set -u

mpiexec="" wetdem="" angle="" out=""
while [ $# -gt 0 ]; do
    case "$1" in
        --mpiexec) mpiexec="$2"; shift 2 ;;
        --wetdem) wetdem="$2"; shift 2 ;;
        --angle) angle="$2"; shift 2 ;;
        --out) out="$2"; shift 2 ;;
        *) echo "peer_angle.sh: unknown argument '$1'" >&2; exit 2 ;;
    esac
done
if [ -z "$mpiexec" ] || [ -z "$wetdem" ] || [ -z "$angle" ] || [ -z "$out" ]; then
    echo "peer_angle.sh: --mpiexec --wetdem --angle --out are required" >&2
    exit 2
fi
fail() { echo "peer_angle.sh: FAILED: $*" >&2; exit 1; }
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
frames="$here/../../validation/peers/frames.py"
py=/usr/bin/python3
R=0.018 W=0.0085   # drum_tiny.toml's drum

rm -rf "$out"
mkdir -p "$out" || fail "cannot create $out"
"$mpiexec" -n 1 "$wetdem" "$here/drum_tiny.toml" --out "$out/run" --end-time 0.07 \
    --set output.snapshot_interval=0.01 > "$out/run.log" 2>&1 || { cat "$out/run.log"; fail "wetdem run"; }

# series.csv: the angle_of_repose_deg column at each time
col=$(head -1 "$out/run/series.csv" | tr ',' '\n' | grep -nx angle_of_repose_deg | cut -d: -f1)
[ -n "$col" ] || fail "series.csv has no angle_of_repose_deg column"
expect() {  # time -> the series value printed for that time
    awk -F, -v c="$col" -v t="$1" 'NR > 1 && ($1 - t < 1e-12 && t - $1 < 1e-12) { print $c }' "$out/run/series.csv"
}

checked=0 valid=0
for snap in "$out"/run/snapshot_*.h5; do
    # 1. HDF5 path
    "$py" "$frames" h5 "$snap" -o "$out/frame.csv" || fail "frames.py h5 $snap"
    got=$("$angle" --drum-radius $R --drum-width $W "$out/frame.csv") || fail "wetdem_angle on $snap"
    line=$(echo "$got" | sed -n 2p)
    t=${line%%,*} a=${line#*,}
    want=$(expect "$t")
    [ -n "$want" ] || fail "no series.csv row at t = $t (snapshot $snap)"
    [ "$a" = "$want" ] || fail "$snap (t = $t): wetdem_angle gives $a, series.csv has $want"
    # 2. LAMMPS dump path (positions written with all digits)
    "$py" "$frames" to-dump "$snap" "$out/dump.txt" || fail "frames.py to-dump $snap"
    "$py" "$frames" dump --dt 2.5e-6 "$out/dump.txt" -o "$out/frame_dump.csv" || fail "frames.py dump"
    line2=$("$angle" --drum-radius $R --drum-width $W "$out/frame_dump.csv" | sed -n 2p) || fail "wetdem_angle on the dump"
    t2=${line2%%,*} a2=${line2#*,}
    awk -v a="$t" -v b="$t2" 'BEGIN { exit !(a - b < 1e-12 && b - a < 1e-12) }' || fail "dump time $t2, snapshot time $t"
    [ "$a2" = "$want" ] || fail "$snap as a LAMMPS dump (t = $t2): wetdem_angle gives $a2, series.csv has $want"
    echo "peer_angle.sh: t = $t  series $want  snapshot $a  dump $a2"
    checked=$((checked + 1))
    [ "$want" != nan ] && valid=$((valid + 1))
done
[ "$checked" -ge 8 ] || fail "expected 8 snapshots (0 to 0.07 s), found $checked"
[ "$valid" -ge 2 ] || fail "fewer than 2 snapshots with a surface (the test would prove little)"

# several frames in one stream give one row each, in order
"$py" "$frames" h5 "$out"/run/snapshot_*.h5 | "$angle" --drum-radius $R --drum-width $W - > "$out/all.csv" ||
    fail "frames.py h5 | wetdem_angle -"
[ "$(($(wc -l < "$out/all.csv") - 1))" -eq "$checked" ] || fail "the multi-frame stream gave $(wc -l < "$out/all.csv") lines"
echo "peer_angle.sh: OK ($checked snapshots, $valid with a surface)"
