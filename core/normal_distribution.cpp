#include "core/normal_distribution.hpp"

#include <cmath>
#include <limits>

namespace wetdem {
namespace {

constexpr double k_inv_sqrt_2pi = 0.39894228040143267794;  // 1 / sqrt(2 pi)
constexpr double k_inv_sqrt_2 = 0.70710678118654752440;    // 1 / sqrt(2)

/// Below this p the tail form of the starting approximation is used.
constexpr double k_tail_start = 0.02425;

/// Acklam's starting value of Phi^{-1}(p) for 0 < p <= 1/2 (relative error below 1.2e-9).
double starting_quantile(double p) noexcept
{
    if (p < k_tail_start) {
        constexpr double c[6] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
        constexpr double d[4] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
        const double q = std::sqrt(-2.0 * std::log(p));
        const double numerator = ((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5];
        const double denominator = (((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0;
        return numerator / denominator;
    }
    constexpr double a[6] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
    constexpr double b[5] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01,  -1.328068155288572e+01};
    const double q = p - 0.5, r = q * q;
    const double numerator = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q;
    const double denominator = ((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0;
    return numerator / denominator;
}

/// Phi(x) - p without cancellation: near the centre as erf(x / sqrt 2) / 2 - (p - 1/2) (p - 1/2
/// is exact for p >= 1/4), in the tail as erfc(-x / sqrt 2) / 2 - p (both terms small).
double cdf_residual(double x, double p) noexcept
{
    if (p >= 0.25) return 0.5 * std::erf(x * k_inv_sqrt_2) - (p - 0.5);
    return 0.5 * std::erfc(-x * k_inv_sqrt_2) - p;
}

/// Phi^{-1}(p) for 0 < p <= 1/2.
double lower_quantile(double p) noexcept
{
    double x = starting_quantile(p);
    for (int step = 0; step < 2; ++step) {
        const double density = normal_pdf(x);
        if (!(density > 0.0)) break;  // beyond x = -38 the density underflows; keep the estimate
        // Halley's step for f(x) = Phi(x) - p, with f' = phi and f'' = -x phi
        const double u = cdf_residual(x, p) / density;
        x -= u / (1.0 + 0.5 * x * u);
    }
    return x;
}

}  // namespace

double normal_pdf(double x) noexcept { return k_inv_sqrt_2pi * std::exp(-0.5 * x * x); }

double normal_cdf(double x) noexcept { return 0.5 * std::erfc(-x * k_inv_sqrt_2); }

double normal_mass(double lo, double hi) noexcept
{
    // an interval mostly above 0 is taken as its mirror image below 0, where Phi is small and exact
    if (lo > -hi) return 0.5 * (std::erfc(lo * k_inv_sqrt_2) - std::erfc(hi * k_inv_sqrt_2));
    return 0.5 * (std::erfc(-hi * k_inv_sqrt_2) - std::erfc(-lo * k_inv_sqrt_2));
}

double normal_quantile(double p) noexcept
{
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (!(p > 0.0)) return -inf;
    if (!(p < 1.0)) return inf;
    return p <= 0.5 ? lower_quantile(p) : -lower_quantile(1.0 - p);
}

}  // namespace wetdem
