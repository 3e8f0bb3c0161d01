// The migration counter (issue #13 point 8): Simulation counts the particles that change owner
// rank, exactly (a particle moved by hand across a rank boundary counts 1; at every step of a
// sheared run the count grows by the number of particles whose owner changed, re-balancing
// included), and a checkpoint carries the counts, the audits passed and the run's initial
// census, so that a particle lost across a restart still fails the audit.
#include "drivers/simulation.hpp"
#include "io/checkpoint.hpp"
#include "parallel/comm.hpp"
#include "tests/io/temp_dir.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace wetdem;
using Catch::Matchers::Contains;

namespace {

constexpr double k_spacing = 5e-3;  // lattice of beads r = 1.25 mm, 2.5 mm apart: no contacts

/// A box of beads at rest on a simple cubic lattice, no gravity, no automatic re-balancing.
io::SimulationSpec resting_lattice_spec()
{
    io::SimulationSpec spec = testing::glass_box_spec(0, Vec3(0.06, 0.02, 0.02), {false, false, false});
    spec.gravity = Vec3::Zero();
    spec.init.source = io::ParticleSource::Csv;  // the particles are passed explicitly
    spec.parallel.rebalance_threshold = 1e9;
    return spec;
}

std::vector<io::ParticleRecord> lattice_beads()
{
    std::vector<io::ParticleRecord> beads;
    GlobalId id = 1;
    for (int i = 0; i < 12; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k)
                beads.push_back(testing::bead(id++, k_spacing * Vec3(i + 0.5, j + 0.5, k + 0.5), Vec3::Zero(), 0.0));
    return beads;
}

/// Owner rank of every particle id in [0, max_id], on every rank (-1: nowhere).
std::vector<int> owners(const drivers::Simulation& sim, GlobalId max_id)
{
    std::vector<int> owner(max_id + 1, -1);
    const ParticleStore& s = sim.particles();
    for (std::size_t i = 0; i < s.num_owned(); ++i) owner[s.gid[i]] = parallel::rank(sim.comm());
    parallel::allreduce(owner, parallel::Op::Max, sim.comm());
    return owner;
}

std::int64_t owner_changes(const std::vector<int>& before, const std::vector<int>& after)
{
    std::int64_t n = 0;
    for (std::size_t k = 0; k < before.size(); ++k) n += before[k] != after[k];
    return n;
}

int owner_at(const drivers::Simulation& sim, const Vec3& x) { return sim.cell_owner()[sim.grid().cell_of(x)]; }

/// Moves particle `id` to a lattice body centre (free space) owned by another rank than its
/// own, or by its own rank when there is no other.
void move_across_boundary(drivers::Simulation& sim, GlobalId id, const Vec3& from)
{
    const int mine = owner_at(sim, from);
    Vec3 to = k_spacing * Vec3(1, 1, 1);
    for (int i = 1; i < 12; ++i)
        for (int j = 1; j < 4; ++j)
            for (int k = 1; k < 4; ++k) {
                const Vec3 x = k_spacing * Vec3(i, j, k);
                if (owner_at(sim, x) != mine) to = x;
            }
    ParticleStore& s = sim.particles();
    for (std::size_t i = 0; i < s.num_owned(); ++i)
        if (s.gid[i] == id) s.x[i] = to;
}

/// The checkpoint state without particle `id` (on the rank that holds it).
io::CheckpointState without_particle(io::CheckpointState live, GlobalId id)
{
    io::CheckpointState state = io::detached(std::move(live));
    io::CheckpointParticles& p = state.particles;
    const auto at = std::find(p.gid.begin(), p.gid.end(), id) - p.gid.begin();
    if (at == static_cast<std::ptrdiff_t>(p.size())) return state;
    std::vector<char> keep(p.size(), 1);
    keep[static_cast<std::size_t>(at)] = 0;
    p.compact_owned(keep);
    return state;
}

}  // namespace

TEST_CASE("A particle moved by hand across a rank boundary counts as exactly one migration, across a restart too",
          "[drivers][mpi]")
{
    const MPI_Comm comm = MPI_COMM_WORLD;
    const int n_ranks = parallel::size(comm);
    const auto spec = resting_lattice_spec();
    const auto beads = lattice_beads();
    drivers::Simulation sim(spec, beads, comm);
    sim.advance();
    REQUIRE(sim.total_migrations().migrations == 0);  // at rest: nobody moves

    const std::vector<int> before = owners(sim, beads.size());
    move_across_boundary(sim, 7, beads[6].x);
    sim.request_rebuild();  // moved by hand, far more than the skin
    sim.advance();          // the rebuild: particle 7 migrates
    const drivers::RunCounts moved = sim.total_migrations();
    CHECK(moved.migrations == (n_ranks > 1 ? 1 : 0));
    CHECK(moved.rebalance_migrations == 0);
    CHECK(owner_changes(before, owners(sim, beads.size())) == moved.migrations);
    REQUIRE_FALSE(sim.audit().has_value());
    CHECK(sim.audits_passed() == 1);

    // a checkpoint carries the counts and the census; the slab redistribution is no migration
    const auto dir = test::TempDir::shared(comm);
    io::write_checkpoint(dir.file("moved.h5"), sim.checkpoint_state(), comm);
    const io::CheckpointState state = io::read_checkpoint(dir.file("moved.h5"), comm);
    CHECK(state.migrations == moved.migrations);
    CHECK(state.audits_passed == 1);
    drivers::Simulation resumed(spec, state, comm);
    CHECK(resumed.total_migrations().migrations == moved.migrations);
    CHECK(resumed.audits_passed() == 1);
    CHECK(resumed.initial_census() == sim.initial_census());
    resumed.advance();
    CHECK_FALSE(resumed.audit().has_value());
    CHECK(resumed.audits_passed() == 2);

    // a particle missing from a checkpoint fails the first audit after the restart
    io::write_checkpoint(dir.file("lost.h5"), without_particle(sim.checkpoint_state(), 3), comm);
    drivers::Simulation short_one(spec, io::read_checkpoint(dir.file("lost.h5"), comm), comm);
    CHECK(short_one.current_census().count == static_cast<std::int64_t>(beads.size()) - 1);
    const auto failure = short_one.audit();
    REQUIRE(failure.has_value());
    CHECK_THAT(*failure, Contains("191 particles, expected 192 (particles lost or duplicated)"));
}

TEST_CASE("In a sheared box the migration count grows by the owner changes of every step, re-balancing included",
          "[drivers][mpi]")
{
    const MPI_Comm comm = MPI_COMM_WORLD;
    const int n_ranks = parallel::size(comm);
    auto spec = testing::sheared_box_spec(false);
    spec.parallel.rebalance_threshold = 1e9;  // the one re-balance is the requested one
    const auto particles = testing::sheared_particles(spec);
    GlobalId max_id = 0;
    for (const auto& p : particles) max_id = std::max(max_id, p.id);
    drivers::Simulation sim(spec, particles, comm);
    constexpr long steps = 1500, rebalance_at = 1000;
    std::vector<int> owner = owners(sim, max_id);
    drivers::RunCounts last = sim.total_migrations();
    long mismatches = 0;
    std::int64_t rebalance_moves = -1;
    for (long k = 1; k <= steps; ++k) {
        if (k == rebalance_at) sim.request_rebalance();
        sim.advance();
        const std::vector<int> now = owners(sim, max_id);
        const drivers::RunCounts counts = sim.total_migrations();
        mismatches += counts.migrations - last.migrations != owner_changes(owner, now);
        if (k == rebalance_at) rebalance_moves = counts.rebalance_migrations - last.rebalance_migrations;
        else mismatches += counts.rebalance_migrations != last.rebalance_migrations;
        if (k == rebalance_at) CHECK(rebalance_moves == counts.migrations - last.migrations);
        owner = now;
        last = counts;
    }
    CHECK(mismatches == 0);
    INFO("migrations: " << last.migrations << ", by re-balancing: " << rebalance_moves);
    if (n_ranks > 1) {
        // how many depends on where the cuts fall (2 ranks: ~100); the floor only says that
        // the shear does carry particles across the cuts, so the count is put to the test
        CHECK(last.migrations - rebalance_moves > 50);
        CHECK(rebalance_moves > 0);
    } else {
        CHECK(last.migrations == 0);
        CHECK(rebalance_moves == 0);
    }
}
