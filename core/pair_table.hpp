#pragma once
// A hash table from a pair of global ids to a value, with open addressing (linear probing) in
// flat arrays: no allocation per entry and one or two cache lines per lookup, for the contact
// histories handed over at each rebuild (core/contact_store.hpp). The capacity is a power of two
// at least twice the number of entries; entries are only added or replaced, and the whole table
// is cleared at once. Iteration (for_each) visits the entries in slot order, which depends on
// the keys only, not on the order they were added.
#include "core/keyed_random.hpp"
#include "core/vec3.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wetdem {

/// Key of a contact: the two global ids, lower first.
struct PairKey {
    GlobalId first, second;
    bool operator==(const PairKey& o) const noexcept { return first == o.first && second == o.second; }
};

template <class Value>
class PairTable {
public:
    /// Removes every entry and makes room for `expected` of them without growing. The slots are
    /// kept when there are already enough of them (and fewer than 8 times as many): only their
    /// used flags are cleared, so a table cleared at every rebuild neither allocates nor writes its
    /// keys and values again.
    void clear(std::size_t expected = 0)
    {
        std::size_t capacity = 16;
        while (capacity < 2 * expected) capacity *= 2;
        if (used_.size() < capacity || used_.size() >= 8 * capacity) {
            keys_.assign(capacity, PairKey{});
            values_.assign(capacity, Value{});
            keys_.shrink_to_fit();
            values_.shrink_to_fit();
        }
        used_.assign(keys_.size(), 0);
        size_ = 0;
    }
    [[nodiscard]] std::size_t size() const noexcept { return size_; }
    /// Number of slots (a power of two, at least twice size()).
    [[nodiscard]] std::size_t capacity() const noexcept { return used_.size(); }

    /// Adds the entry, or replaces the value of an existing key.
    void assign(const PairKey& key, const Value& value)
    {
        if (2 * (size_ + 1) > used_.size()) grow();
        const std::size_t slot = find_slot(key);
        if (!used_[slot]) {
            used_[slot] = 1;
            keys_[slot] = key;
            ++size_;
        }
        values_[slot] = value;
    }
    /// The value of `key`, or nullptr.
    [[nodiscard]] const Value* find(const PairKey& key) const noexcept
    {
        if (used_.empty()) return nullptr;
        const std::size_t slot = find_slot(key);
        return used_[slot] ? &values_[slot] : nullptr;
    }
    /// fn(key, value) for every entry, in slot order.
    template <class Fn>
    void for_each(Fn&& fn) const
    {
        for (std::size_t s = 0; s < used_.size(); ++s)
            if (used_[s]) fn(keys_[s], values_[s]);
    }

private:
    /// The slot holding `key`, or the empty slot where it would go. \pre a free slot exists
    [[nodiscard]] std::size_t find_slot(const PairKey& key) const noexcept
    {
        const std::size_t mask = used_.size() - 1;
        std::size_t slot = static_cast<std::size_t>(mix64(key.first * 0x9e3779b97f4a7c15ULL ^ key.second)) & mask;
        while (used_[slot] && !(keys_[slot] == key)) slot = (slot + 1) & mask;
        return slot;
    }
    void grow()
    {
        std::vector<PairKey> keys;
        std::vector<Value> values;
        std::vector<std::uint8_t> used;
        keys.swap(keys_);
        values.swap(values_);
        used.swap(used_);
        keys_.assign(used.empty() ? 16 : 2 * used.size(), PairKey{});
        values_.assign(keys_.size(), Value{});
        used_.assign(keys_.size(), 0);
        size_ = 0;
        for (std::size_t s = 0; s < used.size(); ++s)
            if (used[s]) assign(keys[s], values[s]);
    }

    std::vector<PairKey> keys_;
    std::vector<Value> values_;
    std::vector<std::uint8_t> used_;
    std::size_t size_ = 0;
};

}  // namespace wetdem
