# The paper's claims (PAPER.md "What the paper reports" and the numbers of its text) and their verdicts.
"""Each claim is a Row: number, figure, claim, measured text, verdict.

Verdicts (K = 2 combined standard errors, stats.K_SIGMA):
  compare   a claimed sign of a difference d +- se: reproduced if it has that sign beyond K se, not
            reproduced if the opposite sign beyond K se, else inconclusive.
  threshold value +- se against a stated limit: the same with d = value - limit.
  trend     the difference between the last and the first setting (compare), and not reproduced if
            any two neighbouring settings reverse the trend beyond K se.
  all       several parts: reproduced if all are, not reproduced if any is, else inconclusive.
  agreement a claimed equality of two runs, d +- se: reproduced if |d| <= K se (stats.agree), else not
            reproduced (the rows of "Mesh walls (issue #17)", which are not claims of the paper).
Runs missing from the campaign make the row "pending: needs ...".
"""
import math

import numpy as np

from . import stats
from .runs import BOND_KEYS, BOND_NOMINAL, MESH_DRUM, REFERENCE_WET, beta_cd_key, dry_key
from .maps import BridgeMeasures, MapMeasures

K = stats.K_SIGMA
RPMS = [5, 15, 25, 35, 45]
BETAS = [0.03, 0.058, 0.1, 0.3, 0.6]
PEAK_AT_VMAX = 0.9        # "a single peak at V_max": at least this fraction of bridges in the top bin
EVERY_CONTACT = 0.9       # "a bridge at every contact": bridges / touching pairs at least this
SMOOTH_TOP = 0.5          # "smooth": less than this fraction of bridges in the top bin
FOUR = (3.0, 5.0)         # "about four times fewer": the ratio within this range
HARDLY = 1.0              # deg: "hardly depends on beta": range over beta below this
SLIGHT = 3.0              # deg: "a slight fall": smaller than this
FOOT = 0.5                # a peak "at the foot": u >= FOOT (the lowest quarter of the surface)
NOMINAL_TOL = 0.005       # relative, for the set-up numbers (Fr, Bo, f_max)


class Row:
    def __init__(self, fig, claim, measured, verdict):
        self.fig, self.claim, self.measured, self.verdict = fig, claim, measured, verdict


class V:
    """A verdict: kind ('reproduced', 'not reproduced', 'inconclusive', 'pending') and a reason."""

    def __init__(self, kind, reason=""):
        self.kind, self.reason = kind, reason

    def text(self):
        if self.kind == "pending":
            return "pending: " + self.reason
        head = "**%s**" % self.kind
        return head + (": " + self.reason if self.reason else "")


def num(x, digits=3):
    if x is None or not np.isfinite(x):
        return "n/a"
    if x != 0 and (abs(x) < 1e-2 or abs(x) >= 1e4):
        return "%.*e" % (digits - 1, x)
    return "%.*g" % (digits, x) if abs(x) >= 1 or digits > 3 else "%.*f" % (digits, x)


def fx(x, nd):
    return "n/a" if x is None or not np.isfinite(x) else "%.*f" % (nd, x)


class Q:
    """A quantity with its uncertainty and the way to print it (scale, decimals or sig. digits, unit)."""

    def __init__(self, mean, se, scale=1.0, nd=None, unit=""):
        self.mean, self.se = mean * scale, se * scale
        self.nd, self.unit = nd, unit

    def f(self, x):
        return fx(x, self.nd) if self.nd is not None else num(x)

    def __str__(self):
        return "%s ± %s%s" % (self.f(self.mean), self.f(self.se), self.unit)


def compare(d, se, sign, q):
    """Claim: sign * d > 0."""
    if not np.isfinite(d):
        return V("inconclusive", "not measurable")
    if not np.isfinite(se):
        return V("inconclusive", "difference %s%s has no uncertainty" % (q.f(d), q.unit))
    if sign * d > K * se:
        return V("reproduced", "difference %s%s > 2 SE %s%s" % (q.f(sign * d), q.unit, q.f(K * se), q.unit)
                 if sign > 0 else "difference %s%s < −2 SE %s%s" % (q.f(d), q.unit, q.f(K * se), q.unit))
    if sign * d < -K * se:
        return V("not reproduced", "difference %s%s has the opposite sign beyond 2 SE %s%s"
                 % (q.f(d), q.unit, q.f(K * se), q.unit))
    return V("inconclusive", "|difference| %s%s < 2 SE %s%s" % (q.f(abs(d)), q.unit, q.f(K * se), q.unit))


def agreement(d, se, q):
    """Claim: d = 0 (two runs give the same value)."""
    if not np.isfinite(d):
        return V("inconclusive", "not measurable")
    if not np.isfinite(se):
        return V("inconclusive", "difference %s%s has no uncertainty" % (q.f(d), q.unit))
    if stats.agree(d, se):
        return V("reproduced", "|difference| %s%s ≤ 2 SE %s%s" % (q.f(abs(d)), q.unit, q.f(K * se), q.unit))
    return V("not reproduced", "|difference| %s%s > 2 SE %s%s" % (q.f(abs(d)), q.unit, q.f(K * se), q.unit))


def threshold(q, limit, side, what):
    """Claim: side * (q - limit) > 0; q a Q, limit in q's printed scale."""
    v = compare(q.mean - limit, q.se, side, q)
    rel = ">" if side > 0 else "<"
    v.reason = "%s %s, claim %s %s%s: %s from the limit" % (what, q, rel, q.f(limit), q.unit, v.reason)
    return v


def combine(parts):
    """parts: [(label, V)]."""
    kinds = [v.kind for _, v in parts]
    reason = "; ".join("%s: %s%s" % (lab, v.kind, (" (" + v.reason + ")") if v.reason else "") for lab, v in parts)
    if all(k == "reproduced" for k in kinds):
        return V("reproduced", reason)
    if any(k == "not reproduced" for k in kinds):
        return V("not reproduced", reason)
    return V("inconclusive", reason)


def trend(points, sign, q_of):
    """points: [(label, mean, se)] in order of the setting; q_of(mean, se) -> Q. Claim: sign * slope > 0."""
    points = [p for p in points if np.isfinite(p[1])]
    if len(points) < 2:
        return V("inconclusive", "fewer than two measurable settings")
    for (la, a, sa), (lb, b, sb) in zip(points[:-1], points[1:]):
        d, se = stats.difference(b, sb, a, sa)
        if np.isfinite(se) and sign * d < -K * se:
            q = q_of(d, se)
            return V("not reproduced", "reversal from %s to %s: %s%s beyond 2 SE %s%s"
                     % (la, lb, q.f(q.mean), q.unit, q.f(K * q.se), q.unit))
    (la, a, sa), (lb, b, sb) = points[0], points[-1]
    d, se = stats.difference(b, sb, a, sa)
    q = q_of(d, se)
    v = compare(q.mean, q.se, sign, q)
    v.reason = "%s − %s: %s" % (lb, la, v.reason)
    return v


def listing(points, q_of):
    return "; ".join("%s: %s" % (lab, q_of(m, s)) for lab, m, s in points)


class SameAngle:
    """A run's window angle against a reference run's: claim, run, reference, both Means (None when
    pending), the difference run - reference as a Q (degrees) and the verdict (agreement)."""

    def __init__(self, campaign, claim, key, reference):
        self.claim, self.key, self.reference = claim, key, reference
        self.angle = self.reference_angle = self.d = None
        missing = campaign.missing([key, reference])
        if missing:
            self.verdict = V("pending", "needs " + ", ".join(missing))
            return
        self.angle, self.reference_angle = campaign.get(key).window.angle, campaign.get(reference).window.angle
        d, se = stats.difference(self.angle.mean, self.angle.se, self.reference_angle.mean, self.reference_angle.se)
        self.d = Q(d, se, nd=2, unit="°")
        self.verdict = agreement(d, se, self.d)


class Claims:
    """Builds every row from a Campaign: the paper's claims (rows) and those of issue #17 (mesh)."""

    def __init__(self, campaign):
        self.c = campaign
        self._maps, self._bridges = {}, {}
        self.rows = []
        self.dry()
        self.wet_beta_cd()
        self.bond()
        self.numbers()
        self.mesh = [SameAngle(campaign, "The paper's dry drum at 25 RPM with its walls from an STL mesh gives the "
                                         "analytic drum's angle of repose", MESH_DRUM, dry_key(25))]

    # -- access ---------------------------------------------------------------------------------
    def maps(self, key):
        if key not in self._maps:
            self._maps[key] = MapMeasures(self.c.get(key).run.maps)
        return self._maps[key]

    def bridges(self, key):
        if key not in self._bridges:
            r = self.c.get(key)
            self._bridges[key] = BridgeMeasures(r.run.histogram(), r.window.start)
        return self._bridges[key]

    def add(self, fig, claim, needs, measure):
        """measure() -> (measured text, V); called only when every run of `needs` is present."""
        missing = self.c.missing(needs)
        if missing:
            self.rows.append(Row(fig, claim, "", V("pending", "needs " + ", ".join(missing))))
            return
        measured, verdict = measure()
        self.rows.append(Row(fig, claim, measured, verdict))

    def diameter(self):
        for r in self.c.present.values():
            if not r.peer and np.isfinite(r.run.particle_radius):
                return 2.0 * r.run.particle_radius
        return 2.5e-3

    # -- series numbers -------------------------------------------------------------------------
    def angle(self, key):
        m = self.c.get(key).window.angle
        return m.mean, m.se

    def map_points(self, keys, labels, attr):
        out = []
        for k, lab in zip(keys, labels):
            if k in self.c.present:
                v = getattr(self.maps(k), attr)
                out.append((lab, v.mean, v.se))
        return out

    # -- Figs. 2, 3 -----------------------------------------------------------------------------
    def dry(self):
        deg = lambda m, s: Q(m, s, nd=2, unit="°")  # noqa: E731
        keys = [dry_key(r) for r in RPMS]
        labels = ["%d RPM" % r for r in RPMS]
        ends = [dry_key(5), dry_key(45)]

        def points(attr=None):
            if attr is None:
                return [(lab,) + self.angle(k) for k, lab in zip(keys, labels) if k in self.c.present]
            return self.map_points(keys, labels, attr)

        def with_missing(text):
            miss = [lab for k, lab in zip(keys, labels) if k not in self.c.present]
            return text + ((" (pending: %s)" % ", ".join(miss)) if miss else "")

        self.add("2", "The dry angle of repose rises with RPM", ends,
                 lambda: (with_missing(listing(points(), deg)), trend(points(), +1, deg)))
        d = self.diameter()
        mm = lambda m, s: Q(m, s, scale=1e3, nd=2, unit=" mm")  # noqa: E731

        def s_shape(key, side):
            c = self.maps(key).cubic
            return threshold(mm(abs(c.mean), c.se), d / 2 * 1e3, side, "|c3|"), mm(c.mean, c.se)

        def flat():
            v, q = s_shape(dry_key(5), -1)
            return "c3 at 5 RPM: %s" % q, v
        self.add("2, 3", "At 5 RPM the surface is flat", [dry_key(5)], flat)

        def s_both():
            parts, text = [], []
            for r in (25, 45):
                v, q = s_shape(dry_key(r), +1)
                parts.append(("%d RPM" % r, v))
                text.append("c3 at %d RPM: %s" % (r, q))
            return "; ".join(text), combine(parts)
        self.add("2, 3", "At 25 and 45 RPM the surface is S-shaped", [dry_key(25), dry_key(45)], s_both)

        def versus5(attr, q_of, what):
            def measure():
                base = getattr(self.maps(dry_key(5)), attr)
                parts, text = [], ["5 RPM: %s" % q_of(base.mean, base.se)]
                for r in (25, 45):
                    v = getattr(self.maps(dry_key(r)), attr)
                    text.append("%d RPM: %s" % (r, q_of(v.mean, v.se)))
                    dd, se = stats.difference(v.mean, v.se, base.mean, base.se)
                    q = q_of(dd, se)
                    parts.append(("%d − 5 RPM" % r, compare(q.mean, q.se, +1, q)))
                return "; ".join(text), combine(parts)
            return measure
        need3 = [dry_key(5), dry_key(25), dry_key(45)]
        self.add("3", "At 5 RPM the flowing layer is thin; at 25 and 45 RPM it is wider (thickness)", need3,
                 versus5("thickness", mm, "thickness"))
        ms = lambda m, s: Q(m, s, unit=" m/s")  # noqa: E731
        self.add("3", "At 5 RPM the flowing layer is slow; at 25 and 45 RPM faster (surface flow speed)", need3,
                 versus5("surface_speed", ms, "speed"))
        temp = lambda m, s: Q(m, s, unit=" m²/s²")  # noqa: E731
        self.add("3", "The granular temperature (flowing layer) rises with RPM", ends,
                 lambda: (with_missing(listing(points("temperature"), temp)), trend(points("temperature"), +1, temp)))
        unit = lambda m, s: Q(m, s, nd=2)  # noqa: E731

        def foot():
            parts, text = [], []
            for k, lab in zip(keys, labels):
                if k in self.c.present:
                    p = self.maps(k).temperature_peak
                    text.append("%s: u = %s" % (lab, unit(p.mean, p.se)))
                    if k in (dry_key(25), dry_key(45)):
                        parts.append((lab, threshold(unit(p.mean, p.se), FOOT, +1, "u")))
            return "; ".join(text), combine(parts)
        self.add("3", "The granular temperature peaks at the foot of the avalanche (judged at 25 and 45 RPM)",
                 [dry_key(25), dry_key(45)], foot)

    # -- Figs. 4, 5 -----------------------------------------------------------------------------
    def wet_beta_cd(self):
        frac = lambda m, s: Q(m, s, nd=3)  # noqa: E731
        small = [beta_cd_key(b, c) for b in (0.03, 0.058) for c in (0.5, 1.0)]

        def single_peak():
            parts, text = [], []
            for k in small:
                b = self.bridges(k).top
                lab = k.split("/")[1].replace("liquid.", "").replace("distribution_coefficient", "C_D")
                text.append("%s: %s" % (lab, frac(b.mean, b.se)))
                parts.append((lab, threshold(frac(b.mean, b.se), PEAK_AT_VMAX, +1, "top-bin fraction")))
            return "; ".join(text), combine(parts)
        self.add("5", "At β = 0.03 and 0.058 the bridge volumes sit in a single peak at V_max "
                      "(fraction of bridges in the top bin of V_b/V_max, C_D = 0.5 and 1)", small, single_peak)
        big = [beta_cd_key(0.6, 0.5), beta_cd_key(0.6, 1.0)]

        def every_contact():
            parts, text = [], []
            for k, cd in zip(big, ("0.5", "1")):
                b = self.c.get(k).bridges_per_contact
                text.append("C_D = %s: %s" % (cd, frac(b.mean, b.se)))
                parts.append(("C_D = " + cd, threshold(frac(b.mean, b.se), EVERY_CONTACT, +1, "bridges/contacts")))
            return "; ".join(text), combine(parts)
        self.add("5", "From β = 0.6 a bridge forms at every contact (bridges per touching pair, β = 0.6)", big,
                 every_contact)

        def skewed():
            parts, text = [], []
            for k, cd in zip(big, ("0.5", "1")):
                bm = self.bridges(k)
                text.append("C_D = %s: skewness %s, top-bin fraction %s" % (cd, frac(bm.skew.mean, bm.skew.se),
                                                                           frac(bm.top.mean, bm.top.se)))
                parts.append(("C_D = %s skewness" % cd, threshold(frac(bm.skew.mean, bm.skew.se), 0.0, +1, "skewness")))
                parts.append(("C_D = %s smooth" % cd, threshold(frac(bm.top.mean, bm.top.se), SMOOTH_TOP, -1,
                                                                 "top-bin fraction")))
            return "; ".join(text), combine(parts)
        self.add("5", "From β = 0.6 the bridge-volume density is smooth and right-skewed", big, skewed)

        def four():
            a = self.c.get(big[0]).bridges
            b = self.c.get(big[1]).bridges
            if not (b.mean > 0):
                return "bridges at C_D = 1: %s" % num(b.mean), V("inconclusive", "no bridges at C_D = 1")
            ratio = a.mean / b.mean
            se = ratio * math.sqrt((a.se / a.mean) ** 2 + (b.se / b.mean) ** 2) if a.mean > 0 else math.nan
            q = Q(ratio, se, nd=2)
            lo = threshold(q, FOUR[0], +1, "ratio")
            hi = threshold(q, FOUR[1], -1, "ratio")
            return ("bridges C_D = 0.5: %s; C_D = 1: %s; ratio %s" % (Q(a.mean, a.se, nd=0), Q(b.mean, b.se, nd=0), q),
                    combine([("≥ %g" % FOUR[0], lo), ("≤ %g" % FOUR[1], hi)]))
        self.add("5", "With C_D = 1 there are about four times fewer bridges than with C_D = 0.5 (β = 0.6; "
                      "'about four': 3 to 5)", big, four)

        def spread():
            a, b = self.bridges(big[0]).mean, self.bridges(big[1]).mean
            d, se = stats.difference(b.mean, b.se, a.mean, a.se)
            return ("mean V_b/V_max C_D = 0.5: %s; C_D = 1: %s" % (frac(a.mean, a.se), frac(b.mean, b.se)),
                    compare(d, se, +1, frac(d, se)))
        self.add("5", "(text) With C_D = 1 the density spreads to higher volumes (mean V_b/V_max, β = 0.6)", big, spread)
        deg = lambda m, s: Q(m, s, nd=2, unit="°")  # noqa: E731

        def beta_points(cd):
            return [("β = %g" % b,) + self.angle(beta_cd_key(b, cd)) for b in BETAS if beta_cd_key(b, cd) in self.c.present]

        def hardly():
            parts, text = [], []
            for cd in (0.0, 0.5):
                pts = beta_points(cd)
                text.append("C_D = %g: %s" % (cd, listing(pts, deg)))
                m = np.array([p[1] for p in pts])
                s = np.array([p[2] for p in pts])
                w = 1.0 / np.maximum(s, 1e-12) ** 2
                mean = float(np.sum(w * m) / np.sum(w))
                rng = float(m.max() - m.min())
                i, j = int(np.argmax(m)), int(np.argmin(m))
                se = math.hypot(s[i], s[j])
                if rng < HARDLY or np.all(np.abs(m - mean) <= K * s):
                    v = V("reproduced", "range %s° %s" % (fx(rng, 2), "< %g°" % HARDLY if rng < HARDLY
                                                          else "≥ %g° but every point within 2 SE of the weighted mean %s°"
                                                          % (HARDLY, fx(mean, 2))))
                elif rng - HARDLY > K * se:
                    v = V("not reproduced", "range %s° exceeds %g° by more than 2 SE %s°" % (fx(rng, 2), HARDLY, fx(K * se, 2)))
                else:
                    v = V("inconclusive", "range %s° − %g° < 2 SE %s°" % (fx(rng, 2), HARDLY, fx(K * se, 2)))
                parts.append(("C_D = %g" % cd, v))
            return "; ".join(text), combine(parts)
        need = [beta_cd_key(b, c) for c in (0.0, 0.5) for b in (0.03, 0.6)]
        self.add("4", "The angle hardly depends on β (C_D = 0 and 0.5; 'hardly': range over β < %g°, or all "
                      "points within 2 SE of their mean)" % HARDLY, need, hardly)

        def slight_fall():
            pts = beta_points(1.0)
            v = trend(pts, -1, deg)
            d = pts[-1][1] - pts[0][1]
            if v.kind == "reproduced" and abs(d) > SLIGHT:
                v = V("not reproduced", "fall %s° is more than slight (> %g°)" % (fx(abs(d), 2), SLIGHT))
            return listing(pts, deg), v
        self.add("4", "At C_D = 1 the angle falls slightly with β ('slightly': < %g° from β = 0.03 to 0.6)" % SLIGHT,
                 [beta_cd_key(0.03, 1.0), beta_cd_key(0.6, 1.0)], slight_fall)

    # -- Figs. 6, 7 -----------------------------------------------------------------------------
    def bond(self):
        labels = ["Bo = %g" % b for b in BOND_NOMINAL]
        ends = [BOND_KEYS[0], BOND_KEYS[-1]]

        def series_points():
            return [(lab,) + self.angle(k) for k, lab in zip(BOND_KEYS, labels) if k in self.c.present]

        def with_missing(text):
            miss = [lab for k, lab in zip(BOND_KEYS, labels) if k not in self.c.present]
            return text + ((" (pending: %s)" % ", ".join(miss)) if miss else "")

        def trend_row(fig, claim, attr, sign, q_of):
            def measure():
                pts = series_points() if attr is None else self.map_points(BOND_KEYS, labels, attr)
                return with_missing(listing(pts, q_of)), trend(pts, sign, q_of)
            self.add(fig, claim, ends, measure)
        deg = lambda m, s: Q(m, s, nd=2, unit="°")  # noqa: E731
        mm = lambda m, s: Q(m, s, scale=1e3, nd=2, unit=" mm")  # noqa: E731
        trend_row("6", "A larger Bo gives a higher angle of repose", None, +1, deg)
        trend_row("7", "A larger Bo gives a slower flowing layer (surface flow speed)", "surface_speed", -1,
                  lambda m, s: Q(m, s, unit=" m/s"))
        trend_row("7", "A larger Bo gives a thicker flowing layer", "thickness", +1, mm)
        trend_row("7", "A larger Bo gives a lower granular temperature (flowing layer)", "temperature", -1,
                  lambda m, s: Q(m, s, unit=" m²/s²"))
        trend_row("7", "A larger Bo gives a lower strain rate (flowing layer)", "strain", -1,
                  lambda m, s: Q(m, s, unit=" 1/s"))
        trend_row("7", "A larger Bo gives a more uniform strain rate (its coefficient of variation in the flowing "
                       "layer)", "strain_cv", -1, lambda m, s: Q(m, s, nd=3))
        trend_row("7", "(text) With larger Bo the strain-rate maximum moves deeper below the surface",
                  "strain_depth", +1, mm)

        def strain_foot():
            parts, text = [], []
            for k, lab in zip(BOND_KEYS, labels):
                if k in self.c.present:
                    p = self.maps(k).strain_peak
                    q = Q(p.mean, p.se, nd=2)
                    text.append("%s: u = %s" % (lab, q))
                    parts.append((lab, threshold(q, FOOT, +1, "u")))
            return "; ".join(text), combine(parts)
        self.add("7", "(text) The strain rate is highest at the base of the avalanche", [REFERENCE_WET], strain_foot)
        ratio = lambda m, s: Q(m, s, nd=3)  # noqa: E731

        def liquid(key, side, lab):
            def measure():
                v = self.maps(key).liquid_contrast
                return "%s: C = %s" % (lab, ratio(v.mean, v.se)), threshold(ratio(v.mean, v.se), 0.0, side, "C")
            return measure
        self.add("7", "At low Bo the liquid gathers in the core of the bed (C > 0 at Bo = 0.171)", [BOND_KEYS[0]],
                 liquid(BOND_KEYS[0], +1, labels[0]))
        self.add("7", "At high Bo the liquid is in the outer region of the bed (C < 0 at Bo = 1.367)", [BOND_KEYS[-1]],
                 liquid(BOND_KEYS[-1], -1, labels[-1]))
        trend_row("7", "Larger Bo moves the liquid from the core to the outer region (C falls with Bo)",
                  "liquid_contrast", -1, ratio)

    # -- numbers of the text --------------------------------------------------------------------
    def numbers(self):
        def nominal(keys, labels, field, quoted, what):
            """Each run's summary value against the paper's quoted one (a string): within NOMINAL_TOL
            relative, or within half a unit of the quoted value's last digit."""
            def measure():
                parts, text = [], []
                for k, lab, q in zip(keys, labels, quoted):
                    if k not in self.c.present:
                        continue
                    got, want = getattr(self.c.get(k).run, field), float(q)
                    half_unit = 0.5 * 10.0 ** -(len(q.split(".")[1]) if "." in q else 0)
                    ok = abs(got / want - 1.0) <= NOMINAL_TOL or abs(got - want) <= half_unit + 1e-12
                    text.append("%s: %s" % (lab, "%.4f" % got))
                    parts.append((lab, V("reproduced" if ok else "not reproduced", "%s %.4f vs %s" % (what, got, q))))
                return "; ".join(text), combine(parts)
            return measure
        fr_rpm = [5, 25, 45]
        self.add("2", "Fr = √(Ω²R/g) is 0.041 at 5 RPM, 0.21 at 25 RPM, 0.370 at 45 RPM (summary.json `froude`; "
                      "within 0.5 % or the quoted rounding)", [dry_key(r) for r in fr_rpm],
                 nominal([dry_key(r) for r in fr_rpm], ["%d RPM" % r for r in fr_rpm], "froude",
                         ["0.041", "0.21", "0.370"], "Fr"))
        self.add("6", "Bo = 3σcosθ/(2r²ρg) is 0.171, 0.342, 0.684, 1.367 (summary.json `bond`; within 0.5 %)",
                 BOND_KEYS, nominal(BOND_KEYS, ["Bo = %g" % b for b in BOND_NOMINAL], "bond",
                                    ["%g" % b for b in BOND_NOMINAL], "Bo"))

        def fcap():
            r = self.c.get(REFERENCE_WET).run
            got = r.fcap * 1e3
            mean_f = self.c.get(REFERENCE_WET).run.summary.get("mean_bridge_force_N")
            rel = abs(got / 0.1372 - 1.0)
            extra = ("; mean Willett force over the bridges at the end %s mN" % num(mean_f * 1e3, 4)
                     if isinstance(mean_f, (int, float)) else "")
            return ("f_max = 2π r σ cos θ = %s mN%s" % (num(got, 4), extra),
                    V("reproduced" if rel <= NOMINAL_TOL else "not reproduced", "%.2f %% from 0.1372 mN" % (100 * rel)))
        self.add("6", "The capillary force of the wet case is F_c = 0.1372 mN", [REFERENCE_WET], fcap)

        no_exp = "the experimental angles of Jarray et al. (2019) are not in the repository"

        def vs_experiment(keys, labels):
            def measure():
                return (listing([(lab,) + self.angle(k) for k, lab in zip(keys, labels) if k in self.c.present],
                                lambda m, s: Q(m, s, nd=2, unit="°")),
                        V("inconclusive", no_exp))
            return measure
        self.add("2", "At 5 RPM the simulated angle is about 5° above the experiment", [dry_key(5)],
                 vs_experiment([dry_key(5)], ["5 RPM"]))
        self.add("2", "At 45 RPM the simulated angle is about 5° below the experiment", [dry_key(45)],
                 vs_experiment([dry_key(45)], ["45 RPM"]))
        self.add("2", "The best agreement with the experiment is at 25 RPM", [dry_key(25)],
                 vs_experiment([dry_key(25)], ["25 RPM"]))
        self.add("6", "At large Bo the experimental angle is higher than the simulated one, by at most 6°",
                 [BOND_KEYS[-1]], vs_experiment(BOND_KEYS, ["Bo = %g" % b for b in BOND_NOMINAL]))
