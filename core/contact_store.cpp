#include "core/contact_store.hpp"

#include "core/keyed_random.hpp"

namespace wetdem {

namespace {

PairKey key_of(std::size_t p, const ParticleStore& store, const NeighborList& list)
{
    return {store.gid[list.first[p]], store.gid[list.second[p]]};
}

}  // namespace

void ContactStore::save_engaged(const ParticleStore& store, const NeighborList& list)
{
    // the table is sized for the engaged contacts (≈ 40 % of the listed pairs in a dense bed),
    // not for every listed pair; migration's adoptions grow it if need be
    std::size_t engaged = 0;
    for (std::size_t p = 0; p < list.num_pairs(); ++p) engaged += histories_[p].engaged() ? 1 : 0;
    saved_.clear(engaged);
    keys_.resize(list.num_pairs());
    for (std::size_t p = 0; p < list.num_pairs(); ++p) {
        keys_[p] = key_of(p, store, list);
        if (histories_[p].engaged()) saved_.assign(keys_[p], histories_[p]);
    }
}

std::vector<HistoryRecord> ContactStore::records_of(std::size_t i, const NeighborList& list) const
{
    std::vector<HistoryRecord> out;
    for (const Incidence* e = list.incident_begin(i); e != list.incident_end(i); ++e)
        if (histories_[e->pair].engaged()) out.push_back({keys_[e->pair], histories_[e->pair]});
    return out;
}

void ContactStore::adopt(const std::vector<HistoryRecord>& records)
{
    for (const HistoryRecord& r : records) saved_.assign(r.key, r.history);
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> ContactStore::bridged_pairs(const ParticleStore& store) const
{
    std::unordered_map<GlobalId, std::uint32_t> local;
    for (std::size_t i = 0; i < store.size(); ++i) local[store.gid[i]] = static_cast<std::uint32_t>(i);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
    saved_.for_each([&](const PairKey& key, const ContactHistory& h) {
        if (!h.wet) return;
        const auto a = local.find(key.first), b = local.find(key.second);
        if (a != local.end() && b != local.end()) out.emplace_back(a->second, b->second);
    });
    return out;
}

std::size_t ContactStore::take_back(const ParticleStore& store, const NeighborList& list,
                                    const std::unordered_map<GlobalId, std::uint32_t>& owned)
{
    histories_.assign(list.num_pairs(), ContactHistory{});
    std::size_t listed_bridges = 0;
    for (std::size_t p = 0; p < list.num_pairs(); ++p) {
        const ContactHistory* saved = saved_.find(key_of(p, store, list));
        if (saved == nullptr) continue;
        histories_[p] = *saved;
        listed_bridges += saved->wet;
    }
    std::size_t saved_bridges = 0;
    saved_.for_each([&](const PairKey& key, const ContactHistory& h) {
        saved_bridges += h.wet && (owned.count(key.first) || owned.count(key.second));
    });
    // the table and the keys stay allocated for the next rebuild: they were alive at this
    // rebuild's peak (the neighbour-list build) all the same, and allocating them anew at each
    // rebuild faulted their pages in again (≈ 2 % of the wet drum's run)
    return saved_bridges - listed_bridges;
}

std::vector<HistoryRecord> ContactStore::engaged_owned(const ParticleStore& store, const NeighborList& list) const
{
    std::vector<HistoryRecord> out;
    for (std::size_t p = 0; p < list.num_pairs(); ++p)
        if (histories_[p].engaged() && !store.is_ghost(list.first[p])) out.push_back({key_of(p, store, list), histories_[p]});
    return out;
}

}  // namespace wetdem
