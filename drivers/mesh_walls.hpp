#pragma once
// The mesh walls of a case ([[mesh]] tables, io/case_spec.hpp MeshSpec): each STL file read
// (io/stl_file.hpp), its corners mapped to x = scale p + offset (m), welded
// (physics/triangle_mesh.hpp) and gridded for a reach, with its motion
// (physics/mesh_motion.hpp): fixed; rotate at omega = 2 pi rpm / 60 rad/s about `axis` through
// `centre`; translate at `velocity`; at rest before start_time. Bad meshes are a CaseError of one
// line naming the table: a missing, unreadable or malformed file (the reader's message), more
// than k_max_degenerate_share of degenerate (zero-area) triangles.
#include "io/case_spec.hpp"
#include "io/csv_particles.hpp"
#include "physics/mesh_wall_forces.hpp"

#include <vector>

namespace wetdem::drivers {

/// Largest share of a file's triangles that may be degenerate (dropped); more is refused.
inline constexpr double k_max_degenerate_share = 0.01;

[[nodiscard]] physics::MeshMotion mesh_motion(const io::MeshSpec& mesh);

/// The case's meshes, in table order, gridded for `reach` (largest radius + binning margin); those
/// that take bridges (mesh[k].bridges) with bridge_reach (physics/mesh_wall_bridges.hpp) beyond it.
/// \throws io::CaseError (the same on every rank)
[[nodiscard]] std::vector<physics::MeshWall> make_mesh_walls(const io::SimulationSpec& spec, double reach,
                                                             double bridge_reach = 0.0);

/// Whether a sphere at x of radius r (at time t) comes closer than r to a triangle of `meshes`:
/// the mesh it first touches, or -1. \pre r <= the meshes' reach
[[nodiscard]] int touched_mesh(const std::vector<physics::MeshWall>& meshes, const Vec3& x, double r, double t);

/// Whether a triangle of `meshes` (at time t) crosses the segment from a to b: the mesh hides b
/// from a (physics/segment_triangle.hpp; every triangle tested, for the one-off lattice insertion).
[[nodiscard]] bool hidden_by_mesh(const std::vector<physics::MeshWall>& meshes, const Vec3& a, const Vec3& b, double t);

/// Refuses a particle that starts inside a mesh wall by more than k_max_initial_wall_overlap of
/// its radius (drivers/scenario.hpp), naming the lowest such id (every rank checks the whole list).
void check_mesh_overlaps(const io::SimulationSpec& spec, const std::vector<physics::MeshWall>& meshes,
                         const std::vector<io::ParticleRecord>& particles);

}  // namespace wetdem::drivers
