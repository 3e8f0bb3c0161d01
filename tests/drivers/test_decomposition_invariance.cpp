// The state after every step must not depend on the number of ranks (issues #2 and #7): the
// same case run on one rank and on all ranks of the test must agree to the last bit.
#include "drivers/scenario.hpp"
#include "parallel/comm.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

using namespace wetdem;
using testing::RunState;

namespace {

/// Runs spec on rank 0 alone and on the whole world; returns (particle diff, contact diff,
/// contacts) as seen on rank 0, broadcast so every rank checks the same values.
std::array<long, 3> compare_with_one_rank(const io::SimulationSpec& spec, long steps, long rebalance_at = -1)
{
    const int rank = parallel::rank(MPI_COMM_WORLD);
    RunState reference;
    if (rank == 0) reference = testing::run_and_gather(spec, MPI_COMM_SELF, steps);
    const RunState parallel_run = testing::run_and_gather(spec, MPI_COMM_WORLD, steps, rebalance_at);
    const auto diff = testing::differences_on_root(reference, parallel_run, MPI_COMM_WORLD);
    std::vector<long> contacts{static_cast<long>(parallel_run.contacts.size())};  // filled on rank 0
    parallel::broadcast(contacts, 0, MPI_COMM_WORLD);
    return {diff.particle, diff.contact, contacts[0]};
}

io::SimulationSpec settling_box(std::array<bool, 3> periodic)
{
    auto spec = testing::glass_box_spec(1000, Vec3(0.03, 0.03, 0.05), periodic);
    spec.init.lattice_gap = 0.05e-3;
    spec.init.jitter = 0.02e-3;
    spec.init.speed = 0.3;  // random velocities: many collisions within 2000 steps
    return spec;
}

}  // namespace

TEST_CASE("A settling packing in a closed box ends bit-identical on any number of ranks", "[drivers][mpi]")
{
    const auto [particle_diff, contact_diff, contacts] = compare_with_one_rank(settling_box({false, false, false}), 2000);
    CHECK(particle_diff == -1);
    CHECK(contact_diff == -1);
    CHECK(contacts > 50);  // the comparison covers live contacts with history
}

TEST_CASE("A settling packing with periodic x and y ends bit-identical on any number of ranks", "[drivers][mpi]")
{
    const auto [particle_diff, contact_diff, contacts] = compare_with_one_rank(settling_box({true, true, false}), 2000);
    CHECK(particle_diff == -1);
    CHECK(contact_diff == -1);
    CHECK(contacts > 50);
}

TEST_CASE("A forced re-balance in the middle of a run changes no bit of the physics", "[drivers][mpi]")
{
    const auto [particle_diff, contact_diff, contacts] =
        compare_with_one_rank(settling_box({true, false, false}), 2000, /*rebalance_at=*/1000);
    CHECK(particle_diff == -1);
    CHECK(contact_diff == -1);
    CHECK(contacts > 50);
}
