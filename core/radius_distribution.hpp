#pragma once
// The distribution of bead radii at insertion ([init] radius_distribution), sampled by inverse
// transform: a bead's radius is r = F^{-1}(u), F the cumulative distribution of r and u in
// [0, 1) the bead's keyed uniform (core/keyed_random.hpp, stream k_radius_stream). Every rank
// draws the same radius for an id whatever the rank count. Radii in m.
//
//   discrete   P(r = r_i) = p_i,  p_i = f_i / sum_j f_j (number fractions); "single" is the one
//              radius r_0 with p_0 = 1. Volume fractions phi_i give p_i ∝ phi_i / r_i^3.
//              r = r_i for the first i with u < p_1 + ... + p_i.
//   uniform    F(r) = (r - a) / (b - a) on [a, b]
//   normal     r = mu + sigma z, z standard normal truncated to [alpha, beta] = [(a - mu)/sigma, (b - mu)/sigma]
//   lognormal  ln r = ln m + s z, z standard normal truncated to [(ln a - ln m)/s, (ln b - ln m)/s];
//              m is the median and s the standard deviation of ln r of the untruncated law
//
// A truncated z is z = Phi^{-1}(Phi(alpha) + u Z), Z = Phi(beta) - Phi(alpha) (an interval above
// 0 is drawn as its mirror image, where Phi is small and keeps its digits).
//
// Moments E[r^k], in closed form, for the fill count (E[V] = 4/3 pi E[r^3]) and the case's
// reference radius (E[r]):
//   discrete   sum_i p_i r_i^k
//   uniform    (b^(k+1) - a^(k+1)) / ((k + 1) (b - a))
//   normal     sum_j C(k, j) mu^(k-j) sigma^j M_j with the truncated standard normal's moments
//              M_0 = 1, M_1 = (phi(alpha) - phi(beta)) / Z,
//              M_j = (j - 1) M_(j-2) + (alpha^(j-1) phi(alpha) - beta^(j-1) phi(beta)) / Z
//   lognormal  m^k exp(k^2 s^2 / 2) [Phi(beta - k s) - Phi(alpha - k s)] / Z
#include "core/vec3.hpp"

#include <cstdint>
#include <vector>

namespace wetdem {

class RadiusDistribution {
public:
    enum class Law { discrete, uniform, normal, lognormal };

    /// Every bead has radius r > 0 (a discrete law of one radius).
    [[nodiscard]] static RadiusDistribution single(double r);
    /// Uniform on [lo, hi], 0 < lo < hi.
    [[nodiscard]] static RadiusDistribution uniform(double lo, double hi);
    /// Normal of mean `mean` and standard deviation `std` > 0 truncated to [lo, hi], 0 < lo < hi.
    [[nodiscard]] static RadiusDistribution normal(double mean, double std, double lo, double hi);
    /// Log-normal of median `median` > 0 (exp of the mean of ln r) and standard deviation of
    /// ln r `log_std` > 0, truncated to [lo, hi], 0 < lo < hi.
    [[nodiscard]] static RadiusDistribution lognormal(double median, double log_std, double lo, double hi);
    /// Radii r_i > 0 with number fractions f_i >= 0 (same length, sum > 0; normalised here).
    [[nodiscard]] static RadiusDistribution discrete(std::vector<double> radii, std::vector<double> fractions);

    [[nodiscard]] Law law() const noexcept { return law_; }

    /// r = F^{-1}(u) for u in [0, 1); always in [min_radius(), max_radius()].
    [[nodiscard]] double radius_at(double u) const noexcept;

    /// The smallest and the largest radius a draw can give: a and b, or the extreme r_i with p_i > 0.
    [[nodiscard]] double min_radius() const noexcept { return lo_; }
    [[nodiscard]] double max_radius() const noexcept { return hi_; }

    /// E[r^k], m^k, for k = 0, 1, 2, 3.
    [[nodiscard]] double moment(int k) const noexcept;
    /// The number-mean radius E[r], m (a single radius r gives r itself).
    [[nodiscard]] double mean_radius() const noexcept { return moment(1); }
    /// The mean sphere volume E[4/3 pi r^3], m^3 (a single radius r gives sphere_volume(r) itself).
    [[nodiscard]] double mean_volume() const noexcept;

    /// Discrete laws: the radii and their normalised number fractions p_i (empty otherwise).
    [[nodiscard]] const std::vector<double>& radii() const noexcept { return radii_; }
    [[nodiscard]] const std::vector<double>& number_fractions() const noexcept { return fractions_; }

private:
    RadiusDistribution() = default;
    /// z of the standard normal truncated to [z_lo_, z_hi_] at u.
    [[nodiscard]] double truncated_z(double u) const noexcept;

    Law law_ = Law::discrete;
    double lo_ = 0.0, hi_ = 0.0;          ///< a, b: the range of the radii, m
    double centre_ = 0.0, spread_ = 0.0;  ///< normal: mu, sigma (m); lognormal: ln m, s
    double z_lo_ = 0.0, z_hi_ = 0.0;      ///< normal, lognormal: alpha, beta
    double z_mass_ = 0.0;                 ///< Z = Phi(beta) - Phi(alpha)
    std::vector<double> radii_, fractions_, cumulative_;
};

/// Number fractions p_i = (phi_i / r_i^3) / sum_j (phi_j / r_j^3) of volume fractions phi_i.
[[nodiscard]] std::vector<double> number_fractions_from_volume(const std::vector<double>& radii,
                                                               const std::vector<double>& volume_fractions);

/// The radius of bead `id`: radius_at(u) with u = keyed_unit_uniform(seed, id, k_radius_stream).
[[nodiscard]] double keyed_radius(const RadiusDistribution& distribution, std::uint64_t seed, GlobalId id) noexcept;

}  // namespace wetdem
