#pragma once
// A particle against a wall surface (an analytic wall, physics/wall_forces.hpp, or a mesh wall,
// physics/mesh_wall_forces.hpp): the one PairState of such a contact and the one write-back of
// its result, shared by both kinds of wall so that they are the same law with the same bits.
//   contact point q on the surface, unit normal n from the surface to i, overlap delta:
//   b_i = r_i - delta (centre to q), b_j = 0, m* = m_i, R* from the surface's geometry,
//   v_contact = v_i + omega_i x (-b_i n) - u_wall(q),  omega_rel = omega_i - Omega_wall
// Units: SI.
#include "core/contact_history.hpp"
#include "core/lanes.hpp"
#include "core/particle_store.hpp"
#include "physics/contact_batch.hpp"
#include "physics/contact_law.hpp"

#include <cstddef>

namespace wetdem::physics {

/// The PairState of owned particle i touching a surface (see the header).
[[nodiscard]] inline PairState surface_contact_state(const ParticleStore& s, std::size_t i, const Vec3& normal, double overlap,
                                                     double r_eff, const Vec3& surface_velocity,
                                                     const Vec3& surface_omega) noexcept
{
    PairState state;
    state.normal = to_lane(normal);
    state.overlap = overlap;
    state.branch_i = s.radius[i] - overlap;
    state.branch_j = 0.0;
    state.v_contact = to_lane(Vec3(s.v[i] - state.branch_i * s.omega[i].cross(normal) - surface_velocity));
    state.omega_rel = to_lane(Vec3(s.omega[i] - surface_omega));
    state.r_eff = r_eff;
    state.m_eff = s.mass[i];
    return state;
}

/// Item k of an evaluated batch, the contact of owned particle i with a surface: its springs
/// into `history` (now touching), its force and torque added to i.
inline void apply_surface_contact(ParticleStore& s, std::size_t i, const StateBatch& batch, std::size_t k,
                                  ContactHistory& history) noexcept
{
    history.tangential_spring = to_vec3(batch.get(column::tangential_spring{}, k));
    history.rolling_spring = to_vec3(batch.get(column::rolling_spring{}, k));
    history.touching = true;
    s.force[i] += to_vec3(batch.get(column::force_on_i{}, k));
    s.torque[i] += to_vec3(batch.get(column::torque_on_i{}, k));
}

}  // namespace wetdem::physics
