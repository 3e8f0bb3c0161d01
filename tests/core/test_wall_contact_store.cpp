// The sparse store of wall contact histories (core/wall_contact_store.hpp): a history follows its
// (global id, wall) key across a rebuild that reorders the particles, a bridge stays a candidate
// however far its particle is from the wall, and the records of a particle are its engaged
// contacts only. Across ranks: tests/drivers/test_wall_contacts.cpp.
#include "core/wall_contact_store.hpp"

#include <catch2/catch.hpp>

#include <unordered_map>
#include <vector>

using namespace wetdem;

namespace {

std::unordered_map<GlobalId, std::uint32_t> owned_index(const ParticleStore& s)
{
    std::unordered_map<GlobalId, std::uint32_t> out;
    for (std::size_t i = 0; i < s.num_owned(); ++i) out[s.gid[i]] = static_cast<std::uint32_t>(i);
    return out;
}

ParticleStore three_particles()
{
    ParticleStore s;
    for (GlobalId id : {10, 11, 12}) s.add_owned(id, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 1.0, 1.0, 1.0);
    return s;
}

WallHistory touching(double spring)
{
    WallHistory h;
    h.touching = true;
    h.tangential_spring = Vec3(spring, 0.0, 0.0);
    return h;
}

WallHistory bridged(double volume)
{
    WallHistory h;
    h.wet = true;
    h.share_first = volume;
    return h;
}

bool same(const WallHistory& a, const WallHistory& b)
{
    return a.tangential_spring == b.tangential_spring && a.rolling_spring == b.rolling_spring && a.share_first == b.share_first &&
           a.share_second == b.share_second && a.touching == b.touching && a.wet == b.wet && a.formed_dry == b.formed_dry;
}

}  // namespace

TEST_CASE("Wall contact histories follow their particle's id and wall across a rebuild that reorders the particles", "[core]")
{
    ParticleStore s = three_particles();
    WallContactStore store;
    store.take_back(s, {{0, 0}, {0, 2}, {1, 1}, {2, 0}}, owned_index(s));
    REQUIRE(store.candidates().size() == 4);
    for (const WallHistory& h : store.histories()) CHECK(same(h, WallHistory{}));  // new pairs: clear
    store.histories()[0] = touching(1e-6);  // id 10, wall 0
    store.histories()[1] = bridged(2e-9);   // id 10, wall 2
    WallHistory dry;                        // id 12, wall 0: touching without liquid
    dry.touching = dry.formed_dry = true;
    store.histories()[3] = dry;             // (id 11, wall 1 stays clear: near, never touched)

    // the records of a particle are its engaged contacts, by wall
    const std::vector<WallHistoryRecord> of_10 = store.records_of(0, s);
    REQUIRE(of_10.size() == 2);
    CHECK((of_10[0].particle == 10 && of_10[0].wall == 0 && same(of_10[0].history, touching(1e-6))));
    CHECK((of_10[1].particle == 10 && of_10[1].wall == 2 && same(of_10[1].history, bridged(2e-9))));
    CHECK(store.records_of(1, s).empty());
    CHECK(store.engaged_records(s).size() == 3);

    // the rebuild: saved by key, the particles reordered (ids 12, 10, 11), near pairs found anew;
    // id 10 is no longer near wall 2 but keeps its bridge there, id 11 is near wall 1 no more
    store.save_engaged(s);
    s.permute_owned({2, 0, 1});
    store.take_back(s, {{0, 0}, {1, 0}, {2, 2}}, owned_index(s));
    const std::vector<WallCandidate> expected{{0, 0}, {1, 0}, {1, 2}, {2, 2}};
    CHECK(store.candidates() == expected);
    CHECK(same(store.histories()[0], dry));             // id 12, wall 0
    CHECK(same(store.histories()[1], touching(1e-6)));  // id 10, wall 0
    CHECK(same(store.histories()[2], bridged(2e-9)));   // id 10, wall 2: beyond the near pairs
    CHECK(same(store.histories()[3], WallHistory{}));   // id 11, wall 2: new
    CHECK(same(store.history_of(1, 2), bridged(2e-9)));
    CHECK(same(store.history_of(2, 1), WallHistory{}));  // no candidate: clear
}

TEST_CASE("A touching wall contact no longer near its wall is dropped; a bridge is dropped once it has ruptured", "[core]")
{
    ParticleStore s = three_particles();
    WallContactStore store;
    store.take_back(s, {{0, 0}, {1, 0}}, owned_index(s));
    store.histories()[0] = touching(1e-6);
    store.histories()[1] = bridged(1e-9);
    store.save_engaged(s);
    store.take_back(s, {}, owned_index(s));  // neither is near: only the bridge stays
    REQUIRE(store.candidates().size() == 1);
    CHECK((store.candidates()[0] == WallCandidate{1, 0}));
    store.histories()[0] = WallHistory{};  // it ruptured
    store.save_engaged(s);
    store.take_back(s, {}, owned_index(s));
    CHECK(store.candidates().empty());
    CHECK(store.engaged_records(s).empty());
}

TEST_CASE("Wall contact records adopted from other ranks are taken back by the particles that brought them", "[core]")
{
    ParticleStore s = three_particles();
    WallContactStore store;
    store.take_back(s, {}, owned_index(s));
    store.save_engaged(s);  // nothing here yet
    // particle 11 arrives with a bridge far from wall 1 and a touching contact with wall 0;
    // a record of a particle that is not here (it went on) is not listed
    store.adopt({{11, 1, bridged(3e-9)}, {11, 0, touching(2e-6)}, {99, 0, bridged(1e-9)}});
    store.take_back(s, {{1, 0}}, owned_index(s));
    const std::vector<WallCandidate> expected{{1, 0}, {1, 1}};
    CHECK(store.candidates() == expected);
    CHECK(same(store.history_of(1, 0), touching(2e-6)));
    CHECK(same(store.history_of(1, 1), bridged(3e-9)));
    store.clear_saved();
    store.take_back(s, {{1, 0}}, owned_index(s));
    CHECK(same(store.history_of(1, 0), WallHistory{}));
}
