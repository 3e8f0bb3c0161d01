#pragma once
// The particle species of a case as a mixture ([[species]] tables, io/case_spec.hpp SpeciesSpec):
// each species' own case (species_view), its radius law, and the mixture's number shares, sizes
// and draw. A case without [[species]] tables is one species, its [particle] and [init] keys.
//
//   number shares  p_k = f_k / sum_j f_j                    (init.species_fraction_basis = "number")
//                  p_k = (f_k / E_k[V]) / sum_j (f_j / E_j[V])   ("volume": f_k the solid-volume share)
//   mean volume    E[V] = sum_k p_k E_k[V],  mean radius E[r] = sum_k p_k E_k[r]
//   draw of bead id: species k = the first k with u < p_0 + ... + p_k,
//                  u = keyed_unit_uniform(init.seed, id, k_species_stream); then its radius
//                  from species k's law (core/radius_distribution.hpp), keyed by (seed, id) too,
// so a bead's species and radius are the same whatever the rank count or the order of creation.
// Units: m, m^3.
#include "core/radius_distribution.hpp"
#include "io/case_spec.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wetdem::io {

/// The keyed-random stream of a bead's species (core/keyed_random.hpp uses 0-6).
inline constexpr std::uint64_t k_species_stream = 7;

/// Number of species: species.size(), or 1 without [[species]] tables.
[[nodiscard]] std::size_t species_count(const SimulationSpec& spec) noexcept;

/// Species k's own case: `spec` with [particle], the radius keys of [init], liquid.contact_angle
/// and liquid.initial_film_fraction of species k, and no species tables. Without tables, spec.
[[nodiscard]] SimulationSpec species_view(const SimulationSpec& spec, std::size_t k);

/// The radius laws of the species, in order.
[[nodiscard]] std::vector<RadiusDistribution> species_radii(const SimulationSpec& spec);

/// p_k, summing to 1 (see the header).
[[nodiscard]] std::vector<double> species_number_shares(const SimulationSpec& spec);

/// The species of bead `id` (see the header).
[[nodiscard]] std::uint8_t keyed_species(const std::vector<double>& number_shares, std::uint64_t seed, GlobalId id) noexcept;

/// Of the whole mixture: the smallest and largest radius a draw can give, E[r] and E[V].
struct MixtureSizes {
    double min_radius = 0.0, max_radius = 0.0, mean_radius = 0.0, mean_volume = 0.0;
};
[[nodiscard]] MixtureSizes mixture_sizes(const SimulationSpec& spec);

}  // namespace wetdem::io
