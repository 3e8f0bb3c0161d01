# Measures taken from a run's maps.h5 (surface shape, flowing layer, peaks, liquid) and bridge histogram.
"""Map and histogram measures (the definitions are repeated in REPORT.md, "Measures").

Surface frame: a line z = a + b x fitted to the averaged free surface /maps/surface_x, surface_z,
leaving out points within 2 bins of the drum wall. t = unit tangent pointing downhill (towards the
foot of the avalanche), n = unit normal pointing out of the bed, P0 = the foot of the perpendicular
from the drum centre onto the line, s = (p - P0).t, h = (p - P0).n. The profile spans s in
[s_c - L, s_c + L]; u = (s - s_c) / L runs from -1 (top) to +1 (foot).

Map-based uncertainties ("halves"): a measure taken along a normal line is taken on the lines at
s = s_c -/+ L/4 as well (upper and lower half of the surface), u = |m_upper - m_lower| / 2; a measure
over a region is taken over its bins with s < s_c and s >= s_c, u = |m_upper - m_lower| / 2. This
is the along-surface variation, not a statistical error (maps.h5 holds one 0.3-s average): rough.
"""
import math

import numpy as np

from . import stats

LAYER_FRACTION = 0.1      # the flowing layer ends where the flow speed falls below this x its surface value
SURFACE_DEPTH = 3         # bins below the surface in which the surface flow speed is taken (its maximum)
WALL_MARGIN = 2           # bins: surface points this close to the wall are left out of the fits
TOP_BINS = 10             # bins whose centroid locates a peak (its spread is the peak's uncertainty)


class Frame:
    """The surface frame of a maps dict (scripts/plot's Run.maps), or .ok = False with .why."""

    def __init__(self, m):
        self.ok, self.why = False, ""
        if not m or "surface_x" not in m or "x" not in m:
            self.why = "no maps.h5"
            return
        at = m["attrs"]
        self.bin = float(at.get("bin", m["x"][1] - m["x"][0]))
        self.radius = float(at.get("drum_radius", math.nan))
        sx, sz = np.asarray(m["surface_x"], float), np.asarray(m["surface_z"], float)
        keep = np.isfinite(sx) & np.isfinite(sz) & (np.hypot(sx, sz) < self.radius - WALL_MARGIN * self.bin)
        sx, sz = sx[keep], sz[keep]
        if len(sx) < 6:
            self.why = "fewer than 6 surface points in maps.h5"
            return
        b, a = np.polyfit(sx, sz, 1)
        t = np.array([1.0, b]) / math.hypot(1.0, b)
        if t[1] > 0:
            t = -t
        n = np.array([-t[1], t[0]])
        if n[1] < 0:
            n = -n
        q = np.array([0.0, a])
        self.t, self.n = t, n
        self.p0 = q - np.dot(q, t) * t
        s = (sx - self.p0[0]) * t[0] + (sz - self.p0[1]) * t[1]
        self.profile_s = s
        self.profile_h = (sx - self.p0[0]) * n[0] + (sz - self.p0[1]) * n[1]
        self.s_c = 0.5 * (s.max() + s.min())
        self.half = 0.5 * (s.max() - s.min())
        X, Z = np.meshgrid(m["x"], m["z"])
        self.S = (X - self.p0[0]) * t[0] + (Z - self.p0[1]) * t[1]
        self.H = (X - self.p0[0]) * n[0] + (Z - self.p0[1]) * n[1]
        self.R_wall = self.radius - np.hypot(X, Z)
        self.x0, self.z0 = float(m["x"][0]), float(m["z"][0])
        self.nx, self.nz = len(m["x"]), len(m["z"])
        self.ok = True

    def lookup(self, field, px, pz):
        """Nearest-bin values of a map at points (NaN outside the grid)."""
        ix = np.rint((px - self.x0) / self.bin).astype(int)
        iz = np.rint((pz - self.z0) / self.bin).astype(int)
        ok = (ix >= 0) & (ix < self.nx) & (iz >= 0) & (iz < self.nz)
        out = np.full(len(px), math.nan)
        out[ok] = field[iz[ok], ix[ok]]
        return out


def cubic(frame):
    """S-shape: h = c0 + c1 u + c2 u^2 + c3 u^3 fitted to the profile; (c3, SE of c3) in m.

    c3 is the deviation the cubic term makes at the profile's ends; its SE comes from the fit's
    covariance with the residual variance (the surface points are not independent: rough)."""
    u = (frame.profile_s - frame.s_c) / frame.half
    A = np.column_stack([np.ones_like(u), u, u ** 2, u ** 3])
    coef, res, rank, _ = np.linalg.lstsq(A, frame.profile_h, rcond=None)
    dof = len(u) - 4
    if dof <= 0 or rank < 4:
        return float(coef[3]), math.nan
    rss = float(np.sum((A @ coef - frame.profile_h) ** 2))
    cov = rss / dof * np.linalg.inv(A.T @ A)
    return float(coef[3]), math.sqrt(max(cov[3, 3], 0.0))


def _normal_line(frame, m, s_off):
    """(depth below the fitted line, flow speed, solid fraction, strain rate) along the normal at s_off."""
    d = np.arange(-2.0 * frame.bin, 2.0 * frame.radius, 0.25 * frame.bin)
    base = frame.p0 + s_off * frame.t
    px, pz = base[0] - d * frame.n[0], base[1] - d * frame.n[1]
    inside = np.hypot(px, pz) < frame.radius
    d, px, pz = d[inside], px[inside], pz[inside]
    get = lambda k: frame.lookup(m[k], px, pz) if k in m else np.full(len(d), math.nan)  # noqa: E731
    return d, get("flow_speed"), get("solid_fraction"), get("strain_rate")


def layer_on_line(frame, m, s_off):
    """(thickness, surface flow speed, depth of the strain-rate maximum below the surface) at s_off."""
    d, v, phi, gam = _normal_line(frame, m, s_off)
    sf = m.get("solid_fraction")
    bulk = float(np.nanpercentile(sf, 90)) if sf is not None and np.any(np.isfinite(sf)) else math.nan
    occupied = np.isfinite(v) & (np.nan_to_num(phi, nan=0.0) >= 0.5 * bulk) if np.isfinite(bulk) else np.isfinite(v)
    if not np.any(occupied):
        return math.nan, math.nan, math.nan
    k0 = int(np.argmax(occupied))
    d_s = d[k0]
    top = (d >= d_s) & (d <= d_s + SURFACE_DEPTH * frame.bin) & np.isfinite(v)
    v_s = float(np.max(v[top])) if np.any(top) else math.nan
    below = np.nonzero((d > d_s) & (np.nan_to_num(v, nan=0.0) < LAYER_FRACTION * v_s))[0]
    thick = float(d[below[0]] - d_s) if len(below) else math.nan
    seg = (d >= d_s) & np.isfinite(gam)
    if np.isfinite(thick):
        seg &= d <= d_s + 2.0 * thick
    g_depth = float(d[seg][np.argmax(gam[seg])] - d_s) if np.any(seg) else math.nan
    return thick, v_s, g_depth


class Value:
    """A map-based number with its rough uncertainty."""

    def __init__(self, value, err):
        self.mean, self.se = value, err


def halves(centre, upper, lower, floor=0.0):
    if not (np.isfinite(upper) and np.isfinite(lower)):
        return Value(centre, math.nan)
    return Value(centre, max(abs(upper - lower) / 2.0, floor))


def _weighted(values, weights):
    ok = np.isfinite(values) & np.isfinite(weights) & (weights > 0)
    if not np.any(ok):
        return math.nan, math.nan
    w, x = weights[ok], values[ok]
    mu = float(np.sum(w * x) / np.sum(w))
    sd = float(math.sqrt(np.sum(w * (x - mu) ** 2) / np.sum(w)))
    return mu, sd


def _smoothed(a):
    """3 x 3 box mean over the finite bins (NaN stays NaN)."""
    ok = np.isfinite(a)
    v = np.where(ok, a, 0.0)
    num = np.zeros_like(v)
    den = np.zeros_like(v)
    p, q = np.pad(v, 1), np.pad(ok.astype(float), 1)
    for i in range(3):
        for j in range(3):
            num += p[i:i + a.shape[0], j:j + a.shape[1]]
            den += q[i:i + a.shape[0], j:j + a.shape[1]]
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(ok, num / den, np.nan)


class MapMeasures:
    """Every map-based measure of one run (NaN when the map is missing)."""

    def __init__(self, m):
        self.frame = f = Frame(m)
        nan = Value(math.nan, math.nan)
        self.cubic = self.thickness = self.surface_speed = self.strain_depth = nan
        self.temperature = self.strain = self.strain_cv = self.liquid_contrast = nan
        self.temperature_peak = self.strain_peak = nan
        if not f.ok:
            return
        c3, se3 = cubic(f)
        self.cubic = Value(c3, se3)
        q = f.half / 4.0
        lines = [layer_on_line(f, m, f.s_c + off) for off in (0.0, -q, q)]
        res = 0.25 * f.bin
        self.thickness = halves(lines[0][0], lines[1][0], lines[2][0], res)
        self.surface_speed = halves(lines[0][1], lines[1][1], lines[2][1])
        self.strain_depth = halves(lines[0][2], lines[1][2], lines[2][2], res)
        count = m.get("particle_count", np.ones_like(f.S))
        v = m.get("flow_speed")
        if v is None or not np.any(np.isfinite(v)):
            return
        flowing = np.isfinite(v) & (v >= LAYER_FRACTION * float(np.nanpercentile(v, 95)))
        up, low = f.S < f.s_c, f.S >= f.s_c
        self.temperature = self._region(m, "granular_temperature", count, flowing, up, low, 0)
        self.strain = self._region(m, "strain_rate", count, flowing, up, low, 0)
        self.strain_cv = self._region(m, "strain_rate", count, flowing, up, low, 1)
        self.temperature_peak = self._peak(m.get("granular_temperature"))
        self.strain_peak = self._peak(m.get("strain_rate"))
        self.liquid_contrast = self._liquid(m, count, up, low)

    @staticmethod
    def _region(m, name, count, region, up, low, cv):
        if name not in m:
            return Value(math.nan, math.nan)

        def one(sel):
            mu, sd = _weighted(np.where(sel, m[name], np.nan), count)
            return sd / mu if cv and mu > 0 else mu
        return halves(one(region), one(region & up), one(region & low))

    def _peak(self, a):
        """Location u = (s - s_c)/L of the maximum of the 3x3-smoothed map; u of its top bins' centroid."""
        f = self.frame
        if a is None or not np.any(np.isfinite(a)):
            return Value(math.nan, math.nan)
        sm = _smoothed(np.asarray(a, float))
        flat = np.where(np.isfinite(sm), sm, -np.inf).ravel()
        order = np.argsort(-flat, kind="stable")[:TOP_BINS]
        u = (f.S.ravel() - f.s_c) / f.half
        centroid = float(np.sum(u[order] * flat[order]) / np.sum(flat[order])) if np.all(flat[order] > 0) else u[order].mean()
        return Value(float(u[order[0]]), max(abs(u[order[0]] - centroid), f.bin / f.half))

    def _liquid(self, m, count, up, low):
        """(L_core - L_outer) / L_mean over the bed, L = liquid per particle, e = distance to the bed's edge."""
        f = self.frame
        lpp = m.get("liquid_per_particle")
        if lpp is None:
            return Value(math.nan, math.nan)
        e = np.minimum(f.R_wall, np.clip(-f.H, 0.0, None))
        bed = np.isfinite(lpp) & np.isfinite(count) & (count > 0)

        def one(sel):
            sel = sel & bed
            if sel.sum() < 6:
                return math.nan
            lo, hi = np.percentile(e[sel], [100.0 / 3.0, 200.0 / 3.0])
            core, _ = _weighted(np.where(sel & (e >= hi), lpp, np.nan), count)
            outer, _ = _weighted(np.where(sel & (e <= lo), lpp, np.nan), count)
            mean, _ = _weighted(np.where(sel, lpp, np.nan), count)
            return (core - outer) / mean if mean > 0 else math.nan
        return halves(one(bed), one(up), one(low))


class BridgeMeasures:
    """From bridge_volume_histogram.csv rows in the window: per-row top-bin fraction, skewness and mean of
    V_b/V_max (bin centres as the volumes), each a window mean with its autocorrelation SE."""

    def __init__(self, hist, start):
        empty = stats.Mean([])
        self.top = self.skew = self.mean = empty
        if hist is None:
            return
        t, counts, edges = hist
        rows = counts[t >= start - 1e-9]
        c = 0.5 * (edges[1:] + edges[:-1])
        tot = rows.sum(axis=1)
        rows, tot = rows[tot > 0], tot[tot > 0]
        if not len(rows):
            return
        w = rows / tot[:, None]
        mu = w @ c
        var = (w * (c[None, :] - mu[:, None]) ** 2).sum(axis=1)
        third = (w * (c[None, :] - mu[:, None]) ** 3).sum(axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            skew = np.where(var > 0, third / var ** 1.5, np.nan)
        self.top = stats.Mean(w[:, -1])
        self.skew = stats.Mean(skew)
        self.mean = stats.Mean(mu)
