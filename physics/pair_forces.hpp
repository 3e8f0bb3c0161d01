#pragma once
// Particle-particle forces over a half neighbour list, in two passes:
//  1. evaluate: every listed pair, in canonical orientation (i = lower gid), from bit-identical
//     inputs, so an owned-ghost pair gives the same bits on both ranks that see it; the result
//     goes to the pair's slot, the contact history is updated in place. With liquid, the
//     capillary force of the bridge (volume as at the start of the step) is added outside the
//     contact law, and the pair is flagged for the liquid events of the step (formation on a new
//     contact, rupture beyond the rupture distance).
//  2. gather: each owned particle adds the results of its incident pairs in the order of the
//     partners' global ids (+f for the lower-gid end, -f for the other; negation is exact).
// The sum, and with it the trajectory, is then the same on any number of ranks.
#include "core/cell_grid.hpp"
#include "core/contact_history.hpp"
#include "core/neighbor_list.hpp"
#include "core/particle_store.hpp"
#include "physics/contact_law.hpp"
#include "physics/liquid_bridge.hpp"

#include <cstdint>
#include <vector>

namespace wetdem::physics {

struct PairResult {
    Vec3 force_on_first;
    Vec3 torque_on_first;
    Vec3 torque_on_second;
    bool active;  ///< false: the pair exerts nothing this step
};

/// Liquid event of a pair in the current step.
enum class BridgeEvent : std::uint8_t { none, form, rupture };

/// Forgets the elastic memory of a contact that has opened (a bridge, if any, stays).
inline void open_contact(ContactHistory& h) noexcept
{
    h.tangential_spring.setZero();
    h.rolling_spring.setZero();
    h.touching = false;
    h.formed_dry = false;
}

/// Pass 1. `liquid` is nullptr for a dry run. \pre history.size() == list.num_pairs()
/// \post results and events sized num_pairs
template <class Law>
void evaluate_pairs(const ParticleStore& s, const NeighborList& list, const CellGrid& grid,
                    const typename Law::Params& params, const LiquidBridgeParams* liquid, double dt,
                    std::vector<ContactHistory>& history, std::vector<PairResult>& results,
                    std::vector<BridgeEvent>& events)
{
    static_assert(is_contact_law<Law>::value, "not a contact law");
    const std::size_t n_pairs = list.num_pairs();
    results.resize(n_pairs);
    events.assign(n_pairs, BridgeEvent::none);
    // Raw pointers: the stores below (history, results) cannot then make the compiler reload
    // the vectors' data pointers in every iteration.
    const std::uint32_t* const first = list.first.data();
    const std::uint32_t* const second = list.second.data();
    const Vec3* const x = s.x.data();
    const Vec3* const v = s.v.data();
    const Vec3* const omega = s.omega.data();
    const double* const radius = s.radius.data();
    const double* const mass = s.mass.data();
    ContactHistory* const hist = history.data();
    PairResult* const res = results.data();
    BridgeEvent* const ev = events.data();
    const bool periodic = grid.any_periodic();
    for (std::size_t p = 0; p < n_pairs; ++p) {
        const std::uint32_t i = first[p], j = second[p];
        Vec3 d = x[i] - x[j];
        if (periodic) d = grid.minimum_image(d);
        const double reach = radius[i] + radius[j];
        const double dist2 = d.squaredNorm();
        ContactHistory& h = hist[p];
        PairResult& out = res[p];
        const bool touching = dist2 < reach * reach;
        if (!touching && !h.wet) {  // most listed pairs: apart and without a bridge
            if (h.touching || h.formed_dry) open_contact(h);
            out.active = false;
            continue;
        }
        out.active = true;
        if (touching) {
            const PairState state = make_sphere_pair_state(d, v[i], v[j], omega[i], omega[j], radius[i], radius[j],
                                                           mass[i], mass[j], dt);
            const ContactForce f = Law::evaluate(state, params, h);
            h.touching = true;
            out.force_on_first = f.force_on_i;
            out.torque_on_first = f.torque_on_i;
            out.torque_on_second = f.torque_on_j;
            if (liquid != nullptr && !h.wet && !h.formed_dry) ev[p] = BridgeEvent::form;
        } else {
            open_contact(h);
            out.force_on_first.setZero();
            out.torque_on_first.setZero();
            out.torque_on_second.setZero();
        }
        if (liquid != nullptr && h.wet) {
            const double dist = std::sqrt(dist2), separation = dist - reach, volume = h.bridge_volume();
            if (bridge_ruptures(*liquid, volume, separation)) {
                ev[p] = BridgeEvent::rupture;
            } else {
                const double R = bridge_radius(radius[i], radius[j]);
                out.force_on_first -= (capillary_force(*liquid, R, volume, separation) / dist) * d;
            }
        }
    }
}

/// Pass 2: adds pair results to the owned particles' force and torque, partners in gid order.
void gather_pair_forces(ParticleStore& s, const NeighborList& list, const std::vector<PairResult>& results) noexcept;

/// Number of touching pairs counted once over all ranks: a pair is counted by the rank that
/// owns its lower-gid particle.
[[nodiscard]] std::size_t count_owned_contacts(const ParticleStore& s, const NeighborList& list,
                                               const std::vector<ContactHistory>& history) noexcept;

}  // namespace wetdem::physics
