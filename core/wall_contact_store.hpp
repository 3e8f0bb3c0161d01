#pragma once
// The contact history between owned particles and the analytic walls, sparse: one WallHistory per
// wall candidate, i.e. per (owned particle, wall) pair that may touch before the next rebuild
// (within the skin of the wall) or that holds a bridge (kept whatever its distance, until it
// ruptures). A particle far from every wall has none. The candidates are listed by particle (the
// owned index of the last rebuild), then wall, which is the order the wall forces and bridges are
// summed in. The hand-over across a rebuild is keyed by (global id, wall index), as the pair
// contacts' (core/contact_store.hpp), so a wall contact keeps its springs and its bridge whatever
// the particle's local index and rank become:
//   save_engaged(store)          before the rebuild: every engaged history (ContactHistory::engaged) by key
//   records_of(i, store)         the engaged wall contacts of owned particle i, to travel with it
//   adopt(records)               those that arrived with particles from other ranks (or a checkpoint)
//   take_back(store, near, owned) after the rebuild: the candidates, each with its saved history
// The geometry (which pairs are near) is physics::find_wall_candidates'. A wall contact that is
// not engaged has the clear history of one that has never touched, so nothing else is kept.
// No MPI: the records travel through parallel/ (migration) and io/ (checkpoints).
#include "core/contact_history.hpp"
#include "core/pair_table.hpp"
#include "core/particle_store.hpp"

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace wetdem {

/// One (owned particle, wall) pair with a history: the particle's owned index and the wall's index
/// (in case order).
struct WallCandidate {
    std::uint32_t particle;
    std::uint32_t wall;
    bool operator==(const WallCandidate& o) const noexcept { return particle == o.particle && wall == o.wall; }
    /// by particle, then wall
    bool operator<(const WallCandidate& o) const noexcept { return particle != o.particle ? particle < o.particle : wall < o.wall; }
};

/// A wall contact's history with its key, as it travels between ranks and into checkpoints.
struct WallHistoryRecord {
    GlobalId particle = 0;
    std::uint32_t wall = 0;
    WallHistory history;
};

class WallContactStore {
public:
    /// The candidates of the last take_back(), by particle then wall.
    [[nodiscard]] const std::vector<WallCandidate>& candidates() const noexcept { return candidates_; }
    /// The history of each candidate, in candidate order.
    [[nodiscard]] std::vector<WallHistory>& histories() noexcept { return histories_; }
    [[nodiscard]] const std::vector<WallHistory>& histories() const noexcept { return histories_; }
    /// The history of owned particle i with wall w: a candidate's, or the clear one of a pair that
    /// is none (it is clear of the wall and holds no bridge).
    [[nodiscard]] WallHistory history_of(std::size_t i, std::uint32_t w) const noexcept;

    /// Before a rebuild: keeps every engaged history by key (replacing whatever was saved).
    /// \pre the store's owned particles are those of the last take_back()
    void save_engaged(const ParticleStore& store);
    /// The engaged wall contacts of owned particle i of the last take_back(), to travel with it.
    [[nodiscard]] std::vector<WallHistoryRecord> records_of(std::size_t i, const ParticleStore& store) const;
    /// Every engaged wall contact of the owned particles (a checkpoint's), by particle then wall.
    [[nodiscard]] std::vector<WallHistoryRecord> engaged_records(const ParticleStore& store) const;
    /// Forgets every saved history.
    void clear_saved() { saved_.clear(); }
    /// Adds (or replaces) saved histories.
    void adopt(const std::vector<WallHistoryRecord>& records);
    /// After a rebuild: the candidates are the pairs of `near` (by particle then wall, the owned
    /// indices of the store now) and every saved bridge of an owned particle (a key of `owned`:
    /// the owned particles by global id), whatever its distance; each takes its saved history (a
    /// new pair: a clear one). The saved histories stay until the next save_engaged() or
    /// clear_saved(), which reuse the table's slots.
    void take_back(const ParticleStore& store, std::vector<WallCandidate> near,
                   const std::unordered_map<GlobalId, std::uint32_t>& owned);

private:
    /// The candidates of owned particle i: [first, last) of candidates_.
    [[nodiscard]] std::pair<std::size_t, std::size_t> range_of(std::size_t i) const noexcept;

    std::vector<WallCandidate> candidates_;
    std::vector<WallHistory> histories_;
    PairTable<WallHistory> saved_;  // keyed by (global id, wall index)
};

}  // namespace wetdem
