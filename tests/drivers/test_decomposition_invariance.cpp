// The state after every step must not depend on the number of ranks (issues #2 and #7): the
// same case run on one rank and on all ranks of the test must agree to the last bit.
#include "drivers/scenario.hpp"
#include "parallel/comm.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

using namespace wetdem;
using testing::compare_with_one_rank;

namespace {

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
