// Liquid conservation and decomposition invariance with many simultaneous events (issue #3):
// the same runs on one rank and on all ranks of the test must agree to the last bit, films,
// bridge shares and all, and the total liquid must not drift.
#include "drivers/measures.hpp"
#include "drivers/simulation.hpp"
#include "parallel/comm.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

using namespace wetdem;
using Catch::Matchers::WithinRel;
using testing::bead;
using testing::k_bead_volume;

namespace {

constexpr double r = 1.25e-3;
constexpr GlobalId k_centre = 1;

/// Icosahedron vertices (permutations of (0, +-1, +-phi)), scaled to length `len`; the first 8
/// (the patterns (0, +-1, +-phi) and (+-1, +-phi, 0)) are the ones that will fly off.
std::vector<Vec3> icosahedron(double len)
{
    const double phi = 0.5 * (1.0 + std::sqrt(5.0)), scale = len / std::sqrt(1.0 + phi * phi);
    const double a = scale, b = phi * scale;
    std::vector<Vec3> v;
    for (double s1 : {-1.0, 1.0})
        for (double s2 : {-1.0, 1.0}) v.emplace_back(0.0, s1 * a, s2 * b);
    for (double s1 : {-1.0, 1.0})
        for (double s2 : {-1.0, 1.0}) v.emplace_back(s1 * a, s2 * b, 0.0);
    for (double s1 : {-1.0, 1.0})
        for (double s2 : {-1.0, 1.0}) v.emplace_back(s2 * b, 0.0, s1 * a);
    return v;
}

enum class Storm { rupture, formation };

/// Rupture storm (ids 1..13): a dry centre touching 12 wet beads; 8 of them fly off radially at
/// the same speed, so 8 bridges of equal volume rupture in the same step. Formation storm
/// (ids 101..113): a wet centre forming 12 bridges at once, debited in partner order. Each is
/// alone in the box, so the decomposition cuts through it.
std::vector<io::ParticleRecord> storm_particles(double film, Storm storm)
{
    const Vec3 first = Vec3::Zero(), second = Vec3::Zero();
    if (storm == Storm::formation) {
        std::vector<io::ParticleRecord> beads{bead(101, second, Vec3::Zero(), 3.0 * film)};
        const auto vertices = icosahedron(2.0 * r - 1e-7);
        for (std::size_t k = 0; k < vertices.size(); ++k)
            beads.push_back(bead(102 + k, second + vertices[k], Vec3::Zero(), film * (1.0 + 0.1 * k)));
        return beads;
    }
    std::vector<io::ParticleRecord> beads{bead(k_centre, first, Vec3::Zero(), 0.0)};
    // The movers start deeper in contact (5 um, two steps of their motion) so that their
    // bridges form in the first step; the others touch by 0.1 um and stay.
    const auto vertices = icosahedron(2.0 * r - 1e-7), movers = icosahedron(2.0 * r - 5e-6);
    for (std::size_t k = 0; k < vertices.size(); ++k) {
        const bool mover = k < 8;
        const Vec3 v = mover ? Vec3(0.8 / movers[k].norm() * movers[k]) : Vec3::Zero();
        beads.push_back(bead(2 + k, first + (mover ? movers[k] : vertices[k]), v, film));
    }
    return beads;
}

struct StormRun {
    testing::RunState state;
    long steps_with_8_ruptures = 0;
    double drift = 0.0;
    double centre_film = 0.0, kept_bridge = 0.0;
    int owner_ranks_of_cluster = 0;
};

StormRun run_storm(MPI_Comm comm, double film, Storm storm)
{
    auto spec = testing::wet_box_spec(0.5);
    drivers::Simulation sim(spec, storm_particles(film, storm), comm);
    StormRun out;
    std::set<int> owners;
    const GlobalId first_id = storm == Storm::rupture ? 1 : 101;
    for (GlobalId id = first_id; id < first_id + 13; ++id) {
        int mine = -1;
        for (std::size_t i = 0; i < sim.particles().num_owned(); ++i)
            if (sim.particles().gid[i] == id) mine = parallel::rank(comm);
        owners.insert(parallel::allreduce(mine, parallel::Op::Max, comm));
    }
    out.owner_ranks_of_cluster = static_cast<int>(owners.size());
    std::int64_t bridges = total_liquid(sim).bridge_count;
    for (int k = 0; k < 1500; ++k) {
        sim.advance();
        const std::int64_t now = total_liquid(sim).bridge_count;
        if (bridges - now == 8) ++out.steps_with_8_ruptures;
        bridges = now;
    }
    out.drift = liquid_drift(sim);
    out.centre_film = testing::film_of(sim, first_id);
    out.kept_bridge = testing::bridge_volume(sim, first_id, first_id + 9);
    out.state = testing::gather_state(sim);
    return out;
}

}  // namespace

TEST_CASE("An event storm across ranks conserves liquid and matches the one-rank run bit for bit",
          "[drivers][liquid][mpi]")
{
    const double film = 0.05 * k_bead_volume;
    const int rank = parallel::rank(MPI_COMM_WORLD), n_ranks = parallel::size(MPI_COMM_WORLD);
    StormRun reference;
    if (rank == 0) reference = run_storm(MPI_COMM_SELF, film, Storm::rupture);
    const StormRun shared = run_storm(MPI_COMM_WORLD, film, Storm::rupture);

    CHECK(shared.steps_with_8_ruptures == 1);  // all eight in one step
    CHECK(std::abs(shared.drift) < 1e-13);
    // The centre took 8 halves: C_D = 0.5 of each spread over its 4 surviving bridges (each
    // started with the partner's film), the rest to its film.
    CHECK_THAT(shared.centre_film, WithinRel(8 * 0.5 * 0.5 * film, 1e-13));
    CHECK_THAT(shared.kept_bridge, WithinRel(film + 8 * 0.5 * 0.5 * film / 4, 1e-13));
    if (n_ranks >= 3) CHECK(shared.owner_ranks_of_cluster >= 3);  // partners on different ranks

    const auto diff = testing::differences_on_root(reference.state, shared.state, MPI_COMM_WORLD);
    CHECK(diff.particle == -1);
    CHECK(diff.contact == -1);
}

TEST_CASE("A bead forming twelve bridges in one step across ranks matches the one-rank run bit for bit",
          "[drivers][liquid][mpi]")
{
    const double film = 0.05 * k_bead_volume;
    const int rank = parallel::rank(MPI_COMM_WORLD), n_ranks = parallel::size(MPI_COMM_WORLD);
    StormRun reference;
    if (rank == 0) reference = run_storm(MPI_COMM_SELF, film, Storm::formation);
    const StormRun shared = run_storm(MPI_COMM_WORLD, film, Storm::formation);
    CHECK(std::abs(shared.drift) < 1e-13);
    if (n_ranks >= 3) CHECK(shared.owner_ranks_of_cluster >= 3);
    // the centre (3 films) fed its partners in id order: the first ones were capped at V_max
    // only if film_centre + film_partner > V_max; all of its film went into bridges
    CHECK(shared.centre_film == 0.0);
    const auto diff = testing::differences_on_root(reference.state, shared.state, MPI_COMM_WORLD);
    CHECK(diff.particle == -1);
    CHECK(diff.contact == -1);
}

TEST_CASE("A wet sheared box keeps its liquid to 1e-12 over 20000 steps and matches one rank bit for bit",
          "[drivers][liquid][mpi]")
{
    const int rank = parallel::rank(MPI_COMM_WORLD);
    const auto spec = testing::sheared_box_spec(true);
    auto run = [&](MPI_Comm comm, long steps, double& worst_drift, std::int64_t& bridges) {
        drivers::Simulation sim(spec, testing::sheared_particles(spec), comm);
        for (long k = 1; k <= steps; ++k) {
            sim.advance();
            if (k % 1000 == 0) {
                worst_drift = std::max(worst_drift, std::abs(liquid_drift(sim)));
                CHECK_FALSE(sim.audit().has_value());
            }
        }
        bridges = total_liquid(sim).bridge_count;
        return testing::gather_state(sim);
    };
    double drift_ref = 0.0, drift = 0.0;
    std::int64_t bridges_ref = 0, bridges = 0;
    testing::RunState reference;
    if (rank == 0) reference = run(MPI_COMM_SELF, 2000, drift_ref, bridges_ref);
    const testing::RunState shared = run(MPI_COMM_WORLD, 2000, drift, bridges);
    const auto diff = testing::differences_on_root(reference, shared, MPI_COMM_WORLD);
    CHECK(diff.particle == -1);
    CHECK(diff.contact == -1);
    CHECK(bridges > 100);

    double long_drift = 0.0;
    std::int64_t long_bridges = 0;
    (void)run(MPI_COMM_WORLD, 20000, long_drift, long_bridges);
    CHECK(long_drift < 1e-12);
    CHECK(long_bridges > 100);
}
