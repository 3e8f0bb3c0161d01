// Where the pair loop keeps its state (issue #15, memory): a history (and two share lines) only
// for the pairs that have touched or held a bridge since the list build, and every incidence
// entry naming the share line that pass 2 adds: its pair's while the pair exerts a force, the
// zero line otherwise. Checked on the sheared box, dry and wet, on every rank, after steps with
// rebuilds, contacts opening and closing, and migrations.
#include "drivers/simulation.hpp"
#include "parallel/comm.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

using namespace wetdem;

namespace {

struct StorageCheck {
    std::size_t pairs = 0, held = 0, engaged_without_slot = 0, wrong_lines = 0, wrong_share_size = 0;
    std::size_t nonzero_line_zero = 0;
};

StorageCheck check_storage(const drivers::Simulation& sim)
{
    const NeighborList& list = sim.neighbor_list();
    const PairHistories& h = sim.contact_store().histories();
    const physics::PairResults& r = sim.pair_results();
    StorageCheck c;
    c.pairs = list.num_pairs();
    c.held = h.num_held();
    c.wrong_share_size = r.share.size() != physics::PairResults::first_line(static_cast<std::uint32_t>(h.num_held()));
    c.nonzero_line_zero = !(r.share[0].force == Vec3::Zero() && r.share[0].torque == Vec3::Zero());
    for (std::size_t p = 0; p < list.num_pairs(); ++p) c.engaged_without_slot += h[p].engaged() && !h.has_slot(p);
    for (std::size_t i = 0; i < sim.particles().num_owned(); ++i)
        for (const Incidence* e = list.incident_begin(i); e != list.incident_end(i); ++e) {
            const auto entry = static_cast<std::size_t>(e - list.incidence.data());
            const std::uint32_t expected =
                r.exerts_force[e->pair] == 0 ? 0 : physics::PairResults::first_line(h.slots()[e->pair]) + (e->is_first ? 0 : 1);
            c.wrong_lines += r.entry_share[entry] != expected;
        }
    return c;
}

}  // namespace

TEST_CASE("Histories and share lines are held only for pairs that touched or held a bridge; each entry names its line",
          "[drivers][mpi]")
{
    const bool wet = GENERATE(false, true);
    INFO((wet ? "wet" : "dry") << " sheared box");
    const MPI_Comm comm = MPI_COMM_WORLD;
    const auto spec = testing::sheared_box_spec(wet);
    drivers::Simulation sim(spec, testing::sheared_particles(spec), comm);
    std::vector<double> totals(7, 0.0);
    for (int k = 1; k <= 400; ++k) {
        sim.advance();
        if (k % 50 != 0) continue;
        const StorageCheck c = check_storage(sim);
        totals[0] += double(c.pairs);
        totals[1] += double(c.held);
        totals[2] += double(c.engaged_without_slot);
        totals[3] += double(c.wrong_lines);
        totals[4] += double(c.wrong_share_size);
        totals[5] += double(c.nonzero_line_zero);
    }
    totals[6] = double(sim.rebuilds());
    parallel::allreduce(totals, parallel::Op::Sum, comm);
    CHECK(totals[2] == 0.0);  // every engaged pair has its history
    CHECK(totals[3] == 0.0);  // every entry names its pair's line, or line 0
    CHECK(totals[4] == 0.0);  // two share lines per history, plus line 0
    CHECK(totals[5] == 0.0);  // line 0 holds zeros
    CHECK(totals[6] > 4.0 * parallel::size(comm));  // the check spans several list builds
    // the point of it: in this packing fewer than 60 % of the listed pairs ever touch between
    // two builds (the dry box), so fewer histories are held than pairs listed
    INFO("histories held " << totals[1] << " of " << totals[0] << " listed pairs");
    CHECK(totals[1] > 0.0);
    if (!wet) CHECK(totals[1] < 0.6 * totals[0]);
    if (wet) CHECK(totals[1] <= totals[0]);
}
