"""Seeded mutations of the text inputs of wetdem: the TOML case file and the particle CSV.

A mutation is data: choose_*(rng, text) draws a list of operations (plain dicts, printable as
JSON) and apply_ops(text, ops) applies them, so a failure reproduces from its seed or from the
printed operations alone (tests/fuzz/fuzz_inputs.py --only / --ops). Operations work on lines
and on the `key = value` / comma-separated fields of a line; every index is taken modulo the
current number of lines or fields, so an operation applies to any text.
"""
import re

# numbers that break naive code: overflow, underflow, sign, zero, non-finite, integer limits
SPECIAL_NUMBERS = [
    "1e308", "1.7976931348623157e308", "1e300", "1e30", "1e20", "1e-300", "5e-324", "2.2250738585072014e-308",
    "1e-20", "-1", "-1e300", "-1e-300", "0", "0.0", "-0.0", "nan", "inf", "-inf", "+inf", "-nan",
    "9223372036854775807", "-9223372036854775808", "9223372036854775808", "18446744073709551615",
    "18446744073709551616", "4294967296", "2147483648", "1e400", "-1e400", "0x7fffffffffffffff", "0b1", "1_000",
]
# values of the wrong kind for any key (TOML syntax where TOML is the target)
WRONG_TYPES_TOML = [
    '"text"', '""', "[1.0, 2.0]", "[]", "true", "false", "{ a = 1 }", "{}", "1979-05-27T07:32:00Z",
    "07:32:00", "[[1.0], [2.0]]", '["a", "b", "c"]', "[true, 1, 2]", "[1.0, 2.0, 3.0, 4.0]", "1.5", "7",
    '"' + "x" * 5000 + '"', '"/dev/zero"', '"/"', '"../../../../etc/passwd"', '"\\u0000"', "'literal'",
    '"drum"', '"box"', '"csv"', '"lattice"', '"linear"', '"constant_torque"', '"hertz_mindlin"',
]
WRONG_TYPES_CSV = ["abc", "true", "[1]", '"1.0"', "", " ", "1,5", "1;5", "0x10", "1e", "e5", "--1", "+-1", "1.2.3",
                   "\u00b5", "1e-5\t", "NaN", "Infinity"]
NAMES_CSV = ["id", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "radius", "film", "liquid", "ID", "r", ""]

KEY_LINE = re.compile(r"^(\s*)([A-Za-z_][A-Za-z0-9_.\-]*)(\s*=\s*)(.*?)(\s*(#.*)?)$")
NUMBER = re.compile(r"[-+]?(\d[\d_]*\.?\d*([eE][-+]?\d+)?|\.\d+([eE][-+]?\d+)?|nan|inf)")


def split_lines(text):
    return text.split("\n")


def join_lines(lines):
    return "\n".join(lines)


# ---- operations on one line ---------------------------------------------------------------

def toml_value_span(line):
    """(start, end) of the value of a `key = value` line, or None."""
    m = KEY_LINE.match(line)
    return (m.start(4), m.end(4)) if m else None


def csv_field_spans(line):
    spans, start = [], 0
    while True:
        comma = line.find(",", start)
        end = len(line) if comma < 0 else comma
        spans.append((start, end))
        if comma < 0:
            return spans
        start = comma + 1


def value_spans(line, fmt):
    """The replaceable value spans of a line: one for a TOML key line (numbers of an array each), CSV fields."""
    if fmt == "csv":
        return csv_field_spans(line)
    span = toml_value_span(line)
    if span is None:
        return []
    value = line[span[0]:span[1]]
    if value.startswith("["):
        inner = [(span[0] + m.start(), span[0] + m.end()) for m in NUMBER.finditer(value)]
        return [span] + inner
    return [span]


def replace_span(line, span, new):
    return line[:span[0]] + new + line[span[1]:]


# ---- applying ------------------------------------------------------------------------------

def apply_op(text, op, fmt):
    """One operation on `text` (fmt "toml" or "csv"); returns the new text."""
    kind = op["op"]
    if kind in ("insert_bytes", "replace_bytes"):
        data = bytes(op["bytes"]).decode("latin-1")
        at = op["at"] % (len(text) + 1)
        n = len(data) if kind == "replace_bytes" else 0
        return text[:at] + data + text[at + n:]
    if kind == "truncate_file":
        return text[:op["at"] % (len(text) + 1)]
    lines = split_lines(text)
    if not lines:
        return text
    i = op.get("line", 0) % len(lines)
    if kind == "delete_line":
        del lines[i]
    elif kind == "duplicate_line":
        lines.insert(i, lines[i])
    elif kind == "swap_lines":
        j = op["other"] % len(lines)
        lines[i], lines[j] = lines[j], lines[i]
    elif kind == "insert_line":
        lines.insert(i, op["text"])
    elif kind == "keep_lines":  # the first n lines only (e.g. a CSV header without rows)
        lines = lines[:op["count"]]
    elif kind in ("set_value", "truncate_value", "swap_values", "copy_value", "wrap_value", "rename_key"):
        spans = value_spans(lines[i], fmt) if kind != "rename_key" else []
        if kind == "rename_key":
            m = KEY_LINE.match(lines[i]) if fmt == "toml" else None
            if m:
                lines[i] = lines[i][:m.start(2)] + op["name"] + lines[i][m.end(2):]
            else:
                spans = csv_field_spans(lines[i])
                lines[i] = replace_span(lines[i], spans[op.get("field", 0) % len(spans)], op["name"])
        elif spans:
            s = spans[op.get("field", 0) % len(spans)]
            old = lines[i][s[0]:s[1]]
            if kind == "set_value":
                lines[i] = replace_span(lines[i], s, op["value"])
            elif kind == "truncate_value":
                lines[i] = replace_span(lines[i], s, old[:op["keep"] % (len(old) + 1)])
            elif kind == "wrap_value":  # a value nested one level deeper: [v] or { x = v }
                lines[i] = replace_span(lines[i], s, op["left"] + old + op["right"])
            else:
                j = op["other"] % len(lines)
                other_spans = value_spans(lines[j], fmt)
                if other_spans:
                    t = other_spans[op.get("other_field", 0) % len(other_spans)]
                    theirs = lines[j][t[0]:t[1]]
                    if kind == "swap_values" and j != i:
                        lines[j] = replace_span(lines[j], t, old)
                    lines[i] = replace_span(lines[i], s, theirs)
    else:
        raise ValueError("unknown operation %r" % kind)
    return join_lines(lines)


def apply_ops(text, ops, fmt):
    for op in ops:
        text = apply_op(text, op, fmt)
    return text


# ---- choosing ------------------------------------------------------------------------------

def interesting_lines(text, fmt):
    """Indices of the lines worth mutating: key lines of a TOML file, header and rows of a CSV."""
    lines = split_lines(text)
    if fmt == "toml":
        return [k for k, l in enumerate(lines) if KEY_LINE.match(l) or l.strip().startswith("[")]
    return [k for k, l in enumerate(lines) if l.strip() and not l.startswith("#")]


def number_variants(rng, old):
    """A special number, or the old one scaled / negated."""
    try:
        x = float(old)
    except ValueError:
        x = None
    if x is None or rng.random() < 0.6:
        return rng.choice(SPECIAL_NUMBERS)
    return repr(rng.choice([x * 1e6, x * 1e-6, -x, x * 1e100, x + 1.0, x * 10.0]))


def choose_op(rng, text, fmt):
    lines = split_lines(text)
    picks = interesting_lines(text, fmt) or [0]
    line = rng.choice(picks)
    other = rng.choice(picks)
    header = picks[0]
    r = rng.random()
    field = rng.randrange(16)
    if r < 0.07:
        return {"op": "delete_line", "line": line}
    if r < 0.13:
        return {"op": "duplicate_line", "line": line}
    if r < 0.19:
        return {"op": "swap_values", "line": line, "other": other, "field": field, "other_field": rng.randrange(16)}
    if r < 0.23:
        return {"op": "copy_value", "line": line, "other": other, "field": field, "other_field": rng.randrange(16)}
    if r < 0.29:
        return {"op": "truncate_value", "line": line, "field": field, "keep": rng.randrange(12)}
    if r < 0.34:
        n = rng.randrange(1, 9)
        return {"op": "insert_bytes", "at": rng.randrange(len(text) + 1), "bytes": [rng.randrange(256) for _ in range(n)]}
    if r < 0.39:
        n = rng.randrange(1, 9)
        return {"op": "replace_bytes", "at": rng.randrange(len(text) + 1), "bytes": [rng.randrange(256) for _ in range(n)]}
    if r < 0.63:
        spans = value_spans(lines[line], fmt) or [(0, 0)]
        k = rng.randrange(len(spans))
        old = lines[line][spans[k][0]:spans[k][1]]
        return {"op": "set_value", "line": line, "field": k, "value": number_variants(rng, old)}
    if r < 0.77:
        value = rng.choice(WRONG_TYPES_TOML if fmt == "toml" else WRONG_TYPES_CSV)
        return {"op": "set_value", "line": line, "field": field, "value": value}
    if r < 0.81:
        left, right = rng.choice([("[", "]"), ("{ x = ", " }"), ("[[", "]]"), ('"', '"')])
        return {"op": "wrap_value", "line": line, "field": field, "left": left, "right": right}
    if r < 0.86:
        if fmt == "toml":
            name = rng.choice(["drum.rpm", "rpm", "drum", "particle", "a.b.c", "time.dt.x", "liquid.enabled.y",
                               "unknown_key", "radius", "model.model", "\"quoted\"", "k", "init.csv_file"])
            return {"op": "rename_key", "line": line, "name": name}
        return {"op": "rename_key", "line": header, "field": field, "name": rng.choice(NAMES_CSV)}
    if r < 0.90:
        if fmt == "toml":
            extra = rng.choice(["[drum.sub]", "[[drum]]", "[particle]", "[time]\ndt = 1e-6", "x = 1", "[]",
                                "scenario = \"box\"", "drum = 5", "[liquid.enabled]", "[a]\nb = [1, [2, [3]]]",
                                "gravity = [0, 0, 1e308]", "init.seed = -1", "[init]\nseed = 18446744073709551615"])
        else:
            extra = rng.choice(["#", "", ",,,,,,,,,,,,", "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,film,liquid", "1",
                                "999999,0,0,0,0,0,0,0,0,0,0.00125,0,0", "5,0,0,0,0,0,0,0,0,0,0.00125,0,0",
                                "7,0,0,-0.015,0,0,0,0,0,0,0.00125,0,0", "8,0,0,-0.015,0,0,0,0,0,0,1e-300,0,0",
                                "9,0,0,-0.015,0,0,0,0,0,0,0.02,0,0", "10,0.0001,0,-0.0169,0,0,0,0,0,0,0.001,1e-300,1e-300"])
        return {"op": "insert_line", "line": line, "text": extra}
    if r < 0.93:
        return {"op": "swap_lines", "line": line, "other": other}
    if r < 0.96:
        return {"op": "keep_lines", "count": rng.randrange(0, header + 3)}
    return {"op": "truncate_file", "at": rng.randrange(len(text) + 1)}


def choose_ops(rng, text, fmt):
    """One to three operations (mostly one: a single fault is easiest to read)."""
    count = rng.choice([1, 1, 1, 1, 2, 3])
    ops, current = [], text
    for _ in range(count):
        op = choose_op(rng, current, fmt)
        ops.append(op)
        current = apply_op(current, op, fmt)
    return ops
