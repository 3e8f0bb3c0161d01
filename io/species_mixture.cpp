#include "io/species_mixture.hpp"

#include "core/keyed_random.hpp"
#include "io/size_distribution.hpp"

#include <algorithm>

namespace wetdem::io {

std::size_t species_count(const SimulationSpec& spec) noexcept { return spec.species.empty() ? 1 : spec.species.size(); }

SimulationSpec species_view(const SimulationSpec& spec, std::size_t k)
{
    if (spec.species.empty()) return spec;
    SimulationSpec view = spec;
    const SpeciesSpec& sp = spec.species[k];
    view.species.clear();
    view.pairs.clear();
    view.particle = sp.particle;
    view.init.radius_distribution = sp.init.radius_distribution;
    view.init.radius_min = sp.init.radius_min;
    view.init.radius_max = sp.init.radius_max;
    view.init.radius_std = sp.init.radius_std;
    view.init.radius_log_std = sp.init.radius_log_std;
    view.init.radii = sp.init.radii;
    view.init.radius_fractions = sp.init.radius_fractions;
    view.init.fraction_basis = sp.init.fraction_basis;
    view.liquid.contact_angle_deg = sp.contact_angle_deg;
    view.liquid.initial_film_fraction = sp.initial_film_fraction;
    return view;
}

std::vector<RadiusDistribution> species_radii(const SimulationSpec& spec)
{
    std::vector<RadiusDistribution> out;
    for (std::size_t k = 0; k < species_count(spec); ++k) out.push_back(radius_distribution(species_view(spec, k)));
    return out;
}

std::vector<double> species_number_shares(const SimulationSpec& spec)
{
    if (spec.species.empty()) return {1.0};
    const std::vector<RadiusDistribution> radii = species_radii(spec);
    std::vector<double> p(spec.species.size());
    double sum = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) {
        p[k] = spec.species[k].fraction;
        if (spec.species_fraction_basis == FractionBasis::Volume) p[k] /= radii[k].mean_volume();
        sum += p[k];
    }
    for (double& x : p) x /= sum;
    return p;
}

std::uint8_t keyed_species(const std::vector<double>& number_shares, std::uint64_t seed, GlobalId id) noexcept
{
    const double u = keyed_unit_uniform(seed, id, k_species_stream);
    double cumulative = 0.0;
    std::size_t last = 0;  // the last species with a share > 0 takes what round-off leaves above the sum
    for (std::size_t k = 0; k < number_shares.size(); ++k) {
        if (!(number_shares[k] > 0.0)) continue;
        cumulative += number_shares[k];
        last = k;
        if (u < cumulative) return static_cast<std::uint8_t>(k);
    }
    return static_cast<std::uint8_t>(last);
}

MixtureSizes mixture_sizes(const SimulationSpec& spec)
{
    const std::vector<RadiusDistribution> radii = species_radii(spec);
    const std::vector<double> p = species_number_shares(spec);
    if (radii.size() == 1)
        return {radii[0].min_radius(), radii[0].max_radius(), radii[0].mean_radius(), radii[0].mean_volume()};
    MixtureSizes m;
    bool first = true;
    for (std::size_t k = 0; k < radii.size(); ++k) {
        if (!(p[k] > 0.0)) continue;
        m.min_radius = first ? radii[k].min_radius() : std::min(m.min_radius, radii[k].min_radius());
        m.max_radius = first ? radii[k].max_radius() : std::max(m.max_radius, radii[k].max_radius());
        first = false;
        m.mean_radius += p[k] * radii[k].mean_radius();
        m.mean_volume += p[k] * radii[k].mean_volume();
    }
    return m;
}

}  // namespace wetdem::io
