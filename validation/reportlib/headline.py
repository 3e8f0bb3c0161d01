# The README's "Validation" headline: the campaign's key numbers, written between two markers.
"""validation/report writes this block into README.md (between BEGIN and END) from the same run files
as REPORT.md, so the README's numbers never go stale; `validation/report --check` fails when they have.
"""
import textwrap

import numpy as np

from . import runs as R
from . import stats
from .claims import RPMS
from .document import f, pm

BEGIN = "<!-- validation headline: begin (written by validation/report; do not edit) -->"
END = "<!-- validation headline: end -->"
LIGGGHTS = R.peer_key("liggghts", 25)


def _angle(m):
    return pm(m, 2) + "°" if np.isfinite(m.mean) else "n/a"


def _signed(d, se):
    return "%+.2f ± %s°" % (d, f(se, 2))


def _verdict(d, se):
    return "agree" if stats.agree(d, se) else "differ"


def _pending(c, keys):
    return "pending (%s)" % ", ".join("`%s`" % k for k in c.missing(keys))


def dry_row(c):
    keys = [R.dry_key(r) for r in RPMS]
    done = [k for k in keys if c.get(k)]
    if not done:
        return None
    fr = [c.get(k).run.summary.get("froude") for k in done]
    rpm = " / ".join(k.split("=")[1] for k in done)
    frs = " / ".join("%.2g" % x if isinstance(x, (int, float)) else "?" for x in fr)
    value = " / ".join(_angle(c.get(k).window.angle) for k in done)
    if len(done) < len(keys):
        value += "; " + _pending(c, keys)
    return ["dry angle of repose at %s RPM (Fr = %s)" % (rpm, frs), value]


def wet_rows(c):
    w = c.get(R.REFERENCE_WET)
    if not w:
        return [["wet (β = 0.6, C_D = 0.5, Bo = 0.684) at 25 RPM", _pending(c, [R.REFERENCE_WET])]]
    bridges = w.bridges
    rows = [["wet (β = 0.6, C_D = 0.5, Bo = 0.684) at 25 RPM",
             "%s, %s ± %s bridges, liquid drift %.1e" % (_angle(w.window.angle), "{:,.0f}".format(bridges.mean)
                                                          .replace(",", " "), f(bridges.se, 0), w.drift)]]
    diff = c.angle_difference(R.REFERENCE_WET, R.dry_key(25))
    rows.append(["wet − dry at 25 RPM", _signed(*diff[2:]) if diff else _pending(c, [R.dry_key(25)])])
    return rows


def peer_rows(c):
    parts = []
    for rpm in (5, 25, 45):    # LAMMPS: one row, every RPM it ran
        keys = [R.dry_key(rpm), R.peer_key("lammps", rpm)]
        diff = c.angle_difference(*keys)
        parts.append("%d RPM: %s" % (rpm, "%s (%s)" % (_signed(*diff[2:]), _verdict(*diff[2:])) if diff else _pending(c, keys)))
    rows = [["wetdem − LAMMPS (rolling: epsd2 vs sds)", "; ".join(parts)]]
    for label, a_key, b_key in [
            ("wetdem − LIGGGHTS at 25 RPM (rolling: epsd2 vs cdt)", R.dry_key(25), LIGGGHTS),
            ("wetdem − LIGGGHTS at 25 RPM, both constant-torque rolling (like for like)", R.ROLLING_DRUM, LIGGGHTS),
            ("constant-torque − epsd2 rolling (wetdem), 25 RPM", R.ROLLING_DRUM, R.dry_key(25)),
            ("STL mesh drum − analytic drum (wetdem), 25 RPM", R.MESH_DRUM, R.dry_key(25))]:
        diff = c.angle_difference(a_key, b_key)
        rows.append([label, "%s (%s; %s vs %s)" % (_signed(*diff[2:]), _verdict(*diff[2:]), _angle(diff[0]),
                                                  _angle(diff[1])) if diff else _pending(c, [a_key, b_key])])
    return rows


def block(campaign, claims):
    """The Markdown between BEGIN and END (both markers included)."""
    c = campaign
    n_all = len(R.expected())
    steady = [r.window.steady.passed for r in c.present.values() if np.isfinite(r.window.steady.d)]
    kinds = [row.verdict.kind for row in claims.rows]
    intro = ("Headline numbers, %d of %d runs done (`validation/campaign --list` shows the rest); ± is the standard "
             "error from the autocorrelation time, the window the last %g s of each run; %d of %d runs passed "
             "their steady-state check. Claims of the paper: %s."
             % (len(c.present), n_all, R.WINDOW, sum(steady), len(steady),
                ", ".join("%s %d" % (k, kinds.count(k)) for k in ("reproduced", "not reproduced", "inconclusive",
                                                                   "pending"))))
    rows = [r for r in [dry_row(c)] if r] + wet_rows(c) + peer_rows(c)
    lines = [BEGIN] + textwrap.wrap(intro, 100, break_on_hyphens=False) + ["", "| quantity | value |", "|---|---|"]
    lines += ["| %s | %s |" % (q, v.replace("|", "\\|")) for q, v in rows]
    lines.append(END)
    return "\n".join(lines) + "\n"


class MarkerError(ValueError):
    """The file has no headline block to replace."""


def replace(text, new_block):
    """text with its headline block (markers and the line end after END) replaced by new_block;
    ValueError if the markers are missing."""
    begin, end = text.find(BEGIN), text.find(END)
    if begin < 0 or end < begin:
        raise MarkerError("no headline markers (%s ... %s)" % (BEGIN, END))
    rest = text[end + len(END):]
    return text[:begin] + new_block + (rest[1:] if rest.startswith("\n") else rest)
