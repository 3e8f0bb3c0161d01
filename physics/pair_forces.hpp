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
// The sum, and with it the trajectory, is then the same on any number of ranks. Pass 1 writes
// each end's share (force and torque on that particle) straight into the particle's incidence
// entry (NeighborList::slot_first / slot_second), so pass 2 reads each particle's shares in one
// run of memory; entries of pairs that exert nothing hold zeros (adding +0 changes no sum).
#include "core/cell_grid.hpp"
#include "core/contact_history.hpp"
#include "core/neighbor_list.hpp"
#include "core/particle_store.hpp"
#include "physics/bridge_batch.hpp"
#include "physics/contact_batch.hpp"
#include "physics/contact_law.hpp"
#include "physics/liquid_bridge.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace wetdem::physics {

/// A pair's force and torque on one of its particles.
struct PairShare {
    Vec3 force = Vec3::Zero();   ///< N
    Vec3 torque = Vec3::Zero();  ///< N m
};

/// What pass 1 leaves for pass 2, and the scratch space of pass 1.
struct PairResults {
    /// One per incidence entry of the list (and the dump slot last): the share of the entry's
    /// pair on the entry's particle, zero where the pair exerts no force.
    std::vector<PairShare> share;
    std::uint64_t share_list_build = ~std::uint64_t{0};
    std::vector<std::uint8_t> exerts_force;    ///< per pair, 1: it exerts a force this step (touching or bridged)
    std::vector<std::uint8_t> exerted_before;  ///< exerts_force of the previous call (same list build)
    /// 0 only for a pair known not to be engaged (ContactHistory::engaged) at the end of the last
    /// call: its history is clear and pass 1 need not read it. Recomputed from the history when
    /// the list is rebuilt. It stays valid because between two calls a pair can only gain a
    /// bridge while it touches (the liquid events).
    std::vector<std::uint8_t> may_be_engaged;
    std::uint64_t may_be_engaged_list_build = ~std::uint64_t{0};
    ContactBatch touching;                     ///< this step's touching pairs
    BridgeBatch bridged;                       ///< this step's bridged pairs (liquid runs)
    std::vector<std::uint32_t> apart_engaged;  ///< this step's apart pairs that may be engaged
    std::vector<std::uint8_t> touching_wet;    ///< per touching pair of the batch: 1 if bridged

    /// Force of pair p on its lower-gid particle in the last call, N. \pre one end of p is owned
    [[nodiscard]] Vec3 force_on_first(const NeighborList& list, std::size_t p) const noexcept
    {
        if (exerts_force.size() != list.num_pairs() || exerts_force[p] == 0) return Vec3::Zero();
        return list.slot_first[p] != list.dump_slot() ? share[list.slot_first[p]].force : Vec3(-share[list.slot_second[p]].force);
    }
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

/// Pass 1. `liquid` is nullptr for a dry run. Touching pairs are staged in results.touching and
/// evaluated together (physics/contact_batch.hpp). Between two calls with the same list build the
/// history may change only by the liquid events (see PairResults::may_be_engaged). `between`
/// runs once the pairs of two owned particles are done and before any ghost is read (the ghosts'
/// halo update can finish there).
/// \pre history.size() == list.num_pairs()  \post results and events sized num_pairs
template <class Law>
void evaluate_pairs(const ParticleStore& s, const NeighborList& list, const CellGrid& grid,
                    const typename Law::Params& params, const LiquidBridgeParams* liquid, double dt,
                    std::vector<ContactHistory>& history, PairResults& results, std::vector<BridgeEvent>& events,
                    const std::function<void()>& between = {})
{
    static_assert(is_contact_law<Law>::value, "not a contact law");
    const std::size_t n_pairs = list.num_pairs();
    if (results.share_list_build != list.build_count() || results.share.size() != list.incidence.size() + 1) {
        results.share.assign(list.incidence.size() + 1, PairShare{});
        results.exerts_force.assign(n_pairs, 0);
        results.share_list_build = list.build_count();
    }
    std::swap(results.exerts_force, results.exerted_before);
    results.exerts_force.assign(n_pairs, 0);
    events.assign(n_pairs, BridgeEvent::none);
    ContactBatch& batch = results.touching;
    batch.clear(n_pairs);
    BridgeBatch& bridges = results.bridged;
    bridges.clear(liquid != nullptr ? n_pairs : 0);
    if (results.may_be_engaged_list_build != list.build_count() || results.may_be_engaged.size() != n_pairs) {
        results.may_be_engaged.resize(n_pairs);
        for (std::size_t p = 0; p < n_pairs; ++p) results.may_be_engaged[p] = history[p].engaged();
        results.may_be_engaged_list_build = list.build_count();
    }
    results.apart_engaged.resize(n_pairs);
    // Raw pointers: the stores below cannot then make the compiler reload the vectors' data
    // pointers in every iteration.
    const std::uint32_t* const first = list.first.data();
    const std::uint32_t* const second = list.second.data();
    const Vec3* const x = s.x.data();
    const Vec3* const v = s.v.data();
    const Vec3* const omega = s.omega.data();
    const double* const radius = s.radius.data();
    const double* const mass = s.mass.data();
    ContactHistory* const hist = history.data();
    PairShare* const share = results.share.data();
    const std::uint32_t* const slot_first = list.slot_first.data();
    const std::uint32_t* const slot_second = list.slot_second.data();
    std::uint8_t* const exerts_force = results.exerts_force.data();
    const std::uint8_t* const exerted_before = results.exerted_before.data();
    std::uint8_t* const may_be_engaged = results.may_be_engaged.data();
    std::uint32_t* const apart_engaged = results.apart_engaged.data();
    BridgeEvent* const ev = events.data();
    const bool periodic = grid.any_periodic();
    auto separation_vector = [&](std::size_t p) {
        const Vec3 d = x[first[p]] - x[second[p]];
        return periodic ? grid.minimum_image(d) : d;
    };

    // 1a. without branches: the touching pairs (their d staged at once) and the apart pairs that
    //     may be engaged; the others (most listed pairs: apart, dry, history clear) exert nothing and
    //     keep their clear history. 1b. the rest of the touching pairs staged. First for the
    //     pairs of two owned particles, then (after `between`, e.g. the ghosts' update) the others.
    batch.tag.resize(n_pairs);
    std::uint32_t* const touching_pair = batch.tag.data();
    const StagedView<ContactColumns> staged = batch.view();
    std::size_t n_touching = 0, n_apart = 0;
    auto classify_and_stage = [&](std::size_t p_begin, std::size_t p_end) {
        const std::size_t k_begin = n_touching;
        for (std::size_t p = p_begin; p < p_end; ++p) {
            const Vec3 d = separation_vector(p);
            const double reach = radius[first[p]] + radius[second[p]];
            const bool touching = d.squaredNorm() < reach * reach;
            staged.put(column::d{}, n_touching, to_lane(d));
            touching_pair[n_touching] = static_cast<std::uint32_t>(p);
            apart_engaged[n_apart] = static_cast<std::uint32_t>(p);
            n_touching += static_cast<std::size_t>(touching);
            n_apart += static_cast<std::size_t>(!touching & (may_be_engaged[p] != 0));
        }
        for (std::size_t k = k_begin; k < n_touching; ++k) {
            const std::uint32_t p = touching_pair[k], i = first[p], j = second[p];
            const ContactHistory& h = hist[p];
            exerts_force[p] = 1;
            may_be_engaged[p] = 1;
            batch.stage(k, to_lane(Vec3(v[i] - v[j])), to_lane(omega[i]), to_lane(omega[j]), radius[i], radius[j],
                        mass[i], mass[j], to_lane(h.tangential_spring), to_lane(h.rolling_spring));
        }
    };
    classify_and_stage(0, list.num_local_pairs());
    if (between) between();
    classify_and_stage(list.num_local_pairs(), n_pairs);
    batch.tag.resize(n_touching);

    // 1c. the contacts of the apart pairs that may be engaged open; their bridges staged
    for (std::size_t c = 0; c < n_apart; ++c) {
        const std::uint32_t p = apart_engaged[c];
        ContactHistory& h = hist[p];
        if (h.touching || h.formed_dry) open_contact(h);
        may_be_engaged[p] = h.wet;
        if (!h.wet) continue;
        exerts_force[p] = 1;  // apart, bridged
        if (liquid != nullptr)
            bridges.add(p, to_lane(separation_vector(p)), radius[first[p]], radius[second[p]], h.bridge_volume());
    }
    const std::size_t n_apart_bridges = bridges.size();

    // the pairs that exerted a force in the last call and exert none now leave zeros behind
    for (std::size_t p = 0; p < n_pairs; ++p) {
        if (exerted_before[p] <= exerts_force[p]) continue;
        share[slot_first[p]] = PairShare{};
        share[slot_second[p]] = PairShare{};
    }

    // 1d. the contact law over the touching pairs
    evaluate_contacts<Law>(batch, params, dt);

    // 1e. springs back to the pairs' histories; the bridges of touching pairs staged
    std::vector<std::uint8_t>& touching_wet = results.touching_wet;
    touching_wet.assign(batch.size(), 0);
    for (std::size_t k = 0; k < batch.size(); ++k) {
        const std::uint32_t p = batch.tag[k];
        ContactHistory& h = hist[p];
        h.tangential_spring = to_vec3(batch.get(column::tangential_spring{}, k));
        h.rolling_spring = to_vec3(batch.get(column::rolling_spring{}, k));
        h.touching = true;
        if (liquid == nullptr) continue;
        touching_wet[k] = h.wet;
        if (h.wet) {
            bridges.add(p, batch.get(column::d{}, k), radius[first[p]], radius[second[p]], h.bridge_volume());
        } else if (!h.formed_dry) {
            ev[p] = BridgeEvent::form;
        }
    }

    // 1f. the capillary forces
    if (liquid != nullptr) evaluate_bridges(bridges, *liquid);
    auto add_capillary_force = [&](std::size_t b, Vec3& f) {  // or, where the bridge ruptures, its event
        if (bridges.get(column::ruptures{}, b) == 0.0)
            f += to_vec3(bridges.get(column::force_on_first{}, b));
        else
            ev[bridges.tag[b]] = BridgeEvent::rupture;
    };

    // 1g. each end's share written once: F = F_contact (+ F_capillary) on the first end, -F on the
    //     other (negation is exact, so the sums are those of adding F_contact and F_capillary)
    for (std::size_t k = 0, b = n_apart_bridges; k < batch.size(); ++k) {
        const std::uint32_t p = batch.tag[k];
        Vec3 f = to_vec3(batch.get(column::force_on_i{}, k));
        if (touching_wet[k]) add_capillary_force(b++, f);
        share[slot_first[p]] = {f, to_vec3(batch.get(column::torque_on_i{}, k))};
        share[slot_second[p]] = {-f, to_vec3(batch.get(column::torque_on_j{}, k))};
    }
    for (std::size_t b = 0; b < n_apart_bridges; ++b) {
        const std::uint32_t p = bridges.tag[b];
        Vec3 f = Vec3::Zero();
        add_capillary_force(b, f);
        share[slot_first[p]] = {f, Vec3::Zero()};
        share[slot_second[p]] = {-f, Vec3::Zero()};
    }
}

/// Pass 2: adds pair results to the owned particles' force and torque, partners in gid order.
void gather_pair_forces(ParticleStore& s, const NeighborList& list, PairResults& results);

/// Number of touching pairs counted once over all ranks: a pair is counted by the rank that
/// owns its lower-gid particle.
[[nodiscard]] std::size_t count_owned_contacts(const ParticleStore& s, const NeighborList& list,
                                               const std::vector<ContactHistory>& history) noexcept;

}  // namespace wetdem::physics
