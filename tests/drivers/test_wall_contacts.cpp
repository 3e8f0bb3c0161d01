// The wall contact histories of a run (core/wall_contact_store.hpp) across ranks and restarts:
// wet beads leave the floor of a periodic box with their wall bridges, which stretch beyond the
// neighbour skin (some until they rupture, some until they pull their bead back), while the beads
// roll along the box through every rank's cells. The bridges must stay with their beads through
// every rebuild and migration, so the run is the one-rank run bit for bit (wall contacts
// included), and a run resumed from a checkpoint taken while bridges are beyond the skin goes on
// as the straight run.
#include "drivers/measures.hpp"
#include "drivers/simulation.hpp"
#include "io/checkpoint.hpp"
#include "parallel/comm.hpp"
#include "tests/io/temp_dir.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace wetdem;
using Catch::Matchers::WithinRel;

namespace {

constexpr double r = 1.25e-3;           // m
constexpr double k_roll_speed = 1.5;    // m/s along x
constexpr long k_steps = 12000;         // 30 ms: each bead rolls 45 mm, more than the period
constexpr long k_restart_step = 5000;   // bridges are beyond the skin then (checked)
const double k_film = 0.1 * testing::k_bead_volume;  // all of it goes into the wall bridge
// Rise speeds: the bridge of a film-sized bridge stops a bead below 0.0994 m/s before it
// ruptures (the first three reach 0.67, 0.75 and 0.85 mm, the skin is 0.5 mm, S_c 1.10 mm); the
// last two rupture theirs.
const std::vector<double> k_rise_speeds{0.092, 0.094, 0.096, 0.11, 0.13};

/// A wet box periodic in x and y, floor and ceiling its only walls, with wall bridges.
io::SimulationSpec rolling_box_spec()
{
    io::SimulationSpec spec = testing::wet_box_spec(0.5);
    spec.box.lo = Vec3(-0.02, -0.01, -0.01);
    spec.box.hi = Vec3(0.02, 0.01, 0.01);
    spec.box.periodic = {true, true, false};
    spec.liquid.wall_bridges = true;
    return spec;
}

/// Beads in a row along x touching the floor (by 0.1 um, so their bridges form at once), rolling
/// without slip and rising at k_rise_speeds.
std::vector<io::ParticleRecord> rising_beads(const io::SimulationSpec& spec)
{
    std::vector<io::ParticleRecord> beads;
    for (std::size_t k = 0; k < k_rise_speeds.size(); ++k) {
        io::ParticleRecord b = testing::bead(k + 1, Vec3(-0.018 + 0.008 * static_cast<double>(k), 0.0, spec.box.lo.z() + r - 1e-7),
                                             Vec3(k_roll_speed, 0.0, k_rise_speeds[k]), k_film);
        b.omega = Vec3(0.0, k_roll_speed / r, 0.0);
        beads.push_back(b);
    }
    return beads;
}

/// The largest surface separation of a wall bridge of this rank's beads, m (0: none).
double farthest_bridge(const drivers::Simulation& sim)
{
    const ParticleStore& s = sim.particles();
    const WallContactStore& walls = sim.wall_contacts();
    double farthest = 0.0;
    for (std::size_t k = 0; k < walls.candidates().size(); ++k) {
        const WallCandidate& c = walls.candidates()[k];
        if (walls.histories()[k].wet)
            farthest = std::max(farthest, -physics::wall_contact(sim.walls()[c.wall], s.x[c.particle], s.radius[c.particle]).overlap);
    }
    return farthest;
}

/// Per bead id (index id), the rank owning it while it holds a wall bridge, or -1. Collective.
std::vector<long> bridged_owners(const drivers::Simulation& sim)
{
    std::vector<long> owner(k_rise_speeds.size() + 1, -1);
    const WallContactStore& walls = sim.wall_contacts();
    for (std::size_t k = 0; k < walls.candidates().size(); ++k)
        if (walls.histories()[k].wet) owner[sim.particles().gid[walls.candidates()[k].particle]] = parallel::rank(sim.comm());
    parallel::allreduce(owner, parallel::Op::Max, sim.comm());
    return owner;
}

testing::RunState run_alone(const io::SimulationSpec& spec, long steps)
{
    drivers::Simulation sim(spec, rising_beads(spec), MPI_COMM_SELF);
    for (long k = 0; k < steps; ++k) sim.advance();
    return testing::gather_state(sim);
}

}  // namespace

TEST_CASE("Wall bridges beyond the skin travel with their beads from rank to rank; the run is the one-rank run bit for bit",
          "[drivers][liquid][mpi]")
{
    const io::SimulationSpec spec = rolling_box_spec();
    testing::RunState reference;
    if (parallel::rank(MPI_COMM_WORLD) == 0) reference = run_alone(spec, k_steps);

    drivers::Simulation sim(spec, rising_beads(spec), MPI_COMM_WORLD);
    double farthest = 0.0;
    long carried = 0;  // steps at which a bead kept its wall bridge while it changed owner
    std::vector<long> owners = bridged_owners(sim);
    REQUIRE(std::count(owners.begin() + 1, owners.end(), -1) == 0);  // every bead starts bridged
    for (long k = 0; k < k_steps; ++k) {
        sim.advance();
        farthest = std::max(farthest, parallel::allreduce(farthest_bridge(sim), parallel::Op::Max, sim.comm()));
        const std::vector<long> now = bridged_owners(sim);
        for (std::size_t id = 1; id < now.size(); ++id) carried += owners[id] >= 0 && now[id] >= 0 && now[id] != owners[id];
        owners = now;
    }
    CHECK(farthest > spec.neighbor.skin);
    if (parallel::size(MPI_COMM_WORLD) > 1) {
        CHECK(carried > 0);
        CHECK(sim.total_migrations().migrations > 0);
    }
    // the slow three keep their bridges; the fast two ruptured theirs and got all of it back
    CHECK(owners[1] >= 0);
    CHECK(owners[2] >= 0);
    CHECK(owners[3] >= 0);
    CHECK(owners[4] == -1);
    CHECK(owners[5] == -1);
    CHECK_THAT(testing::film_of(sim, 5), WithinRel(k_film, 1e-14));
    CHECK(std::abs(drivers::liquid_drift(sim)) < 1e-14);

    const testing::Differences diff = testing::differences_on_root(reference, testing::gather_state(sim), MPI_COMM_WORLD);
    CHECK(diff.particle == -1);
    CHECK(diff.contact == -1);
}

TEST_CASE("A run resumed from a checkpoint that holds wall bridges beyond the skin goes on as the straight run",
          "[drivers][liquid][io][mpi]")
{
    const MPI_Comm comm = MPI_COMM_WORLD;
    const io::SimulationSpec spec = rolling_box_spec();
    const auto dir = test::TempDir::shared(comm);

    drivers::Simulation straight(spec, rising_beads(spec), comm);
    for (long k = 0; k < k_restart_step; ++k) straight.advance();
    CHECK(parallel::allreduce(farthest_bridge(straight), parallel::Op::Max, comm) > spec.neighbor.skin);
    io::write_checkpoint(dir.file("wall_bridges.h5"), straight.checkpoint_state(), comm);
    for (long k = k_restart_step; k < k_steps; ++k) straight.advance();

    const io::CheckpointState saved = io::read_checkpoint(dir.file("wall_bridges.h5"), comm);
    std::vector<long> bridges{0};  // the wall bridges the checkpoint holds
    for (const WallHistoryRecord& c : saved.wall_contacts) bridges[0] += c.history.wet;
    parallel::allreduce(bridges, parallel::Op::Sum, comm);
    CHECK(bridges[0] >= 3);
    drivers::Simulation resumed(spec, saved, comm);
    for (long k = k_restart_step; k < k_steps; ++k) resumed.advance();

    const testing::Differences diff =
        testing::differences_on_root(testing::gather_state(straight), testing::gather_state(resumed), comm);
    CHECK(diff.particle == -1);
    CHECK(diff.contact == -1);
}
