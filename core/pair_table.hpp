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
    /// Removes every entry and makes room for `expected` of them without growing.
    void clear(std::size_t expected = 0)
    {
        std::size_t capacity = 16;
        while (capacity < 2 * expected) capacity *= 2;
        keys_.resize(capacity);
        values_.resize(capacity);
        used_.assign(capacity, 0);
        size_ = 0;
    }
    [[nodiscard]] std::size_t size() const noexcept { return size_; }
    /// Removes every entry and gives the memory back (the next assign() or clear() allocates again).
    void release()
    {
        std::vector<PairKey>().swap(keys_);
        std::vector<Value>().swap(values_);
        std::vector<std::uint8_t>().swap(used_);
        size_ = 0;
    }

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
        clear(used.empty() ? 8 : used.size());
        for (std::size_t s = 0; s < used.size(); ++s)
            if (used[s]) assign(keys[s], values[s]);
    }

    std::vector<PairKey> keys_;
    std::vector<Value> values_;
    std::vector<std::uint8_t> used_;
    std::size_t size_ = 0;
};

}  // namespace wetdem
