#!/usr/bin/python3
"""scripts/bed_picture draws what the snapshot holds (issue #17 item 5, a few seconds).

Runs drivers/cases/drum_lifters.toml cut down to 300 beads and 1000 steps on 2 ranks, turning from
the start (snapshots at t = 0 and at the end), then scripts/bed_picture on the run directory (its
last snapshot) and on the first snapshot, and requires:
  - the particles it reports drawing = the snapshot's `particles` attribute = its /particles rows
    = 300, and the wall triangles = /walls/triangles rows = the `wall_triangles` attribute (9936:
    the drum's 9900 and 6 lifters of 6);
  - the triangles it reports cut by a plane y = Y off the mesh's grid = those whose corners lie
    on both sides of Y (counted here from /walls), and some at y = 0;
  - the PNG has the pixel size asked for (read from its IHDR chunk here), is not blank (many
    colours, dark wall lines), and the same command writes the same bytes again;
  - --field liquid draws the first snapshot (t = 0), and a run directory without
    snapshots, a bad --size and a snapshot lacking the field are refused with one
    `bed_picture: error:` line and exit 1; --help prints the usage.

  bed_picture.py --mpiexec MPIEXEC --wetdem WETDEM --out DIR
"""
import argparse
import os
import re
import shutil
import subprocess
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
SCRIPT = os.path.join(REPO, "scripts", "bed_picture")
CASE = os.path.join(REPO, "drivers", "cases", "drum_lifters.toml")
LINE = re.compile(r"^bed_picture: (?P<png>.+) \((?P<w>\d+) x (?P<h>\d+) px\): (?P<n>\d+) particles of (?P<snap>.+) "
                  r"at t = (?P<t>\S+) s, (?P<tri>\d+) wall triangles, (?P<cut>\d+) cut by y = (?P<y>\S+) m$")
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
    return cond


def run(cmd, expect_rc=0):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != expect_rc:
        sys.exit("bed_picture.py: FAILED: %s exited %d (expected %d):\n%s%s"
                 % (" ".join(cmd), r.returncode, expect_rc, r.stdout[-3000:], r.stderr[-3000:]))
    return r


def picture(args):
    """Run scripts/bed_picture; its one stdout line parsed."""
    out = run([SCRIPT] + args).stdout.strip().splitlines()
    m = LINE.match(out[-1]) if out else None
    if not m:
        sys.exit("bed_picture.py: FAILED: unexpected output of bed_picture %s: %r" % (" ".join(args), out))
    return m


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    check(head[:8] == b"\x89PNG\r\n\x1a\n" and head[12:16] == b"IHDR", "%s is not a PNG" % path)
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def straddling(snap, y0):
    """Triangles of /walls with corners strictly on both sides of y = y0."""
    with h5py.File(snap, "r") as h:
        y = h["walls/vertices"][()][:, 1][h["walls/triangles"][()]]
    return int(np.count_nonzero((y.min(axis=1) < y0) & (y.max(axis=1) > y0)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mpiexec", required=True)
    ap.add_argument("--wetdem", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    shutil.rmtree(a.out, ignore_errors=True)
    os.makedirs(a.out)
    run_dir = os.path.join(a.out, "run")
    r = run([a.mpiexec, "-n", "2", "--oversubscribe", a.wetdem, CASE, "--out", run_dir, "--end-time", "0.0025",
             "--set", "init.count=300", "--set", "drum.settle_time=0", "--set", "mesh.0.start_time=0",
             "--set", "output.snapshot_interval=0.0025"])
    first, last = (os.path.join(run_dir, "snapshot_%06d.h5" % k) for k in (0, 1))
    check(os.path.isfile(first) and os.path.isfile(last), "the run wrote no snapshots 0 and 1:\n" + r.stdout[-2000:])
    with h5py.File(last, "r") as h:
        attrs = {k: h.attrs[k] for k in ("particles", "wall_triangles", "time", "wall_angle")}
        rows = len(h["particles/radius"])
        triangles = len(h["walls/triangles"])
    check(attrs["wall_angle"] > 0, "the drum did not turn (wall_angle %g)" % attrs["wall_angle"])

    # 1. the last snapshot of the run directory, default field and cut, a requested size
    png = os.path.join(a.out, "last.png")
    m = picture([run_dir, "--out", png, "--size", "640x601"])
    check(os.path.samefile(m["snap"], last), "drew %s, not the last snapshot %s" % (m["snap"], last))
    check(int(m["n"]) == attrs["particles"] == rows == 300,
          "particles drawn %s, attribute %d, rows %d, expected 300" % (m["n"], attrs["particles"], rows))
    check(int(m["tri"]) == triangles == attrs["wall_triangles"] == 9936,
          "triangles %s, rows %d, attribute %d, expected 9936" % (m["tri"], triangles, attrs["wall_triangles"]))
    check(abs(float(m["t"]) - attrs["time"]) < 1e-12, "time %s, snapshot %g" % (m["t"], attrs["time"]))
    check(int(m["cut"]) > 0, "nothing cut at y = 0")
    check((int(m["w"]), int(m["h"])) == (640, 601), "reported size %s x %s, asked 640 x 601" % (m["w"], m["h"]))
    check(png_size(png) == (640, 601), "PNG is %d x %d, asked 640 x 601" % png_size(png))
    import matplotlib.image
    img = matplotlib.image.imread(png)[:, :, :3]
    colours = len(np.unique((img * 255).astype(np.uint8).reshape(-1, 3), axis=0))
    check(colours > 50, "only %d colours in %s: blank?" % (colours, png))
    check(np.count_nonzero(img.max(axis=2) < 0.2) > 1000, "no dark wall lines in %s" % png)
    again = os.path.join(a.out, "again.png")
    picture([run_dir, "--out", again, "--size", "640x601"])
    check(open(png, "rb").read() == open(again, "rb").read(), "the same command wrote different bytes")

    # 2. the first snapshot coloured by liquid, the walls cut off the mesh's grid (the shell's
    #    vertices lie at y = 0 and +-w/4): every triangle across the plane gives one segment
    y0 = 0.003
    m = picture([first, "--out", os.path.join(a.out, "first_liquid.png"), "--field", "liquid", "--cut-y", repr(y0),
                 "--size", "300x280"])
    check(int(m["n"]) == 300 and float(m["t"]) == 0.0, "first snapshot: %s particles at t = %s" % (m["n"], m["t"]))
    want = straddling(first, y0)
    check(int(m["cut"]) == want and want > 9936 // 10,
          "cut by y = %g: reported %s, %d triangles straddle it" % (y0, m["cut"], want))

    # 3. refusals
    empty = os.path.join(a.out, "empty")
    os.makedirs(empty)
    nofield = os.path.join(a.out, "no_liquid.h5")
    shutil.copy(first, nofield)
    with h5py.File(nofield, "a") as h:
        del h["particles/liquid"]
    for args in ([empty], [run_dir, "--size", "640"], [nofield, "--field", "liquid"]):
        r = run([SCRIPT] + args + ["--out", os.path.join(a.out, "refused.png")], expect_rc=1)
        lines = r.stderr.strip().splitlines()
        check(len(lines) == 1 and lines[0].startswith("bed_picture: error: "),
              "bed_picture %s: stderr %r" % (" ".join(args), r.stderr))
    check(not os.path.exists(os.path.join(a.out, "refused.png")), "a refused call wrote its PNG")
    check("usage: scripts/bed_picture" in run([SCRIPT, "--help"]).stdout, "--help prints no usage")

    if failures:
        for f in failures:
            print("bed_picture.py: FAILED: " + f, file=sys.stderr)
        return 1
    print("bed_picture.py: OK: 300 particles, 9936 triangles, PNG 640 x 601 px")
    return 0


if __name__ == "__main__":
    sys.exit(main())
