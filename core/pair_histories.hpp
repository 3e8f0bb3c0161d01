#pragma once
// The contact histories of the pairs of one neighbour-list build, stored only where a pair has
// one: each listed pair p has a slot index (4 B), and only pairs that have touched or held a
// bridge since the build own a ContactHistory (72 B) in a pool. A pair without a slot has the
// clear history of a pair that has never touched, and reads as ContactHistory{}.
//
// In a dense bed about 40 % of the listed pairs touch, so the pool holds fewer than half as many
// histories as the list has pairs (a history for every listed pair cost 72 B per pair). Slots
// are claimed when a pair first touches in a list build (physics/pair_forces.hpp), or when its
// history is handed over at a rebuild (core/contact_store.hpp), which fills the pool in pair
// order so that the pair loop reads it front to back. A pair whose contact opens keeps its slot,
// cleared, until the next rebuild.
#include "core/contact_history.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wetdem {

class PairHistories {
public:
    /// The slot index of a pair that has none.
    static constexpr std::uint32_t k_no_slot = 0xffffffffu;

    PairHistories() = default;
    /// `num_pairs` pairs, none with a history.
    explicit PairHistories(std::size_t num_pairs) { reset(num_pairs); }

    /// `num_pairs` pairs, none with a history (the arrays keep their capacity).
    void reset(std::size_t num_pairs)
    {
        slot_.assign(num_pairs, k_no_slot);
        pool_.clear();
    }
    /// Number of pairs.
    [[nodiscard]] std::size_t size() const noexcept { return slot_.size(); }
    /// Number of histories held (pairs with a slot).
    [[nodiscard]] std::size_t num_held() const noexcept { return pool_.size(); }

    /// The history of pair p (the clear history if it has no slot).
    [[nodiscard]] const ContactHistory& operator[](std::size_t p) const noexcept
    {
        return slot_[p] == k_no_slot ? clear_history() : pool_[slot_[p]];
    }
    [[nodiscard]] bool has_slot(std::size_t p) const noexcept { return slot_[p] != k_no_slot; }
    /// The history of pair p, given a (clear) slot first if it has none. References into the
    /// pool stay valid until the next claim of a new slot.
    ContactHistory& claim(std::size_t p)
    {
        if (slot_[p] == k_no_slot) {
            slot_[p] = static_cast<std::uint32_t>(pool_.size());
            pool_.emplace_back();
        }
        return pool_[slot_[p]];
    }
    /// Makes room for `more` slots to be claimed, with a quarter to spare (not the doubling of
    /// one claim at a time, which could leave the pool twice the size it needs).
    void reserve_more(std::size_t more)
    {
        const std::size_t need = pool_.size() + more;
        if (need > pool_.capacity()) pool_.reserve(need + need / 4);
    }
    /// Pair p takes `history` (a slot of its own appended). \pre p has no slot
    void append(std::size_t p, const ContactHistory& history)
    {
        slot_[p] = static_cast<std::uint32_t>(pool_.size());
        pool_.push_back(history);
    }

    /// Raw arrays for the pair loop: slot index per pair, and the pool they index.
    [[nodiscard]] const std::uint32_t* slots() const noexcept { return slot_.data(); }
    [[nodiscard]] ContactHistory* pool() noexcept { return pool_.data(); }
    [[nodiscard]] const ContactHistory* pool() const noexcept { return pool_.data(); }

private:
    static const ContactHistory& clear_history() noexcept
    {
        static const ContactHistory clear{};
        return clear;
    }

    std::vector<std::uint32_t> slot_;
    std::vector<ContactHistory> pool_;
};

}  // namespace wetdem
