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
    saved_index_.clear(engaged);
    saved_.clear();
    record_of_slot_.assign(histories_.num_held(), k_no_record);
    const std::uint32_t* slot = histories_.slots();
    for (std::size_t p = 0; p < list.num_pairs(); ++p) {
        if (!histories_[p].engaged()) continue;
        const PairKey key = key_of(p, store, list);
        record_of_slot_[slot[p]] = static_cast<std::uint32_t>(saved_.size());
        saved_index_.assign(key, static_cast<std::uint32_t>(saved_.size()));
        saved_.push_back({key, histories_[p]});
    }
}

std::vector<HistoryRecord> ContactStore::records_of(std::size_t i, const NeighborList& list) const
{
    std::vector<HistoryRecord> out;
    const std::uint32_t* slot = histories_.slots();
    for (const Incidence* e = list.incident_begin(i); e != list.incident_end(i); ++e) {
        if (!histories_.has_slot(e->pair) || record_of_slot_[slot[e->pair]] == k_no_record) continue;
        out.push_back({saved_[record_of_slot_[slot[e->pair]]].key, histories_[e->pair]});
    }
    return out;
}

void ContactStore::clear_saved()
{
    saved_index_.clear();
    saved_.clear();
    record_of_slot_.clear();
}

void ContactStore::adopt(const std::vector<HistoryRecord>& records)
{
    for (const HistoryRecord& r : records) {
        if (const std::uint32_t* known = saved_index_.find(r.key)) {
            saved_[*known].history = r.history;
            continue;
        }
        saved_index_.assign(r.key, static_cast<std::uint32_t>(saved_.size()));
        saved_.push_back(r);
    }
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> ContactStore::bridged_pairs(const ParticleStore& store) const
{
    std::unordered_map<GlobalId, std::uint32_t> local;
    for (std::size_t i = 0; i < store.size(); ++i) local[store.gid[i]] = static_cast<std::uint32_t>(i);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
    saved_index_.for_each([&](const PairKey& key, std::uint32_t r) {
        if (!saved_[r].history.wet) return;
        const auto a = local.find(key.first), b = local.find(key.second);
        if (a != local.end() && b != local.end()) out.emplace_back(a->second, b->second);
    });
    return out;
}

std::size_t ContactStore::take_back(const ParticleStore& store, const NeighborList& list,
                                    const std::unordered_map<GlobalId, std::uint32_t>& owned)
{
    // the pool is filled in pair order: the pair loop reads it front to back
    histories_.reset(list.num_pairs());
    histories_.reserve_more(saved_.size());  // at most every saved contact comes back
    std::size_t listed_bridges = 0;
    for (std::size_t p = 0; p < list.num_pairs(); ++p) {
        const std::uint32_t* r = saved_index_.find(key_of(p, store, list));
        if (r == nullptr) continue;
        histories_.append(p, saved_[*r].history);
        listed_bridges += saved_[*r].history.wet;
    }
    std::size_t saved_bridges = 0;
    for (const HistoryRecord& r : saved_)
        saved_bridges += r.history.wet && (owned.count(r.key.first) || owned.count(r.key.second));
    // the table and the records stay allocated for the next rebuild: they were alive at this
    // rebuild's peak (the neighbour-list build) all the same, and allocating them anew at each
    // rebuild faulted their pages in again (≈ 2 % of the wet drum's run)
    return saved_bridges - listed_bridges;
}

}  // namespace wetdem
