#pragma once
// What a running Simulation measures of itself, read through its const accessors only: global
// sums for the series, the summary and the audit (kinetic energy, contacts, liquid), the
// bridge-volume histogram, the mean capillary force, each particle's liquid, the snapshot's
// contact rows, and lookups of contact histories (tests). The functions marked collective must be
// called on every rank of sim.comm(); each bridge and contact is counted once over the ranks (by
// the rank that owns its lower-gid particle), so every value is the same on any number of ranks.
#include "drivers/simulation.hpp"

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace wetdem::drivers {

/// Sum of 1/2 m v^2 + 1/2 I w^2 over all particles, J. Collective.
[[nodiscard]] double total_kinetic_energy(const Simulation& sim);

/// Touching particle-particle contacts over all ranks. Collective.
[[nodiscard]] std::int64_t total_contacts(const Simulation& sim);

/// Films, bridge liquid and bridge count over all ranks (each bridge once). Collective.
[[nodiscard]] physics::LiquidTally total_liquid(const Simulation& sim);

/// (total liquid now - at start) / at start; 0 for a dry run. Collective.
[[nodiscard]] double liquid_drift(const Simulation& sim);

/// Counts of bridges by V_b / V_max in `bins` equal bins over [0, 1] over all ranks. Collective.
[[nodiscard]] std::vector<std::int64_t> bridge_volume_histogram(const Simulation& sim, int bins);

/// Mean magnitude of the capillary force over the particle-particle bridges, N (0 without
/// bridges). Collective.
[[nodiscard]] double mean_bridge_force(const Simulation& sim);

/// Particles of each species (io::species_count of the case; index k the species index) over all
/// ranks. Collective.
[[nodiscard]] std::vector<std::int64_t> species_particle_counts(const Simulation& sim);

/// Liquid (film + half of each bridge) and bridge count of each owned particle, in store order
/// (physics::liquid_per_particle).
[[nodiscard]] physics::ParticleLiquid liquid_per_particle(const Simulation& sim);

/// Snapshot rows of the touching or bridged pairs whose lower-gid particle is owned; the normal
/// force is the pair force of the last step along the centre line (> 0 repulsive; 0 before the
/// first step of a restart).
[[nodiscard]] std::vector<io::SnapshotContact> snapshot_contacts(const Simulation& sim);

/// History of the contact between two particles, if this rank lists the pair.
[[nodiscard]] std::optional<ContactHistory> contact_history(const Simulation& sim, GlobalId a, GlobalId b);

/// The touching contacts whose lower-gid particle this rank owns (each contact on one rank).
[[nodiscard]] std::vector<std::pair<PairKey, ContactHistory>> touching_contacts(const Simulation& sim);

}  // namespace wetdem::drivers
