#include "physics/liquid_migration.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace wetdem::physics {

namespace {

double pair_max_volume(const ParticleStore& s, const NeighborList& list, const LiquidBridgeParams& params,
                       std::size_t p)
{
    return bridge_max_volume(params, bridge_radius(s.radius[list.first[p]], s.radius[list.second[p]]));
}

std::uint32_t partner_of(const NeighborList& list, const Incidence& e)
{
    return e.is_first ? list.second[e.pair] : list.first[e.pair];
}

}  // namespace

void LiquidStep::begin(std::size_t n_pairs)
{
    if (stamp_.size() != n_pairs) {
        updates_.resize(n_pairs);
        stamp_.assign(n_pairs, 0);
        now_ = 0;
    }
    if (++now_ == 0) {  // wrapped around: no stamp may look current
        std::fill(stamp_.begin(), stamp_.end(), 0);
        now_ = 1;
    }
    touched_.clear();
}

BridgeUpdate& LiquidStep::touch(std::uint32_t p, const ContactHistory& h)
{
    if (stamp_[p] != now_) {
        stamp_[p] = now_;
        updates_[p].end[0] = {h.share_first, 0.0, false};
        updates_[p].end[1] = {h.share_second, 0.0, false};
        touched_.push_back(p);
    }
    return updates_[p];
}

namespace {

/// The owned ends of the given pairs, each once, in storage order.
std::vector<std::uint32_t> owned_ends(const ParticleStore& s, const NeighborList& list,
                                      const std::vector<std::uint32_t>& pairs)
{
    std::vector<std::uint32_t> ends;
    for (const std::uint32_t p : pairs)
        for (const std::uint32_t i : {list.first[p], list.second[p]})
            if (!s.is_ghost(i)) ends.push_back(i);
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    return ends;
}

}  // namespace

void apply_local_liquid_events(ParticleStore& s, const NeighborList& list, const std::vector<BridgeEvent>& events,
                               const LiquidBridgeParams& params, const PairHistories& history,
                               LiquidStep& step)
{
    const std::vector<double>& film_start = step.film_start;
    // Events are rare: skip 8 event-free pairs at a time (BridgeEvent::none is 0).
    static_assert(sizeof(BridgeEvent) == 1 && static_cast<int>(BridgeEvent::none) == 0);
    const std::uint32_t n_pairs = static_cast<std::uint32_t>(list.num_pairs());
    std::uint32_t p = 0;
    for (; p + 8 <= n_pairs; p += 8) {
        std::uint64_t word;
        std::memcpy(&word, events.data() + p, sizeof word);
        if (word == 0) continue;
        for (std::uint32_t q = p; q < p + 8; ++q)
            if (events[q] != BridgeEvent::none) step.touch(q, history[q]);
    }
    for (; p < n_pairs; ++p)
        if (events[p] != BridgeEvent::none) step.touch(p, history[p]);
    for (const std::uint32_t i : owned_ends(s, list, step.touched_pairs())) {
        const Incidence* begin = list.incident_begin(i);
        const Incidence* end = list.incident_end(i);
        // Formation: draw from the film, partners in id order, never below zero.
        double film = film_start[i];
        for (const Incidence* e = begin; e != end; ++e) {
            if (events[e->pair] != BridgeEvent::form) continue;
            BridgeOffer& mine = step.touch(e->pair, history[e->pair]).end[e->is_first ? 0 : 1];
            mine.changed = true;
            if (!step.bridges_between(s.species[i], s.species[partner_of(list, *e)])) continue;
            const double available = film_start[i] + film_start[partner_of(list, *e)];
            if (available <= params.v_min) continue;
            const double v_max = pair_max_volume(s, list, params, e->pair);
            const double want = available <= v_max ? film_start[i] : film_start[i] * (v_max / available);
            mine.share = std::min(want, film);
            film -= mine.share;
        }
        // Rupture: half of each ruptured bridge, in partner order, to the surviving bridges and the film.
        for (const Incidence* e = begin; e != end; ++e) {
            if (events[e->pair] != BridgeEvent::rupture) continue;
            const double half = 0.5 * history[e->pair].bridge_volume();
            std::size_t receivers = 0;
            for (const Incidence* q = begin; q != end; ++q)
                receivers += history[q->pair].wet && events[q->pair] != BridgeEvent::rupture;
            if (receivers == 0 || params.distribution <= 0.0) {
                film += half;
                continue;
            }
            const double spread = params.distribution * half;
            const double each = spread / static_cast<double>(receivers);
            for (const Incidence* q = begin; q != end; ++q) {
                if (!history[q->pair].wet || events[q->pair] == BridgeEvent::rupture) continue;
                BridgeOffer& mine = step.touch(q->pair, history[q->pair]).end[q->is_first ? 0 : 1];
                mine.share += each;
                mine.added += each;
                mine.changed = true;
            }
            film += half - spread;
        }
        s.film[i] = film;
    }
}

void resolve_bridges(ParticleStore& s, const NeighborList& list, const std::vector<BridgeEvent>& events,
                     const LiquidBridgeParams& params, PairHistories& history, LiquidStep& step)
{
    // Per pair, the same arithmetic on every rank that holds it. `added` is reused to hold the
    // excess each end takes back into its film.
    const std::vector<double>& film_start = step.film_start;
    for (const std::uint32_t p : step.touched_pairs()) {
        ContactHistory& h = history.claim(p);  // it has a slot: it touches or is bridged
        BridgeOffer* end = step.touch(p, h).end;
        if (events[p] == BridgeEvent::rupture) {
            h.share_first = h.share_second = 0.0;
            h.wet = false;
            end[0].added = end[1].added = 0.0;
            continue;
        }
        if (events[p] == BridgeEvent::form) {
            const double available = film_start[list.first[p]] + film_start[list.second[p]];
            const bool wet = available > params.v_min && end[0].share + end[1].share > 0.0;
            h.share_first = wet ? end[0].share : 0.0;
            h.share_second = wet ? end[1].share : 0.0;
            h.wet = wet;
            h.formed_dry = !wet;
            end[0].added = end[1].added = 0.0;
            continue;
        }
        const BridgeExcess excess = split_bridge_excess(end[0].share, end[1].share, end[0].added, end[1].added,
                                                        pair_max_volume(s, list, params, p));
        h.share_first = end[0].share - excess.first;
        h.share_second = end[1].share - excess.second;
        end[0].added = excess.first;
        end[1].added = excess.second;
    }
    // Excess back to the owned films, partners in id order.
    for (const std::uint32_t i : owned_ends(s, list, step.touched_pairs()))
        for (const Incidence* e = list.incident_begin(i); e != list.incident_end(i); ++e) {
            if (!step.touched(e->pair)) continue;
            const double excess = step[e->pair].end[e->is_first ? 0 : 1].added;
            if (excess > 0.0) s.film[i] += excess;
        }
}

LiquidTally tally_liquid(const ParticleStore& s, const NeighborList& list, const PairHistories& history,
                         const WallContactStore& walls) noexcept
{
    LiquidTally t;
    for (std::size_t i = 0; i < s.num_owned(); ++i) t.film += s.film[i];
    for (const WallHistory& w : walls.histories()) {  // by particle, then wall
        t.wall_bridges += w.share_first;
        if (w.wet) ++t.wall_bridge_count;
    }
    for (std::size_t p = 0; p < list.num_pairs(); ++p) {
        const bool first_owned = !s.is_ghost(list.first[p]);
        if (first_owned) t.bridges += history[p].share_first;
        if (!s.is_ghost(list.second[p])) t.bridges += history[p].share_second;
        if (first_owned && history[p].wet) ++t.bridge_count;
    }
    return t;
}

ParticleLiquid liquid_per_particle(const ParticleStore& s, const NeighborList& list, const PairHistories& history,
                                   const WallContactStore& walls)
{
    ParticleLiquid out;
    out.liquid.assign(s.film.begin(), s.film.begin() + static_cast<std::ptrdiff_t>(s.num_owned()));
    out.bridges.assign(s.num_owned(), 0);
    out.own = out.liquid;
    for (std::size_t i = 0; i < s.num_owned(); ++i) {
        for (const Incidence* e = list.incident_begin(i); e != list.incident_end(i); ++e) {
            const ContactHistory& h = history[e->pair];
            if (!h.wet) continue;
            out.liquid[i] += 0.5 * h.bridge_volume();
            out.own[i] += e->is_first != 0 ? h.share_first : h.share_second;
            ++out.bridges[i];
        }
    }
    // after its particle-particle bridges, each particle's wall bridges in wall order
    for (std::size_t k = 0; k < walls.candidates().size(); ++k) {
        const std::uint32_t i = walls.candidates()[k].particle;
        out.liquid[i] += walls.histories()[k].share_first;
        out.own[i] += walls.histories()[k].share_first;
    }
    return out;
}

}  // namespace wetdem::physics
