#!/usr/bin/env bash
# Fixture of the --restart error tests (issue #4): a short run that leaves a good checkpoint and a
# snapshot, then the bad files made from them in DIR:
#   good.h5       the run's final checkpoint
#   truncated.h5  its first half
#   version.h5    a copy whose format_version is 99
#   foreign.h5    an HDF5 file written by someone else (h5py)
#   notes.h5      a text file with an .h5 name
#   snapshot.h5   a wetdem snapshot (not a checkpoint)
#
#   restart_make_bad_files.sh --mpiexec MPIEXEC --wetdem WETDEM --case CASE.toml --out DIR
set -u

mpiexec="" wetdem="" case_file="" out=""
while [ $# -gt 0 ]; do
    case "$1" in
        --mpiexec) mpiexec="$2"; shift 2 ;;
        --wetdem) wetdem="$2"; shift 2 ;;
        --case) case_file="$2"; shift 2 ;;
        --out) out="$2"; shift 2 ;;
        *) echo "restart_make_bad_files.sh: unknown argument '$1'" >&2; exit 2 ;;
    esac
done
fail() { echo "restart_make_bad_files.sh: FAILED: $*" >&2; exit 1; }
[ -n "$mpiexec" ] && [ -n "$wetdem" ] && [ -n "$case_file" ] && [ -n "$out" ] || { echo "usage: see the header" >&2; exit 2; }

rm -rf "$out"
mkdir -p "$(dirname "$out")" || fail "cannot create the parent of $out"  # the log goes beside DIR
"$mpiexec" -n 2 --oversubscribe "$wetdem" "$case_file" --out "$out/run" --end-time 5e-5 >"$out.log" 2>&1 ||
    { cat "$out.log"; fail "the run failed"; }
good=$(ls "$out"/run/checkpoint_*.h5 | tail -n 1)
[ -s "$good" ] || fail "no checkpoint"
cp "$good" "$out/good.h5"
head -c $(($(stat -c %s "$good") / 2)) "$good" >"$out/truncated.h5"
cp "$good" "$out/version.h5"
cp "$out/run/snapshot_000000.h5" "$out/snapshot.h5"
printf 'id,x,y,z\n1,0,0,0\n' >"$out/notes.h5"
/usr/bin/python3 - "$out" <<'EOF' || fail "h5py could not write the foreign and version files"
import sys
import h5py
out = sys.argv[1]
with h5py.File(out + "/foreign.h5", "w") as f:
    f["x"] = [1.0, 2.0, 3.0]
    f.attrs["creator"] = "another code"
with h5py.File(out + "/version.h5", "r+") as f:
    f.attrs["format_version"] = 99
EOF
echo "restart_make_bad_files.sh: OK: bad files in $out"
exit 0
