#include "core/pair_histories.hpp"

#include <catch2/catch.hpp>

using wetdem::ContactHistory;
using wetdem::PairHistories;
using wetdem::Vec3;

TEST_CASE("PairHistories holds a history only for the pairs that claim one; the others read clear", "[core]")
{
    PairHistories h(5);
    CHECK(h.size() == 5);
    CHECK(h.num_held() == 0);
    for (std::size_t p = 0; p < 5; ++p) {
        CHECK_FALSE(h.has_slot(p));
        CHECK_FALSE(h[p].engaged());
        CHECK(h[p].tangential_spring == Vec3::Zero());
    }
    h.claim(3).touching = true;
    h.claim(3).tangential_spring = Vec3(1e-6, 0.0, 0.0);  // the same slot again, not a new one
    ContactHistory bridge;
    bridge.wet = true;
    bridge.share_first = 2e-12;
    h.append(1, bridge);
    CHECK(h.num_held() == 2);
    CHECK(h.has_slot(3));
    CHECK(h.has_slot(1));
    CHECK_FALSE(h.has_slot(0));
    CHECK(h[3].touching);
    CHECK(h[3].tangential_spring == Vec3(1e-6, 0.0, 0.0));
    CHECK(h[1].bridge_volume() == 2e-12);
    CHECK(h.slots()[3] == 0);
    CHECK(h.slots()[1] == 1);
    CHECK(h.slots()[0] == PairHistories::k_no_slot);
    CHECK(&h.pool()[h.slots()[1]] == &h[1]);

    h.reset(2);  // a new list build: every pair clear again
    CHECK(h.size() == 2);
    CHECK(h.num_held() == 0);
    CHECK_FALSE(h.has_slot(1));
    CHECK_FALSE(h[1].wet);
}
