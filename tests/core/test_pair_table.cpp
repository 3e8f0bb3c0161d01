#include "core/pair_table.hpp"

#include <catch2/catch.hpp>

#include <cstddef>
#include <set>
#include <utility>

using wetdem::PairKey;
using wetdem::PairTable;

namespace {

/// A key from a number, spread like the gids of a drum (not consecutive in both halves).
PairKey key_of(std::size_t k) { return {static_cast<wetdem::GlobalId>(3 * k + 1), static_cast<wetdem::GlobalId>(7 * k + 5)}; }

}  // namespace

TEST_CASE("PairTable finds what was assigned, replaces a value under the same key, and grows past its first size", "[core]")
{
    PairTable<double> table;
    table.clear(4);
    const std::size_t first_capacity = table.capacity();
    CHECK(first_capacity >= 8);
    for (std::size_t k = 0; k < 1000; ++k) table.assign(key_of(k), 0.5 * double(k));
    table.assign(key_of(17), -1.0);  // replaced, not added
    CHECK(table.size() == 1000);
    CHECK(table.capacity() >= 2 * table.size());
    CHECK(table.capacity() > first_capacity);
    for (std::size_t k = 0; k < 1000; ++k) {
        const double* v = table.find(key_of(k));
        REQUIRE(v != nullptr);
        CHECK(*v == (k == 17 ? -1.0 : 0.5 * double(k)));
    }
    CHECK(table.find({2, 3}) == nullptr);
    CHECK(table.find({key_of(3).second, key_of(3).first}) == nullptr);  // the order of the ids is part of the key
    std::set<std::pair<wetdem::GlobalId, wetdem::GlobalId>> seen;
    table.for_each([&](const PairKey& key, const double&) { CHECK(seen.insert({key.first, key.second}).second); });
    CHECK(seen.size() == 1000);
}

TEST_CASE("PairTable::clear forgets every entry, keeps the slots when there are enough, and shrinks when far too many", "[core]")
{
    PairTable<double> table;
    table.clear(500);
    const std::size_t capacity = table.capacity();
    CHECK(capacity >= 1000);
    for (std::size_t k = 0; k < 500; ++k) table.assign(key_of(k), double(k));
    table.clear(400);  // enough slots already: kept, entries gone
    CHECK(table.capacity() == capacity);
    CHECK(table.size() == 0);
    for (std::size_t k = 0; k < 500; ++k) CHECK(table.find(key_of(k)) == nullptr);
    table.assign(key_of(7), 3.0);
    REQUIRE(table.find(key_of(7)) != nullptr);
    CHECK(*table.find(key_of(7)) == 3.0);
    CHECK(table.size() == 1);
    table.clear();  // 8 times more slots than asked for: the table shrinks
    CHECK(table.capacity() < capacity);
    CHECK(table.find(key_of(7)) == nullptr);
    table.clear(2000);  // too few: grows
    CHECK(table.capacity() >= 4000);
}
