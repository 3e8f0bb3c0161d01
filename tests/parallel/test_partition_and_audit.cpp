// The decomposition's relabelling and the particle audits.
#include "core/cell_grid.hpp"
#include "core/particle_store.hpp"
#include "parallel/audit.hpp"
#include "parallel/comm.hpp"
#include "parallel/partition.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <set>

using namespace wetdem;

TEST_CASE("A new cut is relabelled to the old part numbers it overlaps most, so few particles move", "[parallel]")
{
    const CellGrid grid(Vec3::Zero(), Vec3(0.08, 0.02, 0.02), 0.01, {false, false, false});  // 8 x 2 x 2 cells
    std::vector<std::int64_t> counts(grid.num_cells(), 10);
    const std::vector<int> old_owner = parallel::partition_cells(grid, counts, 4);
    REQUIRE(std::set<int>(old_owner.begin(), old_owner.end()).size() == 4);
    // the same cut with its parts renumbered (a cyclic permutation) must map back exactly
    std::vector<int> fresh(old_owner.size());
    for (std::size_t c = 0; c < fresh.size(); ++c) fresh[c] = (old_owner[c] + 1) % 4;
    CHECK(parallel::relabel_to_overlap(fresh, old_owner, counts, 4) == old_owner);
    // a cut that differs in a few cells keeps the labels of the big overlaps
    std::vector<int> shifted = fresh;
    shifted[0] = fresh[1];
    const auto relabelled = parallel::relabel_to_overlap(shifted, old_owner, counts, 4);
    std::size_t moved = 0;
    for (std::size_t c = 0; c < relabelled.size(); ++c) moved += relabelled[c] != old_owner[c];
    CHECK(moved <= 1);
}

TEST_CASE("METIS cuts the cell graph into balanced parts", "[parallel]")
{
    const CellGrid grid(Vec3::Zero(), Vec3(0.06, 0.06, 0.02), 0.005, {true, false, false});
    std::vector<std::int64_t> counts(grid.num_cells(), 0);
    for (int c = 0; c < grid.num_cells(); ++c) counts[c] = grid.coords(c)[2] < 2 ? 20 : 0;  // a bed at the bottom
    for (int parts : {2, 3, 4}) {
        const auto owner = parallel::partition_cells(grid, counts, parts);
        std::vector<std::int64_t> load(parts, 0);
        for (int c = 0; c < grid.num_cells(); ++c) load[owner[c]] += counts[c];
        const double mean = 20.0 * grid.dims()[0] * grid.dims()[1] * 2 / parts;
        for (int p = 0; p < parts; ++p) CHECK(static_cast<double>(load[p]) < 1.1 * mean);
    }
}

TEST_CASE("An audit stops every rank with a message naming the step and the particle with a NaN", "[parallel][mpi]")
{
    const int rank = parallel::rank(MPI_COMM_WORLD), size = parallel::size(MPI_COMM_WORLD);
    ParticleStore store;
    for (int k = 0; k < 5; ++k) store.add_owned(100 * rank + k + 1, Vec3(k, 0, 0), Vec3::Zero(), Vec3::Zero(), 1, 1, 1);
    const auto census = parallel::take_census(store, MPI_COMM_WORLD);
    CHECK(census.count == 5 * size);
    CHECK_FALSE(parallel::audit_particles(store, census, 7, MPI_COMM_WORLD).has_value());

    // the last rank breaks its third particle: every rank gets the same message
    if (rank == size - 1) store.v[2].y() = std::numeric_limits<double>::quiet_NaN();
    const auto nan_failure = parallel::audit_particles(store, census, 42, MPI_COMM_WORLD);
    REQUIRE(nan_failure.has_value());
    CHECK(*nan_failure == "audit at step 42: particle " + std::to_string(100 * (size - 1) + 3) + " has a non-finite velocity");
    store.v[2].setZero();

    // a particle lost on rank 0
    if (rank == 0) store.compact_owned({1, 1, 1, 1, 0});
    const auto lost = parallel::audit_particles(store, census, 43, MPI_COMM_WORLD);
    REQUIRE(lost.has_value());
    CHECK(lost->find("step 43") != std::string::npos);
    CHECK(lost->find("lost or duplicated") != std::string::npos);
}
