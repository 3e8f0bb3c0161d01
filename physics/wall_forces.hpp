#pragma once
// Particle-wall contact forces for any contact law. For every owned particle i and every wall w,
// in the walls' fixed order (so the force sum has the same order on any number of ranks):
//   contact (physics/walls.hpp) -> PairState with j = the wall (physics/surface_contact.hpp:
//     b_i = r_i - overlap, b_j = 0, m* = m_i, R* from the wall geometry,
//     v_contact = v_i + omega_i x (-b_i n) - u_wall(q),  omega_rel = omega_i - omega_wall)
//   -> the law (physics/contact_batch.hpp) with the springs of the pair's history in the
//      WallContactStore (core/wall_contact_store.hpp) -> added to s.force[i] and s.torque[i].
// Without contact the mechanical history of (i, w) is reset (springs zeroed, touching = false;
// any liquid-bridge members are left to the liquid model). The wall's reaction is not recorded.
// Only the (particle, wall) pairs near enough to touch before the next rebuild, or bridged, are
// tested and have a history (find_wall_candidates, at each rebuild); no allocation then. Units: SI.
#include "core/contact_history.hpp"
#include "core/particle_store.hpp"
#include "core/wall_contact_store.hpp"
#include "physics/contact_batch.hpp"
#include "physics/contact_law.hpp"
#include "physics/staged_columns.hpp"
#include "physics/surface_contact.hpp"
#include "physics/walls.hpp"

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace wetdem::physics {

/// After a rebuild (the owned particles in their new order; `owned`: their index by global id):
/// the candidates of `contacts` are the (i, w) pairs, by particle then wall, with
/// !clear_of_wall(w, x_i, r_i + margin) — a particle that moves less than `margin` before the
/// next call cannot touch any other wall — and the saved bridges, whatever their distance; each
/// takes its history saved before the rebuild (WallContactStore::save_engaged, adopt). Any other
/// pair does not touch, so its history is the clear one (as add_wall_forces would leave it, bar
/// a formed_dry flag that the next wall-bridge pass clears). Called at each rebuild with margin =
/// the skin.
void find_wall_candidates(const ParticleStore& s, const std::vector<Wall>& walls, double margin,
                          const std::unordered_map<GlobalId, std::uint32_t>& owned, WallContactStore& contacts);

/// save_engaged then find_wall_candidates for the particles of the store as they are (a rebuild
/// without migration: tests, small set-ups; allocates).
void refresh_wall_candidates(const ParticleStore& s, const std::vector<Wall>& walls, double margin, WallContactStore& contacts);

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
[[nodiscard]] inline bool wall_pair_state(const ParticleStore& s, std::size_t i, const Wall& wall, WallHistory& history,
                                          PairState& state) noexcept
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
    state = surface_contact_state(s, i, c.normal, c.overlap, c.r_eff, c.surface_velocity, wall.omega_wall);
    return true;
}

/// The contacts of the candidates of find_wall_candidates (the others are clear), added to
/// s.force and s.torque in the candidates' order. The touching candidates are staged in
/// `scratch` and evaluated in one vectorised loop (physics/contact_batch.hpp). per_species[a]:
/// the parameters of a particle of species a against the walls; with one species, that one set
/// for every contact.
template <class Law>
void add_wall_forces(ParticleStore& s, const std::vector<Wall>& walls, WallContactStore& contacts,
                     const std::vector<typename Law::Params>& per_species, double dt, StateBatch& scratch) noexcept
{
    const std::vector<WallCandidate>& candidates = contacts.candidates();
    std::vector<WallHistory>& histories = contacts.histories();
    // in blocks of k_wall_block candidates, so that a block's columns stay in the first cache
    // levels; the forces are added in candidate order all the same
    constexpr std::size_t k_wall_block = 256;
    PairRow rows[k_wall_block];
    for (std::size_t begin = 0; begin < candidates.size(); begin += k_wall_block) {
        const std::size_t end = std::min(candidates.size(), begin + k_wall_block);
        scratch.clear(k_wall_block);
        for (std::size_t k = begin; k < end; ++k) {
            const WallCandidate& c = candidates[k];
            WallHistory& h = histories[k];
            PairState state;
            if (!wall_pair_state(s, c.particle, walls[c.wall], h, state)) continue;
            rows[scratch.size()] = s.species[c.particle];
            scratch.add(static_cast<std::uint32_t>(k), state, to_lane(h.tangential_spring), to_lane(h.rolling_spring));
        }
        with_block_params(per_species, rows, [&](auto params_of) { evaluate_states<Law>(scratch, params_of, dt); });
        for (std::size_t k = 0; k < scratch.size(); ++k) {
            const std::uint32_t candidate = scratch.tag[k];
            apply_surface_contact(s, candidates[candidate].particle, scratch, k, histories[candidate]);
        }
    }
}

/// Every owned particle against every wall (tests, small set-ups; finds the candidates again,
/// with no margin, and allocates its scratch), the histories in `contacts`. \pre force and
/// torque hold the sums so far (e.g. gravity and pair forces). \post wall contributions added on
/// owned particles.
template <class Law>
void add_wall_forces(ParticleStore& s, const std::vector<Wall>& walls, WallContactStore& contacts, const typename Law::Params& p,
                     double dt)
{
    refresh_wall_candidates(s, walls, 0.0, contacts);
    StateBatch scratch;
    add_wall_forces<Law>(s, walls, contacts, std::vector<typename Law::Params>{p}, dt, scratch);
}

}  // namespace wetdem::physics
