#pragma once
// Scenario builders: the domain, the walls and the initial particles of a case (drum or box).
// Every rank builds the same full list of initial particles; each then keeps its own.
#include "core/cell_grid.hpp"
#include "io/case_spec.hpp"
#include "io/csv_particles.hpp"
#include "physics/walls.hpp"

#include <vector>

namespace wetdem::drivers {

struct Domain {
    Vec3 lo, hi;
    std::array<bool, 3> periodic;
};

/// Bounding box of the drum (padded by a particle radius) or the box.
[[nodiscard]] Domain make_domain(const io::SimulationSpec& spec);

/// Drum: shell, end plate y-, end plate y+. Box: plane walls of the non-periodic directions.
[[nodiscard]] std::vector<physics::Wall> make_walls(const io::SimulationSpec& spec);

/// The initial particles: a jittered simple-cubic lattice filled from the bottom (ids 1..N in
/// order of height; jitter and velocities keyed by id), or the CSV file of the case.
/// \throws io::CaseError when the lattice cannot hold the particles, or a particle lies outside
///         the walls (naming its id).
[[nodiscard]] std::vector<io::ParticleRecord> make_initial_particles(const io::SimulationSpec& spec);

/// Largest particle radius of a list, m.
[[nodiscard]] double max_radius(const std::vector<io::ParticleRecord>& particles);

}  // namespace wetdem::drivers
