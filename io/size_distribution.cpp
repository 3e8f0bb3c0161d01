#include "io/size_distribution.hpp"

#include "io/species_mixture.hpp"

namespace wetdem::io {

RadiusDistribution radius_distribution(const SimulationSpec& spec)
{
    const InitSpec& init = spec.init;
    if (init.source == ParticleSource::Csv) return RadiusDistribution::single(spec.particle.radius);
    switch (init.radius_distribution) {
    case RadiusLaw::Single: break;
    case RadiusLaw::Uniform: return RadiusDistribution::uniform(init.radius_min, init.radius_max);
    case RadiusLaw::Normal:
        return RadiusDistribution::normal(spec.particle.radius, init.radius_std, init.radius_min, init.radius_max);
    case RadiusLaw::LogNormal:
        return RadiusDistribution::lognormal(spec.particle.radius, init.radius_log_std, init.radius_min, init.radius_max);
    case RadiusLaw::Discrete:
        return RadiusDistribution::discrete(init.radii, init.fraction_basis == FractionBasis::Volume
                                                            ? number_fractions_from_volume(init.radii, init.radius_fractions)
                                                            : init.radius_fractions);
    }
    return RadiusDistribution::single(spec.particle.radius);
}

double reference_radius(const SimulationSpec& spec)
{
    return spec.species.empty() ? radius_distribution(spec).mean_radius() : mixture_sizes(spec).mean_radius;
}

}  // namespace wetdem::io
