#include "core/neighbor_list.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace wetdem;

namespace {

ParticleStore row_of_particles(int n, double spacing)
{
    ParticleStore s;
    // ids in reverse order of position, so storage order and id order differ
    for (int k = 0; k < n; ++k) s.add_owned(static_cast<GlobalId>(100 - k), Vec3(0.01 + k * spacing, 0.05, 0.05),
                                            Vec3::Zero(), Vec3::Zero(), 1e-3, 1.0, 1.0);
    return s;
}

}  // namespace

TEST_CASE("The neighbour list holds each close pair once, lower id first, incidence sorted by partner id", "[core]")
{
    const ParticleStore s = row_of_particles(6, 2.2e-3);
    const CellGrid grid(Vec3::Zero(), Vec3::Constant(0.1), 5e-3, {false, false, false});
    NeighborList list;
    list.build(s, grid, 0.5e-3);  // reach 2.5 mm: only next neighbours (2.2 mm apart)
    REQUIRE(list.num_pairs() == 5);
    for (std::size_t p = 0; p < list.num_pairs(); ++p) CHECK(s.gid[list.first[p]] < s.gid[list.second[p]]);
    for (std::size_t i = 0; i < s.num_owned(); ++i) {
        std::vector<GlobalId> partners;
        for (const Incidence* e = list.incident_begin(i); e != list.incident_end(i); ++e)
            partners.push_back(s.gid[e->is_first ? list.second[e->pair] : list.first[e->pair]]);
        CHECK(std::is_sorted(partners.begin(), partners.end()));
        CHECK(partners.size() == (i == 0 || i == 5 ? 1u : 2u));
    }
}

TEST_CASE("Extra pairs are listed beyond the margin, and once only when close", "[core]")
{
    const ParticleStore s = row_of_particles(6, 2.2e-3);
    const CellGrid grid(Vec3::Zero(), Vec3::Constant(0.1), 5e-3, {false, false, false});
    NeighborList list;
    list.build(s, grid, 0.5e-3, {{0, 2}, {3, 4}});  // 0-2 is 4.4 mm apart; 3-4 is listed anyway
    CHECK(list.num_pairs() == 6);
    bool found = false;
    for (std::size_t p = 0; p < list.num_pairs(); ++p)
        found = found || (s.gid[list.first[p]] == 98 && s.gid[list.second[p]] == 100);
    CHECK(found);
}

TEST_CASE("Periodic directions wrap positions and use the minimum image", "[core]")
{
    const CellGrid grid(Vec3::Zero(), Vec3(0.03, 0.03, 0.03), 0.01, {true, false, false});
    CHECK(grid.wrap(Vec3(0.031, 0.01, 0.01)).x() == Catch::Detail::Approx(0.001));
    CHECK(grid.wrap(Vec3(-0.001, 0.01, 0.01)).x() == Catch::Detail::Approx(0.029));
    CHECK(grid.wrap(Vec3(0.01, 0.031, 0.01)).y() == 0.031);  // not periodic in y
    CHECK(grid.minimum_image(Vec3(0.028, 0.028, 0.0)).x() == Catch::Detail::Approx(-0.002));
    CHECK(grid.minimum_image(Vec3(0.028, 0.028, 0.0)).y() == 0.028);
    std::array<int, 27> cells{};
    CHECK(grid.neighbor_cells(grid.cell_of(Vec3(0.001, 0.001, 0.001)), cells) == 3 * 2 * 2);
}
