#pragma once
// Particle-particle forces over a half neighbour list, in two passes:
//  1. evaluate: every listed pair, in canonical orientation (i = lower gid), from bit-identical
//     inputs, so an owned-ghost pair gives the same bits on both ranks that see it; the result
//     goes to the pair's slot, the contact history is updated in place. With liquid, the
//     capillary force of the bridge (volume as at the start of the step), and its viscous force
//     when the liquid has a viscosity (physics/viscous_bridge.hpp), are added outside the
//     contact law, and the pair is flagged for the liquid events of the step (formation on a new
//     contact, rupture beyond the rupture distance).
//  2. gather: each owned particle adds the results of its incident pairs in the order of the
//     partners' global ids (+f for the lower-gid end, -f for the other; negation is exact).
// The sum, and with it the trajectory, is then the same on any number of ranks. Pass 1 writes
// each end's share (force and torque on that particle) into the pair's two share lines, which
// sit at its history slot (core/pair_histories.hpp: only pairs that have touched or held a
// bridge have one), so the shares take room only for those pairs and are written front to back.
// Each incidence entry names the share line pass 2 adds for it: its pair's while the pair exerts
// a force, else line 0, which holds zeros (adding +0 changes no sum). An entry's line changes
// only when its pair starts or stops exerting.
// Parameters come per species pair (physics/species_pairs.hpp): a block of pairs looks up each
// pair's row by the two particles' species; a run of one species passes its one set (no lookup).
#include "core/cell_grid.hpp"
#include "core/contact_history.hpp"
#include "core/neighbor_list.hpp"
#include "core/pair_histories.hpp"
#include "core/particle_store.hpp"
#include "physics/bridge_batch.hpp"
#include "physics/contact_batch.hpp"
#include "physics/contact_law.hpp"
#include "physics/liquid_bridge.hpp"
#include "physics/species_pairs.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

namespace wetdem::physics {

/// A pair's force and torque on one of its particles.
struct PairShare {
    Vec3 force = Vec3::Zero();   ///< N
    Vec3 torque = Vec3::Zero();  ///< N m
};

/// Pairs are staged and evaluated in blocks of this many, so that a block's columns stay in the
/// first cache levels between staging, the law and the write-back.
constexpr std::size_t k_pair_block = 256;
/// How many pairs ahead the staging loops prefetch a pair's history.
constexpr std::size_t k_prefetch_ahead = 8;

/// What pass 1 leaves for pass 2, and the scratch space of pass 1.
struct PairResults {
    /// Line 0: zeros. Lines 1 + 2 s and 2 + 2 s: the shares on the first and the second end of
    /// the pair with history slot s (PairHistories), written while the pair exerts a force.
    std::vector<PairShare> share;
    /// One per incidence entry of the list (and the dump slot last): the line of `share` that
    /// holds the share of the entry's pair on the entry's particle, 0 while the pair exerts none.
    std::vector<std::uint32_t> entry_share;
    std::vector<std::uint8_t> exerts_force;    ///< per pair, 1: it exerts a force this step (touching or bridged)
    std::vector<std::uint8_t> exerted_before;  ///< exerts_force of the previous call (same list build)
    /// 0 only for a pair known not to be engaged (ContactHistory::engaged) at the end of the last
    /// call: its history is clear and pass 1 need not read it. Recomputed from the history when
    /// the list is rebuilt. It stays valid because between two calls a pair can only gain a
    /// bridge while it touches (the liquid events).
    std::vector<std::uint8_t> may_be_engaged;
    /// The list build that entry_share, exerts_force and may_be_engaged belong to (all three are
    /// set up again when the list is rebuilt).
    std::uint64_t list_build = ~std::uint64_t{0};
    std::vector<std::uint32_t> touching_pairs;  ///< this step's touching pairs
    std::vector<std::uint32_t> apart_engaged;   ///< this step's apart pairs that may be engaged, then the bridged ones
    ContactBatch touching;                      ///< one block of touching pairs
    BridgeBatch bridged;                        ///< one block of bridged pairs (liquid runs)

    /// Force of pair p on its lower-gid particle in the last call, N (`history`: the pairs' histories then).
    [[nodiscard]] Vec3 force_on_first(const NeighborList& list, const PairHistories& history, std::size_t p) const noexcept
    {
        if (exerts_force.size() != list.num_pairs() || exerts_force[p] == 0) return Vec3::Zero();
        return share[first_line(history.slots()[p])].force;
    }
    /// The share lines of the pair with history slot s: first end, then second end (the next line).
    [[nodiscard]] static std::uint32_t first_line(std::uint32_t s) noexcept { return 1 + 2 * s; }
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

namespace pair_pass {

/// What pass 1 reads and writes, as raw pointers (no vector reloads inside the loops).
struct Arrays {
    const std::uint32_t* first;
    const std::uint32_t* second;
    const Vec3* x;
    const Vec3* v;
    const Vec3* omega;
    const double* radius;
    const double* mass;
    const std::uint8_t* species;
    const CellGrid* grid;
    bool periodic;
    const std::uint32_t* hist_slot;  ///< per pair: its slot in `hist` (PairHistories)
    ContactHistory* hist;            ///< the histories held; set once every touching pair has a slot
    PairShare* share;                ///< the share lines (PairResults::share), set with hist
    BridgeEvent* events;

    /// The history of pair p. \pre p has a slot (it touches, or may be engaged)
    [[nodiscard]] ContactHistory& history(std::uint32_t p) const noexcept { return hist[hist_slot[p]]; }
    /// Asks for pair p's history to be brought into the cache (the loops over the touching and
    /// the bridged pairs read it a few pairs later: it is spread over the whole pool).
    void prefetch_history(std::uint32_t p) const noexcept
    {
        const char* h = reinterpret_cast<const char*>(hist + hist_slot[p]);
        __builtin_prefetch(h);
        __builtin_prefetch(h + sizeof(ContactHistory) - 1);
    }
    /// x_first - x_second of pair p (minimum image), m.
    [[nodiscard]] Vec3 separation(std::uint32_t p) const noexcept
    {
        const Vec3 d = x[first[p]] - x[second[p]];
        return periodic ? grid->minimum_image(d) : d;
    }
    /// Writes pair p's shares: f and torque_first on the first end, -f and torque_second on the other.
    void put_shares(std::uint32_t p, const Vec3& f, const Vec3& torque_first, const Vec3& torque_second) const noexcept
    {
        PairShare* const line = share + PairResults::first_line(hist_slot[p]);
        line[0] = {f, torque_first};
        line[1] = {-f, torque_second};
    }
};

/// 1a, pairs [begin, end): the touching ones appended to touching[n_touching...] (their
/// exerts_force and may_be_engaged set), the apart ones that may be engaged to apart[n_apart...].
/// Without branches: most listed pairs are apart, dry and clear, and only pass through.
inline void classify(const Arrays& a, std::size_t begin, std::size_t end, std::uint8_t* __restrict exerts_force,
                     std::uint8_t* __restrict may_be_engaged, std::uint32_t* __restrict touching, std::size_t& n_touching,
                     std::uint32_t* __restrict apart, std::size_t& n_apart) noexcept
{
    const std::uint32_t* __restrict const first = a.first;
    const std::uint32_t* __restrict const second = a.second;
    const Vec3* __restrict const x = a.x;
    const double* __restrict const radius = a.radius;
    std::size_t n_t = n_touching, n_a = n_apart;
    for (std::size_t p = begin; p < end; ++p) {
        const std::uint32_t i = first[p], j = second[p];
        Vec3 d = x[i] - x[j];
        if (a.periodic) d = a.grid->minimum_image(d);
        const double reach = radius[i] + radius[j];
        const bool is_touching = d.squaredNorm() < reach * reach;
        touching[n_t] = static_cast<std::uint32_t>(p);
        apart[n_a] = static_cast<std::uint32_t>(p);
        n_t += static_cast<std::size_t>(is_touching);
        n_a += static_cast<std::size_t>(!is_touching & (may_be_engaged[p] != 0));
        exerts_force[p] = static_cast<std::uint8_t>(is_touching);
        may_be_engaged[p] = static_cast<std::uint8_t>(may_be_engaged[p] | static_cast<std::uint8_t>(is_touching));
    }
    n_touching = n_t;
    n_apart = n_a;
}

/// Adds bridge b's force (capillary, plus viscous if any) to f, or, where the bridge ruptures, records its event.
inline void add_capillary_force(const BridgeBatch& bridges, std::size_t b, BridgeEvent* events, Vec3& f) noexcept
{
    if (bridges.get(column::ruptures{}, b) == 0.0)
        f += to_vec3(bridges.get(column::force_on_first{}, b));
    else
        events[bridges.tag[b]] = BridgeEvent::rupture;
}

/// The capillary forces of a block of bridges: one set of parameters, or each bridge's species
/// pair's (rows[k]).
inline void evaluate_bridge_block(BridgeBatch& bridges, const BridgeParamsTable& liquid, const PairRow* rows) noexcept
{
    with_block_params(liquid.values, rows, [&](auto params_of) { evaluate_bridges_with(bridges, params_of, liquid.viscous); });
}

/// 1c, one block of touching pairs: staged, the law, the springs back to the histories, the
/// bridges of the block, then each end's share written once: F = F_contact (+ F_capillary) on
/// the first end, -F on the other (negation is exact, so the sums are those of adding F_contact
/// and F_capillary). A touching pair without a bridge that did not form dry gets a formation event.
/// With several species each pair takes the parameters of its species pair (rows staged here).
template <class Law>
void touching_block(const Arrays& a, const std::uint32_t* pairs, std::size_t count,
                    const SpeciesPairTable<typename Law::Params>& params,
                    const BridgeParamsTable* liquid, double dt, ContactBatch& batch,
                    BridgeBatch& bridges)
{
    const bool one_species = params.single();
    PairRow rows[k_pair_block], bridge_rows[k_pair_block];
    batch.clear(k_pair_block);
    for (std::size_t k = 0; k < count; ++k) {
        const std::uint32_t p = pairs[k], i = a.first[p], j = a.second[p];
        const ContactHistory& h = a.history(p);
        if (k + k_prefetch_ahead < count) a.prefetch_history(pairs[k + k_prefetch_ahead]);
        if (!one_species) rows[k] = params.row(a.species[i], a.species[j]);
        batch.push(p);
        batch.put(column::d{}, k, to_lane(a.separation(p)));
        batch.stage(k, to_lane(Vec3(a.v[i] - a.v[j])), to_lane(a.omega[i]), to_lane(a.omega[j]), a.radius[i], a.radius[j],
                    a.mass[i], a.mass[j], to_lane(h.tangential_spring), to_lane(h.rolling_spring));
    }
    with_block_params(params.values, rows, [&](auto params_of) { evaluate_contacts<Law>(batch, params_of, dt); });
    std::uint8_t wet[k_pair_block];
    bridges.clear(liquid != nullptr ? k_pair_block : 0);
    for (std::size_t k = 0; k < count; ++k) {
        const std::uint32_t p = pairs[k];
        ContactHistory& h = a.history(p);
        h.tangential_spring = to_vec3(batch.get(column::tangential_spring{}, k));
        h.rolling_spring = to_vec3(batch.get(column::rolling_spring{}, k));
        h.touching = true;
        wet[k] = liquid != nullptr && h.wet;
        if (wet[k]) {
            if (!one_species) bridge_rows[bridges.size()] = rows[k];
            bridges.add(p, batch.get(column::d{}, k), batch.get(column::dv{}, k), a.radius[a.first[p]],
                        a.radius[a.second[p]], h.bridge_volume());
        } else if (liquid != nullptr && !h.formed_dry)  // touching, no bridge
            a.events[p] = BridgeEvent::form;
    }
    if (bridges.size() != 0) evaluate_bridge_block(bridges, *liquid, bridge_rows);
    for (std::size_t k = 0, b = 0; k < count; ++k) {
        Vec3 f = to_vec3(batch.get(column::force_on_i{}, k));
        if (wet[k]) add_capillary_force(bridges, b++, a.events, f);
        a.put_shares(pairs[k], f, to_vec3(batch.get(column::torque_on_i{}, k)), to_vec3(batch.get(column::torque_on_j{}, k)));
    }
}

/// 1d, one block of bridged pairs that are apart: the capillary force (and the viscous one, if
/// any) alone (zero where the bridge ruptures, which records its event).
inline void apart_bridge_block(const Arrays& a, const std::uint32_t* pairs, std::size_t count,
                               const BridgeParamsTable& liquid, BridgeBatch& bridges)
{
    PairRow rows[k_pair_block];
    bridges.clear(k_pair_block);
    const bool viscous = liquid.viscous;
    for (std::size_t k = 0; k < count; ++k) {
        const std::uint32_t p = pairs[k], i = a.first[p], j = a.second[p];
        if (k + k_prefetch_ahead < count) a.prefetch_history(pairs[k + k_prefetch_ahead]);
        if (!liquid.single()) rows[k] = liquid.row(a.species[i], a.species[j]);
        const Lane3<double> dv = viscous ? to_lane(Vec3(a.v[i] - a.v[j])) : Lane3<double>{0.0, 0.0, 0.0};
        bridges.add(p, to_lane(a.separation(p)), dv, a.radius[i], a.radius[j], a.history(p).bridge_volume());
    }
    evaluate_bridge_block(bridges, liquid, rows);
    for (std::size_t k = 0; k < count; ++k) {
        Vec3 f = Vec3::Zero();
        add_capillary_force(bridges, k, a.events, f);
        a.put_shares(pairs[k], f, Vec3::Zero(), Vec3::Zero());
    }
}

}  // namespace pair_pass

/// Pass 1. `params`: the contact law's parameters per species pair; `liquid`: the bridges' per
/// species pair (physics/species_pairs.hpp), nullptr for a dry run. Touching pairs are staged and evaluated in blocks
/// (physics/contact_batch.hpp). Between two calls with the same list build the history may
/// change only by the liquid events (see PairResults::may_be_engaged). `between` runs once the
/// pairs of two owned particles are classified and before any ghost is read (the ghosts' halo
/// update can finish there).
/// Every touching pair is given a history slot (PairHistories::claim) before the blocks run.
/// \pre history.size() == list.num_pairs()  \post results and events sized num_pairs
template <class Law>
void evaluate_pairs(const ParticleStore& s, const NeighborList& list, const CellGrid& grid,
                    const SpeciesPairTable<typename Law::Params>& params,
                    const BridgeParamsTable* liquid, double dt,
                    PairHistories& history, PairResults& results, std::vector<BridgeEvent>& events,
                    const std::function<void()>& between = {})
{
    static_assert(is_contact_law<Law>::value, "not a contact law");
    const std::size_t n_pairs = list.num_pairs();
    if (results.list_build != list.build_count() || results.entry_share.size() != list.incidence.size() + 1 ||
        results.may_be_engaged.size() != n_pairs) {
        results.entry_share.assign(list.incidence.size() + 1, 0);
        results.share.assign(1, PairShare{});
        results.exerts_force.assign(n_pairs, 0);
        results.may_be_engaged.resize(n_pairs);
        for (std::size_t p = 0; p < n_pairs; ++p) results.may_be_engaged[p] = history[p].engaged();
        results.list_build = list.build_count();
    }
    std::swap(results.exerts_force, results.exerted_before);
    results.exerts_force.resize(n_pairs);
    events.assign(n_pairs, BridgeEvent::none);
    results.touching_pairs.resize(n_pairs);
    results.apart_engaged.resize(n_pairs);
    pair_pass::Arrays a{list.first.data(), list.second.data(), s.x.data(),      s.v.data(),
                        s.omega.data(),    s.radius.data(), s.mass.data(),   s.species.data(),
                        &grid,             grid.any_periodic(), history.slots(), nullptr,
                        nullptr,           events.data()};
    std::uint8_t* const exerts_force = results.exerts_force.data();
    std::uint8_t* const may_be_engaged = results.may_be_engaged.data();
    std::uint32_t* const touching = results.touching_pairs.data();
    std::uint32_t* const apart = results.apart_engaged.data();

    // 1a. the pairs of two owned particles, then (after `between`, e.g. the ghosts' update) the others
    std::size_t n_touching = 0, n_apart = 0;
    pair_pass::classify(a, 0, list.num_local_pairs(), exerts_force, may_be_engaged, touching, n_touching, apart, n_apart);
    if (between) between();
    pair_pass::classify(a, list.num_local_pairs(), n_pairs, exerts_force, may_be_engaged, touching, n_touching, apart, n_apart);

    // every touching pair gets a history slot (a pair that may be engaged has one already), and
    // with it its share lines
    std::size_t claims = 0;
    for (std::size_t c = 0; c < n_touching; ++c) claims += !history.has_slot(touching[c]);
    if (claims != 0) {
        history.reserve_more(claims);
        for (std::size_t c = 0; c < n_touching; ++c)
            if (!history.has_slot(touching[c])) history.claim(touching[c]);
    }
    a.hist = history.pool();
    const std::size_t lines = PairResults::first_line(static_cast<std::uint32_t>(history.num_held()));
    if (lines > results.share.capacity()) results.share.reserve(lines + lines / 4);  // as the pool: a quarter to spare
    results.share.resize(lines);
    a.share = results.share.data();

    // 1b. the contacts of the apart pairs that may be engaged open; the bridged ones kept
    std::size_t n_bridged_apart = 0;
    for (std::size_t c = 0; c < n_apart; ++c) {
        const std::uint32_t p = apart[c];
        ContactHistory& h = a.history(p);
        if (h.touching || h.formed_dry) open_contact(h);
        may_be_engaged[p] = h.wet;
        exerts_force[p] = h.wet;  // apart, bridged
        apart[n_bridged_apart] = p;
        n_bridged_apart += h.wet;
    }
    // the entries of the pairs that start exerting a force name their share lines, those of the
    // pairs that stop name line 0 (zeros)
    const std::uint8_t* const exerted_before = results.exerted_before.data();
    std::uint32_t* const entry_share = results.entry_share.data();
    for (std::size_t p = 0; p < n_pairs; ++p) {
        if (exerted_before[p] == exerts_force[p]) continue;
        const std::uint32_t line = exerts_force[p] != 0 ? PairResults::first_line(a.hist_slot[p]) : 0;
        entry_share[list.slot_first[p]] = line;
        entry_share[list.slot_second[p]] = line == 0 ? 0 : line + 1;
    }

    // 1c. the touching pairs, block by block
    for (std::size_t k = 0; k < n_touching; k += k_pair_block)
        pair_pass::touching_block<Law>(a, touching + k, std::min(k_pair_block, n_touching - k), params, liquid, dt,
                                       results.touching, results.bridged);
    // 1d. the bridged pairs that are apart (a run without liquid has none; zeros kept all the same)
    for (std::size_t k = 0; k < n_bridged_apart; k += k_pair_block) {
        const std::size_t count = std::min(k_pair_block, n_bridged_apart - k);
        if (liquid != nullptr)
            pair_pass::apart_bridge_block(a, apart + k, count, *liquid, results.bridged);
        else
            for (std::size_t c = 0; c < count; ++c) a.put_shares(apart[k + c], Vec3::Zero(), Vec3::Zero(), Vec3::Zero());
    }
}

/// Pass 2: adds pair results to the owned particles' force and torque, partners in gid order.
void gather_pair_forces(ParticleStore& s, const NeighborList& list, PairResults& results);

/// Number of touching pairs counted once over all ranks: a pair is counted by the rank that
/// owns its lower-gid particle.
[[nodiscard]] std::size_t count_owned_contacts(const ParticleStore& s, const NeighborList& list,
                                               const PairHistories& history) noexcept;

}  // namespace wetdem::physics
