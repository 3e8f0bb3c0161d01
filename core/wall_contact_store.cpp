#include "core/wall_contact_store.hpp"

#include <algorithm>

namespace wetdem {

namespace {

/// The key of a wall contact in the saved table: (the particle's global id, the wall's index).
PairKey wall_key(GlobalId particle, std::uint32_t wall) noexcept { return {particle, wall}; }

}  // namespace

std::pair<std::size_t, std::size_t> WallContactStore::range_of(std::size_t i) const noexcept
{
    const auto particle = static_cast<std::uint32_t>(i);
    const auto first = std::lower_bound(candidates_.begin(), candidates_.end(), WallCandidate{particle, 0});
    auto last = first;
    while (last != candidates_.end() && last->particle == particle) ++last;
    return {static_cast<std::size_t>(first - candidates_.begin()), static_cast<std::size_t>(last - candidates_.begin())};
}

WallHistory WallContactStore::history_of(std::size_t i, std::uint32_t w) const noexcept
{
    const auto [first, last] = range_of(i);
    for (std::size_t k = first; k < last; ++k)
        if (candidates_[k].wall == w) return histories_[k];
    return WallHistory{};
}

void WallContactStore::save_engaged(const ParticleStore& store)
{
    std::size_t engaged = 0;
    for (const WallHistory& h : histories_) engaged += h.engaged() ? 1 : 0;
    saved_.clear(engaged);
    for (std::size_t k = 0; k < candidates_.size(); ++k)
        if (histories_[k].engaged()) saved_.assign(wall_key(store.gid[candidates_[k].particle], candidates_[k].wall), histories_[k]);
}

std::vector<WallHistoryRecord> WallContactStore::records_of(std::size_t i, const ParticleStore& store) const
{
    std::vector<WallHistoryRecord> out;
    const auto [first, last] = range_of(i);
    for (std::size_t k = first; k < last; ++k)
        if (histories_[k].engaged()) out.push_back({store.gid[i], candidates_[k].wall, histories_[k]});
    return out;
}

std::vector<WallHistoryRecord> WallContactStore::engaged_records(const ParticleStore& store) const
{
    std::vector<WallHistoryRecord> out;
    for (std::size_t k = 0; k < candidates_.size(); ++k)
        if (histories_[k].engaged()) out.push_back({store.gid[candidates_[k].particle], candidates_[k].wall, histories_[k]});
    return out;
}

void WallContactStore::adopt(const std::vector<WallHistoryRecord>& records)
{
    for (const WallHistoryRecord& r : records) saved_.assign(wall_key(r.particle, r.wall), r.history);
}

void WallContactStore::take_back(const ParticleStore& store, std::vector<WallCandidate> near,
                                 const std::unordered_map<GlobalId, std::uint32_t>& owned)
{
    // a bridge stays a candidate until it ruptures, which may be beyond the skin
    std::vector<WallCandidate> bridged;
    saved_.for_each([&](const PairKey& key, const WallHistory& h) {
        if (!h.wet) return;
        if (const auto it = owned.find(key.first); it != owned.end())
            bridged.push_back({it->second, static_cast<std::uint32_t>(key.second)});
    });
    candidates_ = std::move(near);
    if (!bridged.empty()) {
        std::sort(bridged.begin(), bridged.end());
        const auto near_end = static_cast<std::ptrdiff_t>(candidates_.size());
        candidates_.insert(candidates_.end(), bridged.begin(), bridged.end());
        std::inplace_merge(candidates_.begin(), candidates_.begin() + near_end, candidates_.end());
        candidates_.erase(std::unique(candidates_.begin(), candidates_.end()), candidates_.end());
    }
    histories_.assign(candidates_.size(), WallHistory{});
    if (saved_.size() == 0) return;
    for (std::size_t k = 0; k < candidates_.size(); ++k)
        if (const WallHistory* saved = saved_.find(wall_key(store.gid[candidates_[k].particle], candidates_[k].wall)))
            histories_[k] = *saved;
}

}  // namespace wetdem
