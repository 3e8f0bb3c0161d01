#pragma once
// Maps over the drum's cross-section (the x-z plane; the drum axis is y), averaged along the axis
// and over the samples of a time window (reference paper, Figs. 3 and 7). Per bin b of edge h
// (physics/angle_of_repose.hpp's CrossSection), with n_b particle visits over S samples:
//
//   solid_fraction       sum V_p / (S h^2 w)                  -
//   particle_count       n_b / S                              -
//   flow_speed           sum |phi_i| / n_b                    m/s
//   flow_velocity_x, _z  sum phi_i / n_b                      m/s  (the binned field u)
//   granular_temperature sum T_i / n_b                        m^2/s^2
//   liquid_per_particle  sum L_i / n_b                        m^3  (L_i: film + half of each bridge)
//   liquid_per_volume    sum L_i / (S h^2 w)                  m^3/m^3
//   bridges_per_particle sum B_i / n_b                        -    (B_i: wet bridges of i)
//   strain_rate          |D| = sqrt(2 D:D), D = (grad u + grad u^T) / 2 in the x-z plane   1/s
//   species_solid_fraction[k]  sum over particles of species k of V_p / (S h^2 w)   -
//                        (only with several species; they add up to solid_fraction)
//
// |D| = sqrt(2 (D_xx^2 + D_zz^2 + 2 D_xz^2)) equals the shear rate of a simple shear
// u = (gamma_dot z, 0). The gradient is taken by central differences between neighbouring bins
// that hold particles (one-sided where one neighbour is empty). Bins that never held a particle
// are NaN in every field but solid_fraction and particle_count (0 there).
//
// A particle adds to the bin of its centre. Every sum is a fixed-point integer (quanta below), so
// the sum over ranks, and so every map, is the same bit for bit whatever the decomposition.
#include "physics/angle_of_repose.hpp"

#include <cstdint>
#include <vector>

namespace wetdem::physics {

/// What one particle contributes to a map sample.
struct MapParticle {
    Vec3 x;                    ///< position, m
    double volume = 0.0;       ///< m^3
    Vec3 phi;                  ///< flow velocity, m/s
    double temperature = 0.0;  ///< m^2/s^2
    double liquid = 0.0;       ///< m^3
    int bridges = 0;
    std::uint8_t species = 0;  ///< index of its species
};

/// The window-averaged maps, each nz x nx, row-major (index iz * nx + ix).
struct CrossSectionMaps {
    CrossSection section;
    std::int64_t samples = 0;
    std::vector<double> solid_fraction, particle_count, flow_speed, flow_velocity_x, flow_velocity_z,
        granular_temperature, strain_rate, liquid_per_particle, liquid_per_volume, bridges_per_particle;
    std::vector<std::vector<double>> species_solid_fraction;  ///< per species (empty with one species)
};

/// |D| = sqrt(2 D:D) of the in-plane field (ux, uz) per bin (see above); NaN where `valid` is 0.
[[nodiscard]] std::vector<double> strain_rate_magnitude(const std::vector<double>& ux, const std::vector<double>& uz,
                                                        const std::vector<char>& valid, const CrossSection& section);

/// Fixed-point sums of the samples taken so far on this rank.
class MapAccumulator {
public:
    enum Field { Count, Volume, Speed, FlowX, FlowZ, Temperature, Liquid, Bridges, NumFields };
    /// Quanta of the fixed-point sums (a bin of 20 particles over 10^4 samples stays far from
    /// 2^63 for speeds up to 10^3 m/s and temperatures up to 10^5 m^2/s^2).
    static constexpr double k_speed_quantum = 1e-9;         ///< m/s
    static constexpr double k_temperature_quantum = 1e-13;  ///< m^2/s^2
    static constexpr double k_liquid_quantum = 1e-21;       ///< m^3

    /// With several species, one solid-volume sum per species follows the NumFields fields (a
    /// case of one species keeps the sums it had before species existed).
    explicit MapAccumulator(const CrossSection& section, std::size_t species = 1);
    /// Adds one particle to the current sample (particles outside the section are skipped).
    void add(const MapParticle& p);
    /// Ends a sample (every rank counts every sample, whether it added particles or not).
    void end_sample() { ++samples_; }

    [[nodiscard]] const CrossSection& section() const noexcept { return section_; }
    [[nodiscard]] std::int64_t samples() const noexcept { return samples_; }
    /// The number of species it was made for.
    [[nodiscard]] std::size_t species() const noexcept { return species_ > 1 ? species_ : 1; }
    /// The raw sums (NumFields x bins, field-major; summed over ranks they give the global
    /// sums) and sample count; restore() puts them back (checkpoints).
    [[nodiscard]] const std::vector<std::int64_t>& sums() const noexcept { return sums_; }
    void restore(std::vector<std::int64_t> sums, std::int64_t samples);

private:
    std::int64_t& at(Field f, std::size_t bin) { return sums_[static_cast<std::size_t>(f) * bins_ + bin]; }
    CrossSection section_;
    std::size_t bins_;
    std::size_t species_;  ///< extra per-species volume sums: 0, or the number of species
    std::vector<std::int64_t> sums_;
    std::int64_t samples_ = 0;
};

/// The averaged maps from the global sums (MapAccumulator::sums() summed over the ranks).
[[nodiscard]] CrossSectionMaps average_maps(const std::vector<std::int64_t>& global_sums, std::int64_t samples,
                                            const CrossSection& section, std::size_t species = 1);

}  // namespace wetdem::physics
