#pragma once
// Scenario builders: the domain, the walls and the initial particles of a case (drum or box).
// Every rank builds the same full list of initial particles; each then keeps its own.
#include "core/cell_grid.hpp"
#include "io/case_spec.hpp"
#include "io/csv_particles.hpp"
#include "physics/walls.hpp"

#include <vector>

namespace wetdem::drivers {

/// How far a sphere may start inside a wall (analytic or mesh), as a fraction of its radius.
inline constexpr double k_max_initial_wall_overlap = 0.1;

struct Domain {
    Vec3 lo, hi;
    std::array<bool, 3> periodic;
};

/// Bounding box of the drum (padded by the largest radius of the case's radius distribution,
/// io/size_distribution.hpp) or the box. An axially periodic drum (drum.periodic_axis) is
/// periodic in y over exactly [-width/2, width/2).
[[nodiscard]] Domain make_domain(const io::SimulationSpec& spec);

/// The cell grid of `domain` with cells of edge >= cell_size. A grid that cannot be built (a
/// domain of more than CellGrid::k_max_cells cells), or a periodic direction shorter than
/// 4 x largest_radius (pairs take the minimum image only, so two beads must not touch through
/// two images), is a CaseError naming the keys that decide it. A period may be shorter than
/// 3 cells (core/cell_grid.hpp).
[[nodiscard]] CellGrid make_grid(const io::SimulationSpec& spec, const Domain& domain, double cell_size,
                                 double largest_radius);

/// Drum: shell, end plate y-, end plate y+ (the shell only with drum.periodic_axis). Box: plane
/// walls of the non-periodic directions.
[[nodiscard]] std::vector<physics::Wall> make_walls(const io::SimulationSpec& spec);

/// Largest overlap of two initial particles, as a fraction of the smaller radius, that
/// make_initial_particles() accepts. Beds wetdem writes stay far below it (measured on final.csv
/// files, Hertz-Mindlin with the softened E = 63 MPa at 25 RPM): the spun-up dry drum of
/// tests/data/drum_spun.csv has 0.53 % at most (0.1 % typically), the same bed wet (beta = 0.6,
/// 400 steps on) 0.71 %, where the capillary pull adds to gravity: 5 % leaves room for stronger
/// liquids, faster drums and softer laws. At 5 % of r the Hertz pair of the reference glass
/// stores about 1.4e-5 J, enough to throw the two beads apart at about 1.6 m/s, ten times the
/// speed of the drum's wall: no state of a run gets there, while coincident beads (200 %) or a
/// file in mm read as m are refused before they blow up.
inline constexpr double k_max_initial_overlap = 0.05;

/// The initial particles: a jittered simple-cubic lattice filled from the bottom (ids 1..N in
/// order of height; radii, jitter and velocities keyed by (init.seed, id)), or the CSV file of
/// the case. The lattice spacing is 2 r_max + init.lattice_gap, r_max the largest radius the
/// radius distribution can give; N is init.count, or fill x V_container x packing / E[V] with
/// E[V] the distribution's mean bead volume. Along a periodic direction (box.periodic, the axis
/// of drum.periodic_axis) the sites start half a spacing into the period, floor(L / s) of them,
/// and every particle (CSV ones too) must lie inside the period [lo, hi).
/// \throws io::CaseError when the lattice cannot hold the particles, a particle lies outside
///         the walls (naming its id), or two particles overlap by more than
///         k_max_initial_overlap of the smaller radius (naming both ids and the overlap).
[[nodiscard]] std::vector<io::ParticleRecord> make_initial_particles(const io::SimulationSpec& spec);

/// Angular velocity of the drum at time t, rad/s: Omega = 2 pi rpm / 60 about +y once
/// t >= drum.settle_time, zero before and for a box.
[[nodiscard]] Vec3 drum_angular_velocity(const io::SimulationSpec& spec, double t) noexcept;

/// Angle the drum has turned by at time t, rad: 2 pi rpm / 60 (t - drum.settle_time), 0 before
/// and for a box.
[[nodiscard]] double drum_angle(const io::SimulationSpec& spec, double t) noexcept;

/// Largest particle radius of a list, m.
[[nodiscard]] double max_radius(const std::vector<io::ParticleRecord>& particles);

/// The radius the cell grid, the halo and the bridge reach are sized for, m: the largest bead's,
/// and at least the largest radius of the case's distribution (particle.radius for a CSV source),
/// the same for a run and its restart.
[[nodiscard]] double grid_radius(const io::SimulationSpec& spec, double largest_bead);

}  // namespace wetdem::drivers
