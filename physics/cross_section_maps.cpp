#include "physics/cross_section_maps.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace wetdem::physics {

namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

/// d u / d(axis) at bin (ix, iz) from the valid neighbours along that axis; NaN when neither is.
double derivative(const std::vector<double>& u, const std::vector<char>& valid, const CrossSection& c, int ix, int iz,
                  int dx, int dz)
{
    auto ok = [&](int x, int z) { return x >= 0 && x < c.nx && z >= 0 && z < c.nz && valid[static_cast<std::size_t>(z) * c.nx + x]; };
    auto value = [&](int x, int z) { return u[static_cast<std::size_t>(z) * c.nx + x]; };
    const bool ahead = ok(ix + dx, iz + dz), behind = ok(ix - dx, iz - dz);
    if (ahead && behind) return (value(ix + dx, iz + dz) - value(ix - dx, iz - dz)) / (2.0 * c.bin);
    if (ahead) return (value(ix + dx, iz + dz) - value(ix, iz)) / c.bin;
    if (behind) return (value(ix, iz) - value(ix - dx, iz - dz)) / c.bin;
    return k_nan;
}

/// sum += value / quantum as a fixed-point integer (what keeps the sums independent of the order
/// of the particles), saturating at the int64 range instead of overflowing, which is undefined:
/// only absurd values reach it (a speed of 1e97 m/s from an edited input, which the runaway
/// check of the next step refuses). NaN adds nothing (the audit refuses it).
void add_fixed(std::int64_t& sum, double value, double quantum)
{
    constexpr double limit = 9.2e18;  // just below 2^63
    const double q = value / quantum;
    if (std::isnan(q)) return;
    const std::int64_t v = q >= limit    ? std::numeric_limits<std::int64_t>::max()
                           : q <= -limit ? std::numeric_limits<std::int64_t>::min()
                                         : std::llround(q);
    if (__builtin_add_overflow(sum, v, &sum))
        sum = v > 0 ? std::numeric_limits<std::int64_t>::max() : std::numeric_limits<std::int64_t>::min();
}

}  // namespace

std::vector<double> strain_rate_magnitude(const std::vector<double>& ux, const std::vector<double>& uz,
                                          const std::vector<char>& valid, const CrossSection& c)
{
    std::vector<double> rate(static_cast<std::size_t>(c.num_bins()), k_nan);
    for (int iz = 0; iz < c.nz; ++iz)
        for (int ix = 0; ix < c.nx; ++ix) {
            const auto b = static_cast<std::size_t>(iz) * c.nx + ix;
            if (!valid[b]) continue;
            const double dux_dx = derivative(ux, valid, c, ix, iz, 1, 0), dux_dz = derivative(ux, valid, c, ix, iz, 0, 1);
            const double duz_dx = derivative(uz, valid, c, ix, iz, 1, 0), duz_dz = derivative(uz, valid, c, ix, iz, 0, 1);
            const double d_xz = 0.5 * (dux_dz + duz_dx);
            rate[b] = std::sqrt(2.0 * (dux_dx * dux_dx + duz_dz * duz_dz + 2.0 * d_xz * d_xz));
        }
    return rate;
}

MapAccumulator::MapAccumulator(const CrossSection& section, std::size_t species)
    : section_(section), bins_(static_cast<std::size_t>(section.num_bins())), species_(species > 1 ? species : 0),
      sums_((static_cast<std::size_t>(NumFields) + species_) * bins_, 0)
{
}

void MapAccumulator::add(const MapParticle& p)
{
    const int bin = section_.bin_of(p.x);
    if (bin < 0) return;
    const auto b = static_cast<std::size_t>(bin);
    at(Count, b) += 1;
    add_fixed(at(Volume, b), p.volume, k_volume_quantum);
    add_fixed(at(Speed, b), p.phi.norm(), k_speed_quantum);
    add_fixed(at(FlowX, b), p.phi.x(), k_speed_quantum);
    add_fixed(at(FlowZ, b), p.phi.z(), k_speed_quantum);
    add_fixed(at(Temperature, b), p.temperature, k_temperature_quantum);
    add_fixed(at(Liquid, b), p.liquid, k_liquid_quantum);
    at(Bridges, b) += p.bridges;
    if (species_ != 0) add_fixed(sums_[(static_cast<std::size_t>(NumFields) + p.species) * bins_ + b], p.volume, k_volume_quantum);
}

void MapAccumulator::restore(std::vector<std::int64_t> sums, std::int64_t samples)
{
    if (sums.size() != sums_.size()) throw std::invalid_argument("map sums of another size");
    sums_ = std::move(sums);
    samples_ = samples;
}

CrossSectionMaps average_maps(const std::vector<std::int64_t>& total, std::int64_t samples, const CrossSection& section,
                              std::size_t species)
{
    using F = MapAccumulator::Field;
    using A = MapAccumulator;
    const auto bins = static_cast<std::size_t>(section.num_bins());
    const std::size_t extra = species > 1 ? species : 0;
    if (total.size() != (static_cast<std::size_t>(F::NumFields) + extra) * bins)
        throw std::invalid_argument("map sums of another size");
    auto sum = [&](F f, std::size_t b) { return static_cast<double>(total[static_cast<std::size_t>(f) * bins + b]); };

    CrossSectionMaps m;
    m.section = section;
    m.samples = samples;
    for (auto* field : {&m.solid_fraction, &m.particle_count, &m.flow_speed, &m.flow_velocity_x, &m.flow_velocity_z,
                        &m.granular_temperature, &m.liquid_per_particle, &m.liquid_per_volume, &m.bridges_per_particle})
        field->assign(bins, k_nan);
    const double space = section.bin * section.bin * section.depth * static_cast<double>(samples);
    for (std::size_t k = 0; k < extra; ++k) {
        std::vector<double> fraction(bins, 0.0);
        for (std::size_t b = 0; b < bins && samples > 0; ++b)
            fraction[b] = static_cast<double>(total[(static_cast<std::size_t>(F::NumFields) + k) * bins + b]) * k_volume_quantum / space;
        m.species_solid_fraction.push_back(std::move(fraction));
    }
    std::vector<char> valid(bins, 0);
    for (std::size_t b = 0; b < bins; ++b) {
        const double n = sum(F::Count, b);
        m.solid_fraction[b] = samples > 0 ? sum(F::Volume, b) * k_volume_quantum / space : 0.0;
        m.particle_count[b] = samples > 0 ? n / static_cast<double>(samples) : 0.0;
        if (!(n > 0.0)) continue;
        valid[b] = 1;
        m.flow_speed[b] = sum(F::Speed, b) * A::k_speed_quantum / n;
        m.flow_velocity_x[b] = sum(F::FlowX, b) * A::k_speed_quantum / n;
        m.flow_velocity_z[b] = sum(F::FlowZ, b) * A::k_speed_quantum / n;
        m.granular_temperature[b] = sum(F::Temperature, b) * A::k_temperature_quantum / n;
        m.liquid_per_particle[b] = sum(F::Liquid, b) * A::k_liquid_quantum / n;
        m.liquid_per_volume[b] = sum(F::Liquid, b) * A::k_liquid_quantum / space;
        m.bridges_per_particle[b] = sum(F::Bridges, b) / n;
    }
    m.strain_rate = strain_rate_magnitude(m.flow_velocity_x, m.flow_velocity_z, valid, section);
    return m;
}

}  // namespace wetdem::physics
