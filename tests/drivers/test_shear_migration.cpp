// A dense packing sheared between two walls moving in opposite directions (periodic in x and
// y): particles cross rank boundaries many times. None may be lost or duplicated, and the
// contact history must travel with them: the final particles and every live contact's springs
// are bit-identical to a one-rank run, which never migrates anything.
#include "drivers/scenario.hpp"
#include "parallel/comm.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

using namespace wetdem;

namespace {

struct ShearOutcome {
    testing::RunState state;
    std::int64_t migrations = 0;
    bool audits_clean = true;
};

ShearOutcome run_shear(MPI_Comm comm, long steps)
{
    const auto spec = testing::sheared_box_spec(false);
    drivers::Simulation sim(spec, testing::sheared_particles(spec), comm);
    ShearOutcome out;
    for (long k = 1; k <= steps; ++k) {
        sim.advance();
        if (k % 250 == 0) out.audits_clean = out.audits_clean && !sim.audit().has_value();
    }
    out.migrations = parallel::allreduce(sim.migrations(), parallel::Op::Sum, comm);
    out.state = testing::gather_state(sim);
    return out;
}

}  // namespace

TEST_CASE("Sheared particles cross rank boundaries many times and lose nothing, history included",
          "[drivers][mpi]")
{
    constexpr long steps = 12000;
    const int rank = parallel::rank(MPI_COMM_WORLD), n_ranks = parallel::size(MPI_COMM_WORLD);
    ShearOutcome reference;
    if (rank == 0) reference = run_shear(MPI_COMM_SELF, steps);
    const ShearOutcome shared = run_shear(MPI_COMM_WORLD, steps);
    CHECK(shared.audits_clean);
    INFO("migrations: " << shared.migrations);
    if (n_ranks > 1) CHECK(shared.migrations > 560);  // on average every particle crossed at least once

    const auto diff = testing::differences_on_root(reference.state, shared.state, MPI_COMM_WORLD);
    CHECK(diff.particle == -1);
    CHECK(diff.contact == -1);
    std::vector<long> with_spring{0};
    for (const auto& c : shared.state.contacts) with_spring[0] += c.history.tangential_spring.squaredNorm() > 0.0;
    parallel::broadcast(with_spring, 0, MPI_COMM_WORLD);
    CHECK(with_spring[0] > 50);  // live contacts with a loaded tangential spring were compared
}
