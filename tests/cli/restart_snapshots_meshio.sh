#!/usr/bin/env bash
# The snapshot series opens in a real XDMF reader, across a restart (issue #4): run a case on NP
# ranks with a snapshot every EVERY steps and a checkpoint at 2 EVERY, stop after 4 EVERY steps,
# resume from the checkpoint in the same directory on NP_RESTART ranks up to 6 EVERY steps, then
# read DIR/snapshots.xmf with meshio's XDMF time-series reader (/usr/bin/python3, python3-meshio)
# and check the number of frames, their times, the number of points and every particle id once.
#
#   restart_snapshots_meshio.sh --mpiexec MPIEXEC --wetdem WETDEM --case CASE.toml --out DIR
#                               --dt DT [--every EVERY] [--np NP] [--np-restart NP_RESTART]
set -u

mpiexec="" wetdem="" case_file="" out="" dt="" every=50 np=3 np2=2
while [ $# -gt 0 ]; do
    case "$1" in
        --mpiexec) mpiexec="$2"; shift 2 ;;
        --wetdem) wetdem="$2"; shift 2 ;;
        --case) case_file="$2"; shift 2 ;;
        --out) out="$2"; shift 2 ;;
        --dt) dt="$2"; shift 2 ;;
        --every) every="$2"; shift 2 ;;
        --np) np="$2"; shift 2 ;;
        --np-restart) np2="$2"; shift 2 ;;
        *) echo "restart_snapshots_meshio.sh: unknown argument '$1'" >&2; exit 2 ;;
    esac
done
if [ -z "$mpiexec" ] || [ -z "$wetdem" ] || [ -z "$case_file" ] || [ -z "$out" ] || [ -z "$dt" ]; then
    echo "restart_snapshots_meshio.sh: --mpiexec --wetdem --case --out --dt are required" >&2
    exit 2
fi
fail() { echo "restart_snapshots_meshio.sh: FAILED: $*" >&2; exit 1; }
/usr/bin/python3 -c "import meshio, h5py" 2>/dev/null || fail "/usr/bin/python3 lacks meshio or h5py (apt-get install python3-meshio python3-h5py; scripts/setup does)"

time_of() { awk -v n="$1" -v dt="$dt" 'BEGIN { printf "%.17g", n * dt }'; }
rm -rf "$out"
"$mpiexec" -n "$np" --oversubscribe "$wetdem" "$case_file" --out "$out" --end-time "$(time_of $((4 * every)))" \
    --set output.snapshot_interval="$(time_of "$every")" --set output.checkpoint_interval=$((2 * every)) >"$out.log" 2>&1 ||
    { cat "$out.log"; fail "the first run failed"; }
checkpoint=$(printf "%s/checkpoint_%010d.h5" "$out" $((2 * every)))
[ -s "$checkpoint" ] || fail "no checkpoint $checkpoint"
"$mpiexec" -n "$np2" --oversubscribe "$wetdem" --restart "$checkpoint" --out "$out" --end-time "$(time_of $((6 * every)))" \
    >>"$out.log" 2>&1 || { cat "$out.log"; fail "the restart failed"; }

/usr/bin/python3 - "$out/snapshots.xmf" "$every" "$dt" <<'EOF' || fail "the XDMF series does not read back as expected"
import sys
import numpy as np
import meshio

path, every, dt = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
with meshio.xdmf.TimeSeriesReader(path) as reader:
    points, cells = reader.read_points_cells()
    n = points.shape[0]
    print(f"meshio: {reader.num_steps} frames of {n} points, cells {[c.type for c in cells]}")
    assert points.shape == (n, 3) and n > 0, points.shape
    assert [c.type for c in cells] == ["vertex"], cells
    assert reader.num_steps == 7, f"{reader.num_steps} frames, expected 7 (0 .. 6 x {every} steps)"
    times = []
    for k in range(reader.num_steps):
        t, point_data, _ = reader.read_data(k)
        times.append(t)
        ids = point_data["id"]
        assert ids.shape == (n,), ids.shape
        assert np.all(np.diff(ids) > 0), "ids not strictly ascending (each particle once, in id order)"
        for name, width in [("velocity", 3), ("angular_velocity", 3), ("force", 3), ("radius", 1), ("film", 1), ("liquid", 1)]:
            shape = point_data[name].shape
            assert shape == ((n, width) if width > 1 else (n,)), (name, shape)
            assert np.all(np.isfinite(point_data[name])), name
    expected = [k * every * dt for k in range(7)]
    assert np.allclose(times, expected, rtol=1e-12, atol=0), (times, expected)
    print("meshio: times", times)

# the walls (issue #17 item 6): walls.xmf beside it, a triangle grid per frame that turns with the drum
import os
import h5py
walls = os.path.join(os.path.dirname(path), "walls.xmf")
with meshio.xdmf.TimeSeriesReader(walls) as reader:
    points, cells = reader.read_points_cells()
    assert [c.type for c in cells] == ["triangle"], cells
    assert reader.num_steps == 7, f"walls: {reader.num_steps} frames, expected 7"
    first = None
    moved = 0.0
    for k in range(reader.num_steps):
        t, point_data, cell_data = reader.read_data(k)
        assert abs(t - expected[k]) <= 1e-12 * max(expected[k], 1e-300), (t, expected[k])
        assert sorted(set(cell_data["wall"][0].tolist())) == [0, 1, 2], "shell and two end plates expected"
        xyz = point_data["position"]
        with h5py.File(os.path.join(os.path.dirname(path), f"snapshot_{k:06d}.h5"), "r") as h5:
            angle = float(h5.attrs["wall_angle"])
        if first is None:
            first, first_angle = xyz, angle
            assert np.allclose(xyz, points, rtol=0, atol=1e-15), "frame 0 geometry differs from its position attribute"
            continue
        a = angle - first_angle   # turned about +y since the first frame
        c, s = np.cos(a), np.sin(a)
        turned = np.column_stack([c * first[:, 0] + s * first[:, 2], first[:, 1], -s * first[:, 0] + c * first[:, 2]])
        assert np.allclose(xyz, turned, rtol=0, atol=1e-12), f"frame {k}: the walls are not turned by {a} rad"
        moved = max(moved, float(np.max(np.linalg.norm(xyz - first, axis=1))))
    assert moved > 1e-5, f"the walls moved by {moved} m only: the drum does not turn in this case"
    print(f"meshio: walls.xmf {reader.num_steps} frames of {len(points)} vertices, turned up to {moved:.3g} m")
EOF
echo "restart_snapshots_meshio.sh: OK: 7 frames over a restart ($np -> $np2 ranks) read back with meshio"
exit 0
