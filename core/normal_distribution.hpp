#pragma once
// The standard normal law, for the truncated normal and log-normal radius distributions
// (core/radius_distribution.hpp). Dimensionless.
//
//   phi(x) = exp(-x^2 / 2) / sqrt(2 pi)                    density
//   Phi(x) = erfc(-x / sqrt 2) / 2                         cumulative distribution
//   P(lo < Z < hi) = Phi(hi) - Phi(lo), taken from the tail where both terms are small
//   Phi^{-1}(p)                                            quantile, full double precision
//
// The quantile starts from P. J. Acklam's rational approximation (relative error below 1.2e-9;
// two rational functions of p - 1/2 in the centre and of sqrt(-2 ln p) in the tails) and takes
// two Halley steps on Phi(x) - p (each one triples the number of correct digits). Only the lower
// half is computed: Phi^{-1}(p) = -Phi^{-1}(1 - p) for p > 1/2, where 1 - p is exact.
namespace wetdem {

/// phi(x), the standard normal density.
[[nodiscard]] double normal_pdf(double x) noexcept;

/// Phi(x), the standard normal cumulative distribution; accurate to the last digits in the lower tail.
[[nodiscard]] double normal_cdf(double x) noexcept;

/// P(lo < Z < hi) for a standard normal Z, lo <= hi (infinite ends allowed); accurate in both tails.
[[nodiscard]] double normal_mass(double lo, double hi) noexcept;

/// Phi^{-1}(p): -inf for p <= 0, +inf for p >= 1.
[[nodiscard]] double normal_quantile(double p) noexcept;

}  // namespace wetdem
