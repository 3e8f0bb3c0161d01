#pragma once
// Liquid bridges between particles and mesh walls ([[mesh]] bridges = true): the wall bridges of
// physics/wall_bridges.hpp (formation on contact from the particle's film, V_b = min(film,
// V_max,w); the Willett force with R = 2 R*, R* = r_i, along the contact normal; rupture at
// S > S_c(V_b) with all of V_b back to the film), one per contact slot of the particle with the
// mesh (physics/mesh_wall_forces.hpp):
//   - a contact that touches forms its slot's bridge (or, without film, is dry until it opens);
//   - the bridge stays with the slot while the particle moves apart (the force pass keeps a
//     bridged slot claimed by the near contact within r_i + bridge_reach, on the slot's triangle
//     or a neighbour it slides onto), S and the normal from the closest point of that triangle;
//   - a bridged slot no near contact claimed (lost) ruptures; slots left neither touching nor
//     bridged are removed (the others keep their order).
// So a sphere in a crease of two faces holds two bridges, as it would with two analytic walls.
// Applied by each particle's owner after the particle-particle events and the analytic walls'
// bridges, meshes' slots in slot order: it depends on the particle's own state only.
// History: the slot's share_first (V_b), wet, formed_dry. Units: SI.
#include "core/particle_store.hpp"
#include "physics/mesh_wall_forces.hpp"
#include "physics/wall_bridges.hpp"

#include <cstdint>
#include <vector>

namespace wetdem::physics {

/// The rupture distance of the largest wall bridge any species forms with a particle of radius
/// at most r_max (per_species as for apply_mesh_wall_bridges), m: a mesh's bridge_reach.
[[nodiscard]] double mesh_bridge_reach(const std::vector<WallBridgeParams>& per_species, double r_max) noexcept;

/// The capillary forces, ruptures and formations of the bridges of every particle near a mesh
/// that takes bridges (bridge_reach > 0), at time t. per_species[k]: species k's parameters (one
/// entry: every particle's). \pre add_mesh_wall_forces ran for this step (slots are current).
void apply_mesh_wall_bridges(ParticleStore& s, const std::vector<MeshWall>& meshes, MeshContacts& c,
                             const std::vector<WallBridgeParams>& per_species, double t);

/// Liquid in mesh wall bridges, per owned particle (added to `per_owned`, sized num_owned), m^3.
void add_mesh_bridge_liquid(const MeshContacts& c, std::vector<double>& per_owned);
/// The number of mesh wall bridges of the owned particles.
[[nodiscard]] std::int64_t count_mesh_bridges(const MeshContacts& c) noexcept;

}  // namespace wetdem::physics
