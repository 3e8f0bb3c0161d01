#!/usr/bin/python3
"""Convert particle frames to the wetdem frame format that tools/wetdem_angle reads.

  frames.py dump [--dt DT] FILE...   LAMMPS/LIGGGHTS text dumps ('dump custom ... id x y z radius',
                                     any column order, one or several frames per file); the frame
                                     time is TIMESTEP x DT (DT = 2.5e-6 s by default)
  frames.py h5 SNAPSHOT.h5...        wetdem snapshots (/particles/{id,position,radius}, root
                                     attribute 'time')
  frames.py to-dump [--dt DT] SNAPSHOT.h5 OUT.txt   write a snapshot as a LAMMPS dump (tests)

The frames go to standard output (or -o FILE), sorted by time, each as
    # time = <seconds, repr of the double: exact>
    id,x,y,z,radius
    <id>,<x>,<y>,<z>,<radius>          (numbers copied as read / repr of the double)
"""
import argparse
import sys


def dump_frames(path, dt):
    """Yields (step, time, rows) of every frame of a LAMMPS/LIGGGHTS text dump; rows are string tuples."""
    with open(path) as f:
        line = f.readline()
        while line:
            if not line.startswith("ITEM: TIMESTEP"):
                raise ValueError("%s: expected 'ITEM: TIMESTEP', got %r" % (path, line[:60]))
            step = int(f.readline())
            line = f.readline()
            n = None
            while line and not line.startswith("ITEM: ATOMS"):
                if line.startswith("ITEM: NUMBER OF ATOMS"):
                    n = int(f.readline())
                line = f.readline()
            if n is None or not line:
                raise ValueError("%s: frame at step %d has no atoms section" % (path, step))
            cols = line.split()[2:]
            try:
                idx = [cols.index(c) for c in ("id", "x", "y", "z", "radius")]
            except ValueError:
                raise ValueError("%s: the dump needs the columns id x y z radius, has %s" % (path, cols))
            rows = []
            for _ in range(n):
                cells = f.readline().split()
                if len(cells) != len(cols):
                    raise ValueError("%s: truncated frame at step %d" % (path, step))
                rows.append(tuple(cells[k] for k in idx))
            # step * dt, rounded to 12 digits so that 4000 x 2.5e-6 reads 0.01
            yield step, float("%.12g" % (step * dt)), rows
            line = f.readline()


def first_step(path):
    with open(path) as f:
        if not f.readline().startswith("ITEM: TIMESTEP"):
            raise ValueError("%s: not a LAMMPS/LIGGGHTS text dump" % path)
        return int(f.readline())


def snapshot(path):
    import h5py
    with h5py.File(path, "r") as h:
        time = float(h.attrs["time"])
        step = int(h.attrs["step"]) if "step" in h.attrs else None
        p = h["particles"]
        ids, x, r = p["id"][()], p["position"][()], p["radius"][()]
    rows = [(str(int(ids[k])), repr(float(x[k, 0])), repr(float(x[k, 1])), repr(float(x[k, 2])), repr(float(r[k])))
            for k in range(len(ids))]
    return step, time, rows


def write_frame(out, time, rows):
    out.write("# time = %r\nid,x,y,z,radius\n" % time)
    out.write("".join("%s,%s,%s,%s,%s\n" % row for row in rows))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("kind", choices=["dump", "h5", "to-dump"])
    ap.add_argument("files", nargs="+")
    ap.add_argument("--dt", type=float, default=2.5e-6, help="time step of the dumps, s (default 2.5e-6)")
    ap.add_argument("-o", "--output", default="-", help="output file (default: standard output)")
    a = ap.parse_args()
    try:
        if a.kind == "to-dump":
            if len(a.files) != 2:
                ap.error("to-dump takes SNAPSHOT.h5 OUT.txt")
            step, time, rows = snapshot(a.files[0])
            if step is None:
                step = int(round(time / a.dt))
            with open(a.files[1], "w") as f:
                f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\n" % (step, len(rows)))
                f.write("ITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\nITEM: ATOMS id x y z radius\n")
                f.write("".join("%s %s %s %s %s\n" % row for row in rows))
            return 0
        out = sys.stdout if a.output == "-" else open(a.output, "w")
        if a.kind == "dump":
            for path in sorted(a.files, key=first_step):
                for _, time, rows in dump_frames(path, a.dt):
                    write_frame(out, time, rows)
        else:
            frames = sorted((snapshot(p) for p in a.files), key=lambda s: s[1])
            for _, time, rows in frames:
                write_frame(out, time, rows)
        out.flush()
    except (OSError, ValueError, KeyError) as e:
        sys.stderr.write("frames.py: error: %s\n" % e)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
