#pragma once
// The contact history of a run, in one place: the histories of the pairs of the neighbour list
// (histories()[p] belongs to pair p of the last build; only pairs that have touched or held a
// bridge hold one, core/pair_histories.hpp), and its hand-over across a rebuild, keyed
// by the canonical pair (lower global id first), so a contact keeps its springs and its bridge
// whatever the particles' local indices, ranks and list positions become:
//   save_engaged(store, list)        before the rebuild: every engaged contact (ContactHistory::engaged) by key
//   records_of(i, list)           the engaged contacts of owned particle i, to travel with it
//   adopt(records)                those that arrived with particles from other ranks
//   bridged_pairs(store)          the local index pairs of the saved bridges whose two ends are here
//   take_back(store, list, owned) after the new list is built: each listed pair takes its history
//   for_each_engaged_owned        the contacts a checkpoint holds (each once over the ranks)
// No MPI: the records travel through parallel/ (migration, checkpoint redistribution).
#include "core/contact_history.hpp"
#include "core/neighbor_list.hpp"
#include "core/pair_histories.hpp"
#include "core/pair_table.hpp"
#include "core/particle_store.hpp"

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace wetdem {

/// A contact's history with its key, as it travels between ranks (parallel/records.hpp).
struct HistoryRecord {
    PairKey key;
    ContactHistory history;
};

class ContactStore {
public:
    /// History of each pair of the last list build, by pair.
    [[nodiscard]] PairHistories& histories() noexcept { return histories_; }
    [[nodiscard]] const PairHistories& histories() const noexcept { return histories_; }

    /// Before a rebuild: keeps the history of every engaged contact of the list, by key (replacing
    /// whatever was saved).
    void save_engaged(const ParticleStore& store, const NeighborList& list);
    /// The engaged contacts of particle i of the list save_engaged() saw, to travel with it (also after
    /// the ghosts have been removed from the store).
    [[nodiscard]] std::vector<HistoryRecord> records_of(std::size_t i, const NeighborList& list) const;
    /// Forgets every saved history.
    void clear_saved();
    /// Adds (or replaces) saved histories.
    void adopt(const std::vector<HistoryRecord>& records);
    /// Local index pairs of the saved bridges whose two particles are both in the store: the
    /// list must hold them whatever their distance.
    [[nodiscard]] std::vector<std::pair<std::uint32_t, std::uint32_t>> bridged_pairs(const ParticleStore& store) const;
    /// After the list was built: every pair takes its saved history (a new pair: none). Returns
    /// how many saved bridges with an owned end (a key of `owned`: the owned particles by global
    /// id) found no pair (their liquid would be lost: 0). The saved histories stay until the next
    /// save_engaged() or clear_saved(), which reuse the table's slots.
    std::size_t take_back(const ParticleStore& store, const NeighborList& list,
                          const std::unordered_map<GlobalId, std::uint32_t>& owned);
    /// fn(key, history) for each engaged contact whose lower-gid particle is owned (each contact
    /// once over the ranks), in pair order, without copying them.
    template <class Fn>
    void for_each_engaged_owned(const ParticleStore& store, const NeighborList& list, Fn&& fn) const
    {
        for (std::size_t p = 0; p < list.num_pairs(); ++p)
            if (histories_[p].engaged() && !store.is_ghost(list.first[p]))
                fn(PairKey{store.gid[list.first[p]], store.gid[list.second[p]]}, histories_[p]);
    }

private:
    PairHistories histories_;
    // The hand-over: the engaged contacts saved and adopted since the last save_engaged(), their
    // index by key, and the index of the record of each pool slot of histories_ (k_no_record
    // where it is not engaged), which keeps the keys for records_of() once the ghosts are gone.
    static constexpr std::uint32_t k_no_record = 0xffffffffu;
    std::vector<HistoryRecord> saved_;
    PairTable<std::uint32_t> saved_index_;
    std::vector<std::uint32_t> record_of_slot_;
};

}  // namespace wetdem
