// The work model of the decomposition (parallel/work_model.hpp): each particle's weight from its
// listed, touching and bridged pairs, and a re-cut by that weight balancing a box whose particles
// are even but whose contacts are not.
#include "core/neighbor_list.hpp"
#include "drivers/simulation.hpp"
#include "parallel/comm.hpp"
#include "parallel/work_model.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

using namespace wetdem;
using W = parallel::WorkWeights;

TEST_CASE("A particle's work is its own plus one term per listed pair, more for a touching or a bridged one", "[parallel]")
{
    // a row of 4 beads 2.2 mm apart (r = 1 mm, margin 0.5 mm): the pairs 0-1, 1-2, 2-3
    ParticleStore s;
    for (int k = 0; k < 4; ++k)
        s.add_owned(static_cast<GlobalId>(k + 1), Vec3(0.01 + k * 2.2e-3, 0.05, 0.05), Vec3::Zero(), Vec3::Zero(), 1e-3, 1.0, 1.0);
    const CellGrid grid(Vec3::Zero(), Vec3::Constant(0.1), 5e-3, {false, false, false});
    NeighborList list;
    list.build(s, grid, 0.5e-3);
    REQUIRE(list.num_pairs() == 3);
    PairHistories histories(3);
    for (std::size_t p = 0; p < 3; ++p) {
        const GlobalId lower = s.gid[list.first[p]];
        if (lower == 1) histories.claim(p).touching = true;  // 0-1 touches (a touching bridge counts as touching)
        if (lower == 1) histories.claim(p).wet = true;
        if (lower == 2) histories.claim(p).wet = true;  // 1-2 is a bridge apart; 2-3 is listed only
    }
    const std::vector<std::int64_t> work = parallel::particle_work(list, histories, s.num_owned());
    const std::int64_t touching = W::listed_pair_end + W::touching_pair_end, apart = W::listed_pair_end + W::bridged_apart_end;
    CHECK(work[0] == W::particle + touching);
    CHECK(work[1] == W::particle + touching + apart);
    CHECK(work[2] == W::particle + apart + W::listed_pair_end);
    CHECK(work[3] == W::particle + W::listed_pair_end);

    // before any list is built: the particles alone
    CHECK(parallel::particle_work(NeighborList{}, PairHistories{}, 4) == std::vector<std::int64_t>(4, W::particle));
}

namespace {

/// A box at rest without gravity: on the left a block of touching beads (each pressed 0.1 µm into
/// its six lattice neighbours), on the right as many beads 5 mm apart, with no pair at all.
std::vector<io::ParticleRecord> dense_and_sparse_beads()
{
    std::vector<io::ParticleRecord> beads;
    GlobalId id = 1;
    const double touching = 2.5e-3 - 1e-7, apart = 5e-3;
    for (int i = 0; i < 12; ++i)
        for (int j = 0; j < 6; ++j)
            for (int k = 0; k < 6; ++k)
                beads.push_back(testing::bead(id++, Vec3(2e-3 + touching * i, 2e-3 + touching * j, 2e-3 + touching * k), Vec3::Zero(), 0.0));
    for (int i = 0; i < 12; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 9; ++k)
                beads.push_back(testing::bead(id++, Vec3(0.04 + apart * i, 2e-3 + apart * j, 2e-3 + 2.0e-3 * k), Vec3::Zero(), 0.0));
    return beads;
}

}  // namespace

TEST_CASE("A re-cut by work evens out the contacts that a cut by particles leaves on one rank", "[parallel][mpi]")
{
    const int n_ranks = parallel::size(MPI_COMM_WORLD);
    io::SimulationSpec spec = testing::glass_box_spec(0, Vec3(0.1, 0.02, 0.02), {false, false, false});
    spec.gravity = Vec3::Zero();
    spec.init.source = io::ParticleSource::Csv;
    spec.parallel.rebalance_threshold = 1e9;  // only the requested re-cut
    drivers::Simulation sim(spec, dense_and_sparse_beads(), MPI_COMM_WORLD);
    sim.advance();  // the contacts of the first step are known
    const double by_particles = sim.measure_imbalance();
    sim.request_rebalance();
    sim.advance();
    const double by_work = sim.measure_imbalance();
    INFO("work imbalance: cut by particles " << by_particles << ", re-cut by work " << by_work);
    CHECK(sim.rebalances() == 1);
    if (n_ranks == 1) {
        CHECK(by_particles == 1.0);
        CHECK(by_work == 1.0);
    } else {
        CHECK(by_particles > 1.2);  // the ranks of the dense block do far more
        CHECK(by_work < 1.1);
    }
    CHECK_FALSE(sim.audit().has_value());
}

TEST_CASE("A re-cut that leaves the work above the threshold is not repeated at every rebuild", "[parallel][mpi]")
{
    io::SimulationSpec spec = testing::sheared_box_spec(false);
    spec.parallel.rebalance_threshold = 1.0;  // always exceeded on more than one rank
    drivers::Simulation sim(spec, testing::sheared_particles(spec), MPI_COMM_WORLD);
    for (int k = 0; k < 1500; ++k) sim.advance();
    INFO("rebuilds " << sim.rebuilds() << ", re-cuts " << sim.rebalances() << ", imbalance " << sim.imbalance());
    REQUIRE(sim.rebuilds() >= 10);
    if (parallel::size(MPI_COMM_WORLD) == 1) CHECK(sim.rebalances() == 0);
    else CHECK(sim.rebalances() <= sim.rebuilds() / 2);  // each re-cut needs the work to drift 1 % past the last one's
    CHECK_FALSE(sim.audit().has_value());
}
