#pragma once
// The bead radii of a case: the radius distribution its [init] keys describe
// (core/radius_distribution.hpp), and the radii the rest of a run refers to. A CSV source (and
// init.radius_distribution = "single") is the one radius particle.radius; the CSV's beads keep
// their own radii, and the cell grid takes the largest of them.
//
//   reference radius r_ref = E[r], the number-mean radius (particle.radius for "single" and a CSV
//     source): Fr, Bo, the capillary force scale and V_max(r_ref, r_ref) of summary.json, the
//     default bin of the angle of repose and the maps (2 r_ref), the linear law's reference mass
//     m(r_ref) that turns a given collision time into a stiffness;
//   smallest radius r_min: the time-step check (t_R ∝ r for Hertz–Mindlin, t_c ∝ r^(3/2) for the
//     linear law at a fixed stiffness);
//   largest radius r_max: the lattice spacing 2 r_max + init.lattice_gap and the fill margins, the
//     padding of the drum's domain, the least radius of the cell size (with the bridge reach of
//     two beads of r_max).
#include "core/radius_distribution.hpp"
#include "io/case_spec.hpp"

namespace wetdem::io {

/// The radius distribution of the case's lattice insertion; "single" (particle.radius) for a CSV source.
/// \throws std::invalid_argument for keys that describe no distribution (load_case refuses them first).
[[nodiscard]] RadiusDistribution radius_distribution(const SimulationSpec& spec);

/// r_ref = E[r] of radius_distribution(spec), or of the species mixture (io/species_mixture.hpp), m.
[[nodiscard]] double reference_radius(const SimulationSpec& spec);

}  // namespace wetdem::io
