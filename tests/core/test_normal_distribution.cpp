// core/normal_distribution.hpp: the standard normal cdf, the mass of an interval and the quantile
// to full double precision.
#include "core/normal_distribution.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace wetdem;
using Catch::Matchers::WithinRel;

namespace {

constexpr double k_eps = std::numeric_limits<double>::epsilon();

/// |Phi(x) - p| allowed for x = Phi^{-1}(p): 1e-15 of p, plus what rounding x itself to a double
/// (4 ulps of x) moves Phi by, phi(x) |x| 4 eps: the best any double x can do in the far tail.
double round_trip_tolerance(double x, double p) { return 1e-15 * p + normal_pdf(x) * std::abs(x) * 4.0 * k_eps; }

}  // namespace

TEST_CASE("The quantile gives back p through the cdf over [1e-12, 1 - 1e-12]", "[core]")
{
    int checked = 0;
    for (double log_p = -12.0; log_p <= std::log10(0.5) + 1e-12; log_p += 0.01) {
        const double p = std::pow(10.0, log_p);
        const double x = normal_quantile(p);
        INFO("p = " << p << ", x = " << x);
        CHECK(std::abs(normal_cdf(x) - p) <= round_trip_tolerance(x, p));
        // the upper half: Phi(x) near 1 holds p to 1e-16 absolute, so Phi(x) - 1 is compared with p - 1
        const double q = 1.0 - p;
        const double y = normal_quantile(q);
        CHECK(std::abs((1.0 - normal_cdf(y)) - p) <= round_trip_tolerance(y, p) + 4.0 * k_eps);
        ++checked;
    }
    for (double p = 0.01; p < 0.995; p += 0.01) {  // the centre, to 1e-15 relative
        const double x = normal_quantile(p);
        INFO("p = " << p);
        CHECK(std::abs(normal_cdf(x) - p) <= 1e-15 * p);
        ++checked;
    }
    CHECK(checked > 1200);
}

TEST_CASE("The quantile matches reference values to the last digits", "[core]")
{
    // Reference values of Phi^{-1}(p), from SciPy 1.10's scipy.special.ndtri (Cephes).
    const struct {
        double p, x;
    } reference[] = {
        {1e-12, -7.034483825301131},   {1e-10, -6.361340902404056}, {1e-6, -4.753424308822899},
        {0.001, -3.090232306167813},   {0.025, -1.9599639845400545}, {0.3, -0.5244005127080409},
        {0.975, 1.959963984540054},    {1.0 - 1e-9, 5.997807019601637},
    };
    for (const auto& r : reference) {
        INFO("p = " << r.p);
        CHECK_THAT(normal_quantile(r.p), WithinRel(r.x, 4e-15));
    }
    CHECK(normal_quantile(0.5) == 0.0);
    CHECK(normal_quantile(0.0) == -std::numeric_limits<double>::infinity());
    CHECK(normal_quantile(1.0) == std::numeric_limits<double>::infinity());
    // symmetric: 1 - p is exact for p in [1/2, 1]
    for (const double p : {0.6, 0.75, 0.9, 0.999, 0.9999999})
        CHECK(normal_quantile(p) == -normal_quantile(1.0 - p));
}

TEST_CASE("The mass of an interval keeps its digits in both tails", "[core]")
{
    CHECK_THAT(normal_mass(-1.0, 1.0), WithinRel(std::erf(1.0 / std::sqrt(2.0)), 1e-15));
    CHECK_THAT(normal_mass(0.0, std::numeric_limits<double>::infinity()), WithinRel(0.5, 1e-15));
    // far above the mean: Phi(9) - Phi(8) would be 0 from the lower side; from the mirror it is
    // Phi(-8) - Phi(-9) = 6.22096e-16 - 1.12859e-19
    const double upper = normal_mass(8.0, 9.0);
    CHECK_THAT(upper, WithinRel(0.5 * (std::erfc(8.0 / std::sqrt(2.0)) - std::erfc(9.0 / std::sqrt(2.0))), 1e-13));
    CHECK(upper > 6.2e-16);
    CHECK(normal_mass(8.0, 9.0) == normal_mass(-9.0, -8.0));
    CHECK_THAT(normal_pdf(0.0), WithinRel(1.0 / std::sqrt(2.0 * 3.14159265358979323846), 1e-15));
}
