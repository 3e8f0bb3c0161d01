#pragma once
// Particle-wall contact forces for any contact law. For every owned particle i and every wall w,
// in the walls' fixed order (so the force sum has the same order on any number of ranks):
//   contact (physics/walls.hpp) -> PairState with j = the wall:
//     normal from the wall to i, b_i = r_i - overlap (centre to the contact point q on the wall),
//     b_j = 0, m* = m_i, R* from the wall geometry,
//     v_contact = v_i + omega_i x (-b_i n) - u_wall(q),  omega_rel = omega_i - omega_wall
//   -> Law::evaluate with s.wall_history[i][w] -> added to s.force[i] and s.torque[i].
// Without contact the mechanical history of (i, w) is reset (springs zeroed, touching = false;
// any liquid-bridge members are left to the liquid model). The wall's reaction is not recorded.
// Only the (particle, wall) pairs near enough to touch before the next rebuild are tested
// (find_wall_candidates, at each rebuild). No allocation. Units: SI.
#include "core/contact_history.hpp"
#include "core/particle_store.hpp"
#include "physics/contact_batch.hpp"
#include "physics/contact_law.hpp"
#include "physics/walls.hpp"

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace wetdem::physics {

/// One (owned particle, wall) pair that may touch before the next neighbour-list rebuild.
struct WallCandidate {
    std::uint32_t particle;
    std::uint32_t wall;
};

/// The (i, w) pairs, by particle then wall, with !clear_of_wall(w, x_i, r_i + margin): a
/// particle that moves less than `margin` before the next call cannot touch any other wall. The
/// mechanical history of every other pair is reset (as add_wall_forces would do, since they
/// do not touch). Called at each rebuild with margin = the skin. \pre walls.size() <= k_max_walls
void find_wall_candidates(ParticleStore& s, const std::vector<Wall>& walls, double margin,
                          std::vector<WallCandidate>& out);

/// Forgets the elastic memory of an open wall contact; liquid state belongs to the liquid model.
inline void open_wall_contact(WallHistory& history) noexcept
{
    if (history.touching) {
        history.tangential_spring.setZero();
        history.rolling_spring.setZero();
        history.touching = false;
    }
}

/// PairState of owned particle i touching wall w, or false when it does not touch (then the
/// mechanical history is reset).
[[nodiscard]] inline bool wall_pair_state(const ParticleStore& s, std::size_t i, const Wall& wall, double dt,
                                          WallHistory& history, PairState& state) noexcept
{
    if (clear_of_wall(wall, s.x[i], s.radius[i])) {
        open_wall_contact(history);
        return false;
    }
    const WallContact c = wall_contact(wall, s.x[i], s.radius[i]);
    if (!c.touching) {
        open_wall_contact(history);
        return false;
    }
    state.normal = c.normal;
    state.overlap = c.overlap;
    state.branch_i = s.radius[i] - c.overlap;
    state.branch_j = 0.0;
    state.v_contact = s.v[i] - state.branch_i * s.omega[i].cross(c.normal) - c.surface_velocity;
    state.omega_rel = s.omega[i] - wall.omega_wall;
    state.r_eff = c.r_eff;
    state.m_eff = s.mass[i];
    state.dt = dt;
    return true;
}

/// Contact of owned particle i with wall w (see the header), added to s.force[i], s.torque[i].
template <class Law>
void add_wall_contact(ParticleStore& s, std::size_t i, const Wall& wall, WallHistory& history,
                      const typename Law::Params& p, double dt) noexcept
{
    PairState state;
    if (!wall_pair_state(s, i, wall, dt, history, state)) return;
    const ContactForce f = Law::evaluate(state, p, history);
    history.touching = true;
    s.force[i] += f.force_on_i;
    s.torque[i] += f.torque_on_i;
}

/// Every owned particle against every wall. \pre walls.size() <= k_max_walls (throws
/// std::length_error otherwise); force and torque hold the sums so far (e.g. gravity and pair
/// forces). \post wall contributions added on owned particles.
template <class Law>
void add_wall_forces(ParticleStore& s, const std::vector<Wall>& walls, const typename Law::Params& p, double dt)
{
    static_assert(is_contact_law<Law>::value, "add_wall_forces needs a contact law");
    if (walls.size() > static_cast<std::size_t>(k_max_walls))
        throw std::length_error("add_wall_forces: more walls than k_max_walls");
    for (std::size_t i = 0; i < s.num_owned(); ++i)
        for (std::size_t w = 0; w < walls.size(); ++w) add_wall_contact<Law>(s, i, walls[w], s.wall_history[i][w], p, dt);
}

/// The same for the candidates of find_wall_candidates only (same result: the others are clear).
/// With a lane law the touching candidates are staged in `scratch` and evaluated in one
/// vectorised loop (physics/contact_batch.hpp); the sums into force and torque keep the
/// candidates' order either way.
template <class Law>
void add_wall_forces(ParticleStore& s, const std::vector<Wall>& walls, const std::vector<WallCandidate>& candidates,
                     const typename Law::Params& p, double dt, StateBatch& scratch) noexcept
{
    static_assert(is_contact_law<Law>::value, "add_wall_forces needs a contact law");
    if constexpr (!has_lane_evaluation<Law>::value) {
        for (const WallCandidate& c : candidates)
            add_wall_contact<Law>(s, c.particle, walls[c.wall], s.wall_history[c.particle][c.wall], p, dt);
    } else {
        scratch.clear(candidates.size());
        for (std::size_t k = 0; k < candidates.size(); ++k) {
            const WallCandidate& c = candidates[k];
            WallHistory& h = s.wall_history[c.particle][c.wall];
            PairState state;
            if (wall_pair_state(s, c.particle, walls[c.wall], dt, h, state))
                scratch.add(static_cast<std::uint32_t>(k), state, h.tangential_spring, h.rolling_spring);
        }
        evaluate_states<Law>(scratch, p, dt);
        for (std::size_t k = 0; k < scratch.size(); ++k) {
            const WallCandidate& c = candidates[scratch.tag[k]];
            WallHistory& h = s.wall_history[c.particle][c.wall];
            h.tangential_spring = to_vec3(scratch.get(StateColumn::tangential_spring, k));
            h.rolling_spring = to_vec3(scratch.get(StateColumn::rolling_spring, k));
            h.touching = true;
            s.force[c.particle] += to_vec3(scratch.get(StateColumn::force_on_i, k));
            s.torque[c.particle] += to_vec3(scratch.get(StateColumn::torque_on_i, k));
        }
    }
}

}  // namespace wetdem::physics
