#include "core/radius_distribution.hpp"

#include "core/keyed_random.hpp"
#include "core/normal_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace wetdem {
namespace {

void require(bool ok, const std::string& message)
{
    if (!ok) throw std::invalid_argument("radius distribution: " + message);
}

void require_range(double lo, double hi)
{
    require(std::isfinite(lo) && std::isfinite(hi) && lo > 0.0 && lo < hi, "the range needs 0 < min < max");
}

/// E[z^k] of the standard normal truncated to [alpha, beta] of probability mass Z, k = 0..3.
double truncated_normal_moment(int k, double alpha, double beta, double mass) noexcept
{
    const double pa = normal_pdf(alpha), pb = normal_pdf(beta);
    double m_prev = 1.0;                   // M_0
    double m = (pa - pb) / mass;           // M_1
    if (k == 0) return m_prev;
    double a_pow = 1.0, b_pow = 1.0;       // alpha^(j-1), beta^(j-1) for j = 1
    for (int j = 2; j <= k; ++j) {
        a_pow *= alpha;
        b_pow *= beta;
        const double next = (j - 1) * m_prev + (a_pow * pa - b_pow * pb) / mass;
        m_prev = m;
        m = next;
    }
    return m;
}

}  // namespace

RadiusDistribution RadiusDistribution::single(double r) { return discrete({r}, {1.0}); }

RadiusDistribution RadiusDistribution::uniform(double lo, double hi)
{
    require_range(lo, hi);
    RadiusDistribution d;
    d.law_ = Law::uniform;
    d.lo_ = lo;
    d.hi_ = hi;
    return d;
}

RadiusDistribution RadiusDistribution::normal(double mean, double std, double lo, double hi)
{
    require_range(lo, hi);
    require(std::isfinite(mean) && std::isfinite(std) && std > 0.0, "the normal law needs a finite mean and a std > 0");
    RadiusDistribution d;
    d.law_ = Law::normal;
    d.lo_ = lo;
    d.hi_ = hi;
    d.centre_ = mean;
    d.spread_ = std;
    d.z_lo_ = (lo - mean) / std;
    d.z_hi_ = (hi - mean) / std;
    d.z_mass_ = normal_mass(d.z_lo_, d.z_hi_);
    require(d.z_mass_ > 0.0 && std::isfinite(d.moment(3)), "[min, max] holds no probability of the normal law");
    return d;
}

RadiusDistribution RadiusDistribution::lognormal(double median, double log_std, double lo, double hi)
{
    require_range(lo, hi);
    require(std::isfinite(median) && median > 0.0 && std::isfinite(log_std) && log_std > 0.0,
            "the log-normal law needs a median > 0 and a log std > 0");
    RadiusDistribution d;
    d.law_ = Law::lognormal;
    d.lo_ = lo;
    d.hi_ = hi;
    d.centre_ = std::log(median);
    d.spread_ = log_std;
    d.z_lo_ = (std::log(lo) - d.centre_) / log_std;
    d.z_hi_ = (std::log(hi) - d.centre_) / log_std;
    d.z_mass_ = normal_mass(d.z_lo_, d.z_hi_);
    const double m3 = d.z_mass_ > 0.0 ? d.moment(3) : 0.0;
    require(d.z_mass_ > 0.0 && std::isfinite(m3) && m3 > 0.0, "[min, max] holds no probability of the log-normal law");
    return d;
}

RadiusDistribution RadiusDistribution::discrete(std::vector<double> radii, std::vector<double> fractions)
{
    require(!radii.empty() && radii.size() == fractions.size(), "the radii and their fractions need the same length > 0");
    double sum = 0.0;
    for (std::size_t i = 0; i < radii.size(); ++i) {
        require(std::isfinite(radii[i]) && radii[i] > 0.0, "every radius must be > 0");
        require(std::isfinite(fractions[i]) && fractions[i] >= 0.0, "every fraction must be >= 0");
        sum += fractions[i];
    }
    require(sum > 0.0 && std::isfinite(sum), "the fractions must add up to more than 0");
    RadiusDistribution d;
    d.law_ = Law::discrete;
    d.lo_ = std::numeric_limits<double>::infinity();
    d.hi_ = 0.0;
    double running = 0.0;
    for (std::size_t i = 0; i < radii.size(); ++i) {
        fractions[i] /= sum;
        running += fractions[i];
        d.cumulative_.push_back(running);
        if (fractions[i] > 0.0) {
            d.lo_ = std::min(d.lo_, radii[i]);
            d.hi_ = std::max(d.hi_, radii[i]);
        }
    }
    // the last radius drawn takes what rounding leaves of the top of [0, 1)
    for (std::size_t i = radii.size(); i-- > 0;) {
        if (fractions[i] > 0.0) {
            d.cumulative_[i] = 1.0;
            break;
        }
    }
    d.radii_ = std::move(radii);
    d.fractions_ = std::move(fractions);
    return d;
}

double RadiusDistribution::truncated_z(double u) const noexcept
{
    double lo = z_lo_, hi = z_hi_, sign = 1.0;
    if (lo > -hi) {  // mostly above 0: draw -z from the mirror image [-beta, -alpha]
        lo = -z_hi_;
        hi = -z_lo_;
        sign = -1.0;
    }
    const double z = std::clamp(normal_quantile(normal_cdf(lo) + u * z_mass_), lo, hi);
    return sign * z;
}

double RadiusDistribution::radius_at(double u) const noexcept
{
    double r = 0.0;
    switch (law_) {
    case Law::discrete: {
        std::size_t i = 0;
        while (i + 1 < cumulative_.size() && !(u < cumulative_[i])) ++i;
        return radii_[i];
    }
    case Law::uniform: r = lo_ + u * (hi_ - lo_); break;
    case Law::normal: r = centre_ + spread_ * truncated_z(u); break;
    case Law::lognormal: r = std::exp(centre_ + spread_ * truncated_z(u)); break;
    }
    return std::clamp(r, lo_, hi_);
}

double RadiusDistribution::moment(int k) const noexcept
{
    switch (law_) {
    case Law::discrete: {
        double sum = 0.0;
        for (std::size_t i = 0; i < radii_.size(); ++i) sum += fractions_[i] * std::pow(radii_[i], k);
        return sum;
    }
    case Law::uniform:
        return (std::pow(hi_, k + 1) - std::pow(lo_, k + 1)) / ((k + 1) * (hi_ - lo_));
    case Law::normal: {
        double sum = 0.0, binomial = 1.0;  // C(k, j)
        for (int j = 0; j <= k; ++j) {
            sum += binomial * std::pow(centre_, k - j) * std::pow(spread_, j) *
                   truncated_normal_moment(j, z_lo_, z_hi_, z_mass_);
            binomial = binomial * (k - j) / (j + 1);
        }
        return sum;
    }
    case Law::lognormal: {
        const double shifted = normal_mass(z_lo_ - k * spread_, z_hi_ - k * spread_);
        return std::exp(k * centre_ + 0.5 * k * k * spread_ * spread_) * shifted / z_mass_;
    }
    }
    return 0.0;
}

double RadiusDistribution::mean_volume() const noexcept
{
    if (law_ != Law::discrete) return 4.0 / 3.0 * k_pi * moment(3);
    double sum = 0.0;
    for (std::size_t i = 0; i < radii_.size(); ++i) sum += fractions_[i] * sphere_volume(radii_[i]);
    return sum;
}

std::vector<double> number_fractions_from_volume(const std::vector<double>& radii, const std::vector<double>& volume_fractions)
{
    require(radii.size() == volume_fractions.size(), "the radii and their fractions need the same length");
    std::vector<double> p(radii.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < radii.size(); ++i) {
        p[i] = volume_fractions[i] / (radii[i] * radii[i] * radii[i]);
        sum += p[i];
    }
    for (double& x : p) x /= sum;
    return p;
}

double keyed_radius(const RadiusDistribution& distribution, std::uint64_t seed, GlobalId id) noexcept
{
    return distribution.radius_at(keyed_unit_uniform(seed, id, k_radius_stream));
}

}  // namespace wetdem
