# Standard error of a window mean from the integrated autocorrelation time, and the steady-state check.
"""Statistics of a time series x_0 .. x_{N-1} (equally spaced rows, NaN rows dropped beforehand).

Autocorrelation (biased estimator, mean removed):
    C(t) = (1/N) sum_{i=0}^{N-1-t} (x_i - xbar)(x_{i+t} - xbar),   rho(t) = C(t) / C(0).
Integrated autocorrelation time in rows, Sokal's automatic window (c = 5):
    tau(M) = 1/2 + sum_{t=1}^{M} rho(t);  M = the smallest M >= 1 with M >= c tau(M).
    If no M < N/2 qualifies the window is cut at N/2 and the estimate is flagged unreliable.
    tau is floored at 1/2 (a negative sum of an anti-correlated or tiny series says nothing more).
Standard error of the mean:
    SE = s sqrt(2 tau / N),  s^2 = C(0).
    For white noise tau = 1/2 and SE = s / sqrt(N); for AR(1) with coefficient rho,
    tau = (1 + rho) / (2 (1 - rho)).
Steady-state check of a window: its first and second halves, each with its own mean and SE:
    d = mean_2 - mean_1,  SE_d = sqrt(SE_1^2 + SE_2^2),  pass when |d| <= 2 SE_d.
Difference of two independent means: d = a - b, SE_d = sqrt(SE_a^2 + SE_b^2); "agree" when |d| <= 2 SE_d.
"""
import math

import numpy as np

SOKAL_C = 5.0
K_SIGMA = 2.0      # differences are judged against K_SIGMA combined standard errors


def autocorrelation(x):
    """rho(t) for t = 0 .. N-1 (biased estimator); all zeros but rho(0) = 1 for a constant series."""
    x = np.asarray(x, dtype=float)
    n = len(x)
    d = x - x.mean()
    size = 1 << (2 * n - 1).bit_length()
    f = np.fft.rfft(d, size)
    c = np.fft.irfft(f * np.conj(f), size)[:n] / n
    if c[0] <= 0.0:
        rho = np.zeros(n)
        rho[0] = 1.0
        return rho
    return c / c[0]


def tau_int(x, c=SOKAL_C):
    """(tau in rows, window M, reliable) by Sokal's automatic windowing."""
    n = len(x)
    if n < 4:
        return 0.5, 0, False
    rho = autocorrelation(x)
    cum = 0.5 + np.cumsum(rho[1:])           # cum[M-1] = tau(M)
    limit = n // 2
    for m in range(1, limit + 1):
        if m >= c * cum[m - 1]:
            return max(0.5, float(cum[m - 1])), m, True
    return max(0.5, float(cum[limit - 1])), limit, False


class Mean:
    """Mean of a series with its autocorrelation standard error: mean, se, tau (rows), n, std, reliable."""

    def __init__(self, x):
        x = np.asarray(x, dtype=float)
        x = x[np.isfinite(x)]
        self.n = len(x)
        if self.n == 0:
            self.mean = self.se = self.std = self.tau = math.nan
            self.reliable = False
            return
        self.mean = float(x.mean())
        self.std = float(x.std())
        self.tau, self.window, self.reliable = tau_int(x)
        self.se = self.std * math.sqrt(2.0 * self.tau / self.n) if self.n > 1 else math.nan


def difference(a, se_a, b, se_b):
    """(a - b, combined SE)."""
    return a - b, math.sqrt(se_a ** 2 + se_b ** 2)


def agree(d, se):
    """A difference d with combined SE se is compatible with zero: |d| <= K_SIGMA se (False if d is NaN)."""
    return bool(np.isfinite(d) and abs(d) <= K_SIGMA * se)


class SteadyState:
    """First half vs second half of a window: d = m2 - m1, se = combined SE, passed = |d| <= 2 se."""

    def __init__(self, x):
        x = np.asarray(x, dtype=float)
        x = x[np.isfinite(x)]
        h = len(x) // 2
        self.first, self.second = Mean(x[:h]), Mean(x[h:])
        self.d, self.se = difference(self.second.mean, self.second.se, self.first.mean, self.first.se)
        self.passed = agree(self.d, self.se)
