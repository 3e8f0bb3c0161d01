// core/radius_distribution.hpp: 20 000 keyed draws of each law against moments computed here
// independently, by Simpson quadrature of the truncated density (not from the sampler or the
// closed forms it uses); the discrete fractions, the volume basis and a single radius.
#include "core/keyed_random.hpp"
#include "core/radius_distribution.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

using namespace wetdem;
using Catch::Matchers::WithinRel;

namespace {

constexpr std::uint64_t k_seed = 12345;
constexpr int k_draws = 20000;

/// Raw moments E[r^k], k = 0..4, of the density `pdf` (not normalised) on [a, b], and the
/// central moments the standard errors need.
struct Moments {
    double raw[5];
    [[nodiscard]] double mean() const { return raw[1]; }
    [[nodiscard]] double variance() const { return raw[2] - raw[1] * raw[1]; }
    /// E[(r - mean)^4]
    [[nodiscard]] double central4() const
    {
        const double m = raw[1];
        return raw[4] - 4.0 * m * raw[3] + 6.0 * m * m * raw[2] - 3.0 * m * m * m * m;
    }
};

/// Composite Simpson rule with 20 000 intervals; the densities are smooth on [a, b].
Moments quadrature(const std::function<double(double)>& pdf, double a, double b)
{
    const int n = 20000;
    const double h = (b - a) / n;
    double sums[5] = {0, 0, 0, 0, 0};
    for (int i = 0; i <= n; ++i) {
        const double r = a + i * h;
        const double w = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
        double rk = 1.0;
        for (double& s : sums) {
            s += w * pdf(r) * rk;
            rk *= r;
        }
    }
    Moments m{};
    for (int k = 0; k < 5; ++k) m.raw[k] = sums[k] / sums[0];
    return m;
}

double normal_density(double r, double mean, double std) { return std::exp(-0.5 * std::pow((r - mean) / std, 2)); }

double lognormal_density(double r, double median, double log_std)
{
    return std::exp(-0.5 * std::pow(std::log(r / median) / log_std, 2)) / r;
}

/// The draws of ids 1..k_draws lie in [a, b] and their mean and variance agree with `ref`
/// within 5 standard errors; the closed-form moments agree with the quadrature.
void check_law(const RadiusDistribution& d, const Moments& ref, double a, double b)
{
    double sum = 0.0, sum2 = 0.0;
    int outside = 0;
    for (int id = 1; id <= k_draws; ++id) {
        const double r = keyed_radius(d, k_seed, static_cast<GlobalId>(id));
        if (!(r >= a && r <= b)) ++outside;
        sum += r;
        sum2 += r * r;
    }
    CHECK(outside == 0);
    const double n = k_draws;
    const double mean = sum / n;
    const double variance = (sum2 - n * mean * mean) / (n - 1.0);
    const double se_mean = std::sqrt(ref.variance() / n);
    const double se_variance = std::sqrt((ref.central4() - ref.variance() * ref.variance()) / n);
    INFO("mean " << mean << " vs " << ref.mean() << " (se " << se_mean << "), variance " << variance << " vs "
                 << ref.variance() << " (se " << se_variance << ")");
    CHECK(std::abs(mean - ref.mean()) < 5.0 * se_mean);
    CHECK(std::abs(variance - ref.variance()) < 5.0 * se_variance);

    CHECK(d.min_radius() == a);
    CHECK(d.max_radius() == b);
    CHECK_THAT(d.moment(0), WithinRel(1.0, 1e-12));
    for (int k = 1; k <= 3; ++k) {
        INFO("k = " << k);
        CHECK_THAT(d.moment(k), WithinRel(ref.raw[k], 1e-9));
    }
    CHECK_THAT(d.mean_radius(), WithinRel(ref.mean(), 1e-9));
    CHECK_THAT(d.mean_volume(), WithinRel(4.0 / 3.0 * k_pi * ref.raw[3], 1e-9));
}

}  // namespace

TEST_CASE("Uniform radii: 20 000 draws have the moments of the uniform law on [a, b]", "[core]")
{
    const double a = 1.125e-3, b = 1.375e-3;  // +-10 % about 1.25 mm
    check_law(RadiusDistribution::uniform(a, b), quadrature([](double) { return 1.0; }, a, b), a, b);
    // and the closed forms of the uniform law itself
    CHECK_THAT(RadiusDistribution::uniform(a, b).mean_radius(), WithinRel(0.5 * (a + b), 1e-15));
}

TEST_CASE("Truncated normal radii: draws and moments match the truncated density", "[core]")
{
    SECTION("symmetric truncation at +-2.5 sigma")
    {
        const double mean = 1.25e-3, std = 0.1e-3, a = 1.0e-3, b = 1.5e-3;
        check_law(RadiusDistribution::normal(mean, std, a, b),
                  quadrature([&](double r) { return normal_density(r, mean, std); }, a, b), a, b);
    }
    SECTION("a window above the mean (drawn from its mirror image)")
    {
        const double mean = 1.25e-3, std = 0.2e-3, a = 1.3e-3, b = 2.0e-3;
        check_law(RadiusDistribution::normal(mean, std, a, b),
                  quadrature([&](double r) { return normal_density(r, mean, std); }, a, b), a, b);
    }
    SECTION("a window in the far lower tail, 5 to 3 sigma below the mean")
    {
        const double mean = 2.0e-3, std = 0.2e-3, a = 1.0e-3, b = 1.4e-3;
        check_law(RadiusDistribution::normal(mean, std, a, b),
                  quadrature([&](double r) { return normal_density(r, mean, std); }, a, b), a, b);
    }
}

TEST_CASE("Truncated log-normal radii: draws and moments match the truncated density", "[core]")
{
    SECTION("s = 0.15 about the median 1.25 mm")
    {
        const double median = 1.25e-3, s = 0.15, a = 0.9e-3, b = 1.8e-3;
        check_law(RadiusDistribution::lognormal(median, s, a, b),
                  quadrature([&](double r) { return lognormal_density(r, median, s); }, a, b), a, b);
    }
    SECTION("a wide law, s = 0.5")
    {
        const double median = 1.0e-3, s = 0.5, a = 0.3e-3, b = 5.0e-3;
        check_law(RadiusDistribution::lognormal(median, s, a, b),
                  quadrature([&](double r) { return lognormal_density(r, median, s); }, a, b), a, b);
    }
    SECTION("a window in the upper tail, 2.6 to 4.7 s above the median")
    {
        const double median = 1.0e-3, s = 0.1, a = 1.3e-3, b = 1.6e-3;
        check_law(RadiusDistribution::lognormal(median, s, a, b),
                  quadrature([&](double r) { return lognormal_density(r, median, s); }, a, b), a, b);
    }
}

TEST_CASE("Discrete radii: drawn number fractions within 5 binomial standard errors", "[core]")
{
    const std::vector<double> radii{1.0e-3, 1.25e-3, 1.5e-3};
    const RadiusDistribution d = RadiusDistribution::discrete(radii, {1.0, 2.0, 1.0});
    const std::vector<double> p{0.25, 0.5, 0.25};
    for (std::size_t i = 0; i < 3; ++i) CHECK(d.number_fractions()[i] == p[i]);
    std::vector<int> count(3, 0);
    for (int id = 1; id <= k_draws; ++id) {
        const double r = keyed_radius(d, k_seed, static_cast<GlobalId>(id));
        for (std::size_t i = 0; i < 3; ++i)
            if (r == radii[i]) ++count[i];
    }
    CHECK(count[0] + count[1] + count[2] == k_draws);  // only the listed radii are drawn
    for (std::size_t i = 0; i < 3; ++i) {
        const double se = std::sqrt(p[i] * (1.0 - p[i]) / k_draws);
        INFO("radius " << radii[i] << ": fraction " << count[i] / double(k_draws));
        CHECK(std::abs(count[i] / double(k_draws) - p[i]) < 5.0 * se);
    }
    CHECK(d.min_radius() == 1.0e-3);
    CHECK(d.max_radius() == 1.5e-3);
    const double e_r3 = 0.25 * std::pow(1.0e-3, 3) + 0.5 * std::pow(1.25e-3, 3) + 0.25 * std::pow(1.5e-3, 3);
    CHECK_THAT(d.mean_volume(), WithinRel(4.0 / 3.0 * k_pi * e_r3, 1e-14));
    CHECK_THAT(d.mean_radius(), WithinRel(1.25e-3, 1e-15));

    // a radius of fraction 0 is never drawn and does not widen the range
    const RadiusDistribution one = RadiusDistribution::discrete({3.0e-3, 1.0e-3}, {0.0, 1.0});
    CHECK(one.max_radius() == 1.0e-3);
    CHECK(one.min_radius() == 1.0e-3);
    for (int id = 1; id <= 1000; ++id) CHECK(keyed_radius(one, k_seed, static_cast<GlobalId>(id)) == 1.0e-3);
}

TEST_CASE("Volume fractions become number fractions proportional to f_i / r_i^3", "[core]")
{
    // equal volumes of 1 mm and 2 mm beads: eight small beads for each large one
    const std::vector<double> radii{1.0e-3, 2.0e-3};
    const std::vector<double> p = number_fractions_from_volume(radii, {0.5, 0.5});
    CHECK_THAT(p[0], WithinRel(8.0 / 9.0, 1e-15));
    CHECK_THAT(p[1], WithinRel(1.0 / 9.0, 1e-15));
    const RadiusDistribution d = RadiusDistribution::discrete(radii, p);
    double volume_large = 0.0, volume = 0.0;
    int large = 0;
    for (int id = 1; id <= k_draws; ++id) {
        const double r = keyed_radius(d, k_seed, static_cast<GlobalId>(id));
        volume += sphere_volume(r);
        if (r == radii[1]) {
            ++large;
            volume_large += sphere_volume(r);
        }
    }
    const double se = std::sqrt(p[1] * (1.0 - p[1]) / k_draws);
    CHECK(std::abs(large / double(k_draws) - 1.0 / 9.0) < 5.0 * se);
    // the large beads' share of the volume is 8 n / (n_small + 8 n): near 1/2 (5 standard errors of n)
    const double n_hi = (1.0 / 9.0 + 5.0 * se) * k_draws, n_lo = (1.0 / 9.0 - 5.0 * se) * k_draws;
    CHECK(volume_large / volume > 8.0 * n_lo / ((k_draws - n_lo) + 8.0 * n_lo));
    CHECK(volume_large / volume < 8.0 * n_hi / ((k_draws - n_hi) + 8.0 * n_hi));
}

TEST_CASE("A single radius is that radius, bit for bit", "[core]")
{
    const double r = 1.25e-3;
    const RadiusDistribution d = RadiusDistribution::single(r);
    for (int id = 1; id <= 100; ++id) CHECK(keyed_radius(d, k_seed, static_cast<GlobalId>(id)) == r);
    CHECK(d.radius_at(0.0) == r);
    CHECK(d.radius_at(std::nextafter(1.0, 0.0)) == r);
    CHECK(d.mean_radius() == r);
    CHECK(d.mean_volume() == sphere_volume(r));
    CHECK(d.min_radius() == r);
    CHECK(d.max_radius() == r);
}

TEST_CASE("The keyed radius uses its own stream, 53 bits in [0, 1)", "[core]")
{
    const RadiusDistribution d = RadiusDistribution::uniform(1.0e-3, 2.0e-3);
    for (GlobalId id = 1; id <= 50; ++id) {
        const double u = keyed_unit_uniform(k_seed, id, k_radius_stream);
        CHECK(u >= 0.0);
        CHECK(u < 1.0);
        CHECK(u == 0.5 * (keyed_uniform(k_seed, id, k_radius_stream) + 1.0));
        CHECK(keyed_radius(d, k_seed, id) == d.radius_at(u));
        CHECK(keyed_radius(d, k_seed + 1, id) != keyed_radius(d, k_seed, id));
    }
    CHECK(k_radius_stream == 6);  // streams 0-5 are the jitter and the initial velocity
}

TEST_CASE("Laws that describe no distribution are refused", "[core]")
{
    CHECK_THROWS_AS(RadiusDistribution::uniform(2.0e-3, 1.0e-3), std::invalid_argument);
    CHECK_THROWS_AS(RadiusDistribution::uniform(0.0, 1.0e-3), std::invalid_argument);
    CHECK_THROWS_AS(RadiusDistribution::normal(1.0e-3, 0.0, 0.5e-3, 1.5e-3), std::invalid_argument);
    // a window 1000 standard deviations above the mean holds no probability
    CHECK_THROWS_AS(RadiusDistribution::normal(1.0e-3, 1.0e-6, 2.0e-3, 3.0e-3), std::invalid_argument);
    CHECK_THROWS_AS(RadiusDistribution::lognormal(1.0e-3, -0.1, 0.5e-3, 1.5e-3), std::invalid_argument);
    CHECK_THROWS_AS(RadiusDistribution::discrete({1.0e-3, 2.0e-3}, {1.0}), std::invalid_argument);
    CHECK_THROWS_AS(RadiusDistribution::discrete({1.0e-3}, {0.0}), std::invalid_argument);
    CHECK_THROWS_AS(RadiusDistribution::discrete({-1.0e-3}, {1.0}), std::invalid_argument);
}
