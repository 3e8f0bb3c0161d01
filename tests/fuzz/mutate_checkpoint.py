"""Seeded mutations of a wetdem checkpoint (HDF5), for tests/fuzz/fuzz_inputs.py.

As in mutate_text.py a mutation is a list of operations (plain dicts): choose_ops(rng, layout)
draws them from the layout of the base checkpoint, apply_ops(path, ops) applies them to a copy.
Two families:
  - raw bytes anywhere in the file (bit flips, overwritten or zeroed blocks, truncation, junk
    appended): mostly caught by HDF5 itself or by the per-dataset checksums;
  - h5py edits of datasets and attributes (NaN / inf / huge / negative / zero values, swapped or
    copied rows, resized, deleted or retyped datasets, attributes such as counts, step, dt, the
    case text and its --set lines). An edit takes "checksum": "fix" (the dataset's "checksum"
    attribute recomputed as io/hdf5_common.cpp's checksum_of does: the file is self-consistent
    and only wetdem's checks of the values can refuse it), "keep" (the old checksum stays) or
    "drop" (the attribute is removed).
"""
import numpy as np

import mutate_text

MASK64 = (1 << 64) - 1
VALUES = ["nan", "inf", "-inf", "1e308", "-1e308", "1e30", "-1", "-1e-300", "0", "5e-324", "1e-300", "huge_int",
          "neg_int", "max_uint"]


# ---- the checksum of io/hdf5_common.cpp --------------------------------------------------------

def mix64(z):
    """splitmix64 finaliser (core/keyed_random.hpp) on a uint64 array."""
    with np.errstate(over="ignore"):
        z = z + np.uint64(0x9E3779B97F4A7C15)
        z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
        z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
        return z ^ (z >> np.uint64(31))


def checksum_of(array):
    """Sum over elements k of mix64(bits_k ^ mix64(k)), bits = the element's bytes zero-extended to 64 bits."""
    a = np.ascontiguousarray(array)
    n, size = a.size, a.dtype.itemsize
    raw = np.zeros((n, 8), dtype=np.uint8)
    raw[:, :min(size, 8)] = a.reshape(n).view(np.uint8).reshape(n, size)[:, :8]
    bits = raw.view("<u8").reshape(n)
    with np.errstate(over="ignore"):
        return int(np.sum(mix64(bits ^ mix64(np.arange(n, dtype=np.uint64))), dtype=np.uint64)) & MASK64


# ---- layout of the base file --------------------------------------------------------------------

def layout_of(path):
    import h5py
    datasets = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda name, obj: datasets.__setitem__(name, [list(obj.shape), obj.dtype.str])
                     if isinstance(obj, h5py.Dataset) else None)
        attrs = sorted(f.attrs.keys())
        case_text = f.attrs["case_text"].decode("utf-8", "surrogateescape") if "case_text" in f.attrs else ""
    return {"datasets": datasets, "attrs": attrs, "case_text": case_text}


def verify_checksums(path):
    """Names of the datasets whose checksum this module's checksum_of does not reproduce."""
    import h5py
    bad = []
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and "checksum" in obj.attrs:
                if checksum_of(obj[()]) != int(obj.attrs["checksum"]):
                    bad.append(name)
        f.visititems(visit)
    return bad


# ---- applying -------------------------------------------------------------------------------------

def special_value(name, dtype):
    if dtype.kind == "f":
        return {"huge_int": 9.2e18, "neg_int": -9.2e18, "max_uint": 1.8e19}.get(name, None) or float(name)
    info = np.iinfo(dtype)
    table = {"nan": 0, "inf": info.max, "-inf": info.min, "1e308": info.max, "-1e308": info.min, "1e30": info.max,
             "-1": -1 if info.min < 0 else info.max, "-1e-300": info.min, "0": 0, "5e-324": 1, "1e-300": 1,
             "huge_int": info.max, "neg_int": info.min, "max_uint": info.max}
    return table[name]


def rewrite(f, name, data, checksum):
    """Replaces dataset `name` by `data`, keeping its attributes; the checksum as the op says."""
    old = f[name]
    attrs = {k: old.attrs[k] for k in old.attrs.keys()}
    del f[name]
    new = f.create_dataset(name, data=data)
    for k, v in attrs.items():
        if k != "checksum":
            new.attrs[k] = v
    if checksum == "fix":
        new.attrs.create("checksum", np.uint64(checksum_of(data)), dtype=np.uint64)
    elif checksum == "keep" and "checksum" in attrs:
        new.attrs.create("checksum", attrs["checksum"], dtype=np.uint64)


def set_attribute(obj, name, value, kind):
    if kind == "delete":
        if name in obj.attrs:
            del obj.attrs[name]
        return
    if name in obj.attrs:
        del obj.attrs[name]
    if kind == "int":
        obj.attrs.create(name, np.int64(value), dtype=np.int64)
    elif kind == "uint":
        obj.attrs.create(name, np.uint64(value), dtype=np.uint64)
    elif kind == "float":
        obj.attrs.create(name, np.float64(value), dtype=np.float64)
    elif kind == "str":  # fixed-length, as wetdem writes them
        obj.attrs.create(name, np.bytes_(value.encode("utf-8", "surrogateescape")))
    elif kind == "vlen_str":
        obj.attrs[name] = str(value)
    elif kind == "float_array":
        obj.attrs.create(name, np.array(value, dtype=np.float64))


def apply_raw(path, op):
    with open(path, "rb") as fh:
        data = bytearray(fh.read())
    n = len(data)
    frm, where = op.get("from", "fraction"), op.get("at", 0)
    at = int(where * n) % n if frm == "fraction" else (int(where) % n if frm == "start" else n - 1 - int(where) % n)
    kind = op["op"]
    if kind == "flip_bits":
        for k in range(op.get("count", 1)):
            data[(at + k * op.get("stride", 1)) % n] ^= op["mask"]
    elif kind == "overwrite":
        for k, b in enumerate(op["bytes"]):
            data[(at + k) % n] = b
    elif kind == "zero_block":
        data[at:at + op["length"]] = bytes(len(data[at:at + op["length"]]))
    elif kind == "truncate":
        del data[at:]
    elif kind == "append":
        data += bytes(op["bytes"])
    with open(path, "wb") as fh:
        fh.write(bytes(data))


def apply_h5(path, op):
    import h5py
    kind = op["op"]
    with h5py.File(path, "r+") as f:
        if kind == "set_attr":
            value = op["value"]
            if op.get("case_ops") is not None:  # the case text itself, mutated like a case file
                value = mutate_text.apply_ops(f.attrs["case_text"].decode("utf-8", "surrogateescape"), op["case_ops"], "toml")
            if op.get("object", "/") in f:
                set_attribute(f[op.get("object", "/")], op["name"], value, op["type"])
            return
        name = op["dataset"]
        if name not in f:
            return
        if kind == "delete":
            del f[name]
            return
        data = f[name][()]
        checksum = op.get("checksum", "fix")
        if kind == "set_elements":
            flat = data.reshape(-1)
            if flat.size:
                for k in range(op["count"]):
                    flat[(op["index"] + k * op.get("stride", 1)) % flat.size] = special_value(op["value"], data.dtype)
        elif kind == "scale":
            if data.dtype.kind == "f":
                data = data * op["factor"]
            else:
                with np.errstate(over="ignore"):
                    data = (data.astype(np.float64) * op["factor"]).astype(data.dtype)
        elif kind in ("swap_rows", "copy_row") and data.shape and data.shape[0] > 0:
            i, j = op["row"] % data.shape[0], op["other"] % data.shape[0]
            if kind == "swap_rows":
                data[[i, j]] = data[[j, i]]
            else:
                data[j] = data[i]
        elif kind == "resize" and data.shape:
            rows = max(0, data.shape[0] + op["delta"])
            if rows <= data.shape[0]:
                data = data[:rows]
            else:
                data = np.concatenate([data, np.repeat(data[-1:] if data.shape[0] else
                                                       np.zeros((1,) + data.shape[1:], data.dtype),
                                                       rows - data.shape[0], axis=0)])
        elif kind == "retype":
            data = data.astype(op["dtype"])
        elif kind == "reshape":
            data = data.reshape(-1)
        rewrite(f, name, data, checksum)


def drop_particle(path, op):
    """Removes particle row k from every particles/* dataset and lowers 'particles': a consistent file
    whose contacts may name a particle that is no longer there."""
    import h5py
    with h5py.File(path, "r+") as f:
        n = int(f.attrs["particles"])
        k = op["row"] % n
        names = []
        f["particles"].visititems(lambda nm, obj: names.append("particles/" + nm) if isinstance(obj, h5py.Dataset) else None)
        for name in names:
            data = f[name][()]
            if data.shape and data.shape[0] == n:
                rewrite(f, name, np.delete(data, k, axis=0), "fix")
        set_attribute(f, "particles", n - 1, "uint")


def apply_ops(path, ops):
    for op in ops:
        if op["op"] in ("flip_bits", "overwrite", "zero_block", "truncate", "append"):
            apply_raw(path, op)
        elif op["op"] == "drop_particle":
            drop_particle(path, op)
        else:
            apply_h5(path, op)


# ---- choosing -------------------------------------------------------------------------------------

ROOT_ATTRS = {
    "step": ["int", [-1, -4, 0, 1, 3, 10**12, 2**62, -(2**62), 9223372036854775807]],
    "time": ["float", [-1.0, 1e300, float("nan"), float("inf"), 0.0, 5e-6]],
    "dt": ["float", [0.0, -2.5e-6, float("nan"), float("inf"), 1e-300, 1.0, 2.5e-7, 5e-324]],
    "liquid_initial": ["float", [-1.0, 0.0, float("nan"), float("inf"), 1e300, 1e-30]],
    "wall_angle": ["float", [float("nan"), float("inf"), -1e300, 1e300, 100.0]],
    "particles": ["uint", [0, 1, 221, 223, 10**6, 2**63, 2**64 - 1]],
    "contacts": ["uint", [0, 1, 10**9, 2**64 - 1]],
    "walls": ["int", [-1, 0, 1, 2, 5, 7, 100, 2**40]],
    "ranks": ["int", [-1, 0, 1000000]],
    "format_version": ["int", [0, 2, 99, -1]],
    "creator": ["str", ["", "lammps", "wetdem\n"]],
    "kind": ["str", ["snapshot", "", "checkpointx"]],
    "case_dir": ["str", ["", "/nonexistent", "/proc", "relative/dir"]],
    "case_overrides": ["str", ["drum.rpm=fast\n", "time.dt=1\n", "\n\n\n", "init.source=csv\n", "nokey\n",
                               "=5\n", "drum.rpm=" + "9" * 400 + "\n", "time.end_time=nan\n", "liquid.enabled=false\n",
                               "parallel.audit_interval=0\n"]],
    "run_commits": ["str", ["", "\n" * 1000]],
    "wall_angular_velocity": ["float_array", [[float("nan"), 0.0, 0.0], [0.0], [1e300, 1e300, 1e300]]],
}


def choose_op(rng, layout):
    datasets = sorted(layout["datasets"])
    r = rng.random()
    checksum = rng.choice(["fix", "fix", "fix", "keep", "drop"])
    name = rng.choice(datasets)
    if r < 0.10:
        frm = rng.choice(["fraction", "fraction", "start", "end"])
        at = rng.random() if frm == "fraction" else rng.randrange(4096)
        return {"op": "flip_bits", "from": frm, "at": at, "mask": 1 << rng.randrange(8), "count": rng.choice([1, 1, 4, 64]),
                "stride": rng.choice([1, 7, 977])}
    if r < 0.16:
        return {"op": "overwrite", "from": "fraction", "at": rng.random(), "bytes": [rng.randrange(256) for _ in range(rng.randrange(1, 64))]}
    if r < 0.20:
        return {"op": "zero_block", "from": rng.choice(["fraction", "start"]), "at": rng.random() if rng.random() < 0.5 else rng.randrange(2048),
                "length": rng.choice([8, 64, 512, 4096])}
    if r < 0.24:
        return {"op": "truncate", "from": "fraction", "at": rng.random()}
    if r < 0.26:
        return {"op": "append", "bytes": [rng.randrange(256) for _ in range(rng.randrange(1, 5000))]}
    if r < 0.50:
        return {"op": "set_elements", "dataset": name, "index": rng.randrange(10**6), "count": rng.choice([1, 1, 3, 1000]),
                "stride": rng.choice([1, 3, 13]), "value": rng.choice(VALUES), "checksum": checksum}
    if r < 0.56:
        return {"op": "scale", "dataset": name, "factor": rng.choice([0.0, -1.0, 1e6, 1e-6, 1e300, 2.0]), "checksum": checksum}
    if r < 0.62:
        return {"op": rng.choice(["swap_rows", "copy_row"]), "dataset": name, "row": rng.randrange(10**6),
                "other": rng.randrange(10**6), "checksum": checksum}
    if r < 0.67:
        return {"op": "resize", "dataset": name, "delta": rng.choice([-1, 1, -1000000, 5]), "checksum": checksum}
    if r < 0.70:
        return {"op": "delete", "dataset": rng.choice(datasets + ["particles", "contacts", "observables",
                                                                 "particles/wall_history"])}
    if r < 0.73:
        return {"op": rng.choice(["retype", "retype", "reshape"]), "dataset": name,
                "dtype": rng.choice(["<f4", "<i4", "<i8", "<u8", "<f8", "|u1"]), "checksum": checksum}
    if r < 0.77:
        return {"op": "drop_particle", "row": rng.randrange(10**6)}
    if r < 0.87:
        attr = rng.choice(sorted(ROOT_ATTRS))
        kind, values = ROOT_ATTRS[attr]
        if rng.random() < 0.15:
            kind = rng.choice(["delete", "str", "float", "vlen_str"])
            return {"op": "set_attr", "name": attr, "type": kind, "value": 1.5 if kind == "float" else "12"}
        return {"op": "set_attr", "name": attr, "type": kind, "value": rng.choice(values)}
    if r < 0.95:  # the case text, mutated as a case file is
        import random
        case_rng = random.Random(rng.random())
        text = layout.get("case_text", "")
        return {"op": "set_attr", "name": "case_text", "type": "str", "value": None,
                "case_ops": mutate_text.choose_ops(case_rng, text, "toml")}
    if r < 0.98:  # the samples count of the maps, or a units attribute
        return {"op": "set_attr", "object": "observables", "name": "samples", "type": rng.choice(["int", "delete", "float"]),
                "value": rng.choice([-1, 0, 10**15, 2**62])}
    return {"op": "set_attr", "object": name, "name": "checksum", "type": rng.choice(["delete", "str", "float"]), "value": "1"}


def choose_ops(rng, layout):
    count = rng.choice([1, 1, 1, 2])
    return [choose_op(rng, layout) for _ in range(count)]
