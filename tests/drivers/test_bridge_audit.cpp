// The run-time liquid audit (issue #13, point 4): after a few hundred steps of a wet sheared box
// it passes; a copy of a cross-rank bridge changed in one bit on one rank, a negative share and
// a NaN share of an owned particle each stop it with one message, the same on every rank,
// naming the pair and the step. On one rank there are no cross-rank bridges: the share checks
// are tested alone.
#include "drivers/measures.hpp"
#include "drivers/simulation.hpp"
#include "parallel/comm.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <set>

using namespace wetdem;

namespace {

/// Rank 0's text, on every rank.
std::string root_text(std::string text, MPI_Comm comm)
{
    parallel::broadcast(text, 0, comm);
    return text;
}

/// The lowest wet pair of this rank whose ends are owned / a ghost as asked (`cross`: one end a
/// ghost; otherwise the first end owned), or nullptr.
std::pair<PairKey, ContactHistory*> pick_bridge(drivers::Simulation& sim, bool cross)
{
    const ParticleStore& s = sim.particles();
    std::set<GlobalId> ghosts(s.gid.begin() + static_cast<std::ptrdiff_t>(s.num_owned()), s.gid.end());
    std::pair<PairKey, ContactHistory*> best{{0, 0}, nullptr};
    for (const auto& [key, h] : sim.listed_pairs_for_test()) {
        if (!h->wet) continue;
        const bool first_ghost = ghosts.count(key.first) > 0, second_ghost = ghosts.count(key.second) > 0;
        if (cross ? first_ghost == second_ghost : first_ghost) continue;
        if (best.second == nullptr || key.first < best.first.first ||
            (key.first == best.first.first && key.second < best.first.second))
            best = {key, h};
    }
    return best;
}

/// The lowest rank that has such a bridge (size if none), on every rank.
int first_rank_with(drivers::Simulation& sim, bool cross)
{
    const int me = parallel::rank(sim.comm());
    return parallel::allreduce(pick_bridge(sim, cross).second != nullptr ? me : parallel::size(sim.comm()),
                               parallel::Op::Min, sim.comm());
}

bool names(const std::string& message, const std::string& part) { return message.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("The liquid audit names a corrupted copy of a cross-rank bridge and a bad share on every rank",
          "[drivers][liquid][mpi]")
{
    const MPI_Comm comm = MPI_COMM_WORLD;
    const int me = parallel::rank(comm), n_ranks = parallel::size(comm);
    const auto spec = testing::sheared_box_spec(true);
    drivers::Simulation sim(spec, testing::sheared_particles(spec), comm);
    for (int k = 0; k < 300; ++k) sim.advance();
    const auto clean = sim.audit();
    CHECK_FALSE(clean.has_value());
    REQUIRE(total_liquid(sim).bridge_count > 20);
    const std::string at_step = "audit at step 300: ";

    SECTION("a copy of a cross-rank bridge differs in one bit, or in its flags")
    {
        const int corrupter = first_rank_with(sim, true);
        if (n_ranks == 1) {
            CHECK(corrupter == 1);  // no cross-rank bridge on one rank: the share checks below still run
        } else {
            REQUIRE(corrupter < n_ranks);
            auto [key, h] = pick_bridge(sim, true);
            std::vector<unsigned long long> ids{me == corrupter ? key.first : 0ULL, me == corrupter ? key.second : 0ULL};
            parallel::allreduce(ids, parallel::Op::Max, comm);
            const std::string pair = "bridge between particles " + std::to_string(ids[0]) + " and " + std::to_string(ids[1]);

            const ContactHistory saved = me == corrupter ? *h : ContactHistory{};
            if (me == corrupter) h->share_second = std::nextafter(h->share_second, 1.0);
            const auto failure = sim.audit();
            REQUIRE(failure.has_value());
            CHECK(*failure == root_text(*failure, comm));
            CHECK(names(*failure, at_step + "the copies of the " + pair + " on ranks "));
            CHECK(names(*failure, "rank " + std::to_string(corrupter) + ": "));
            if (me == corrupter) *h = saved;
            CHECK_FALSE(sim.audit().has_value());

            if (me == corrupter) h->wet = false;  // this rank no longer sends it: the other end finds it
            const auto flags = sim.audit();
            REQUIRE(flags.has_value());
            CHECK(*flags == root_text(*flags, comm));
            CHECK(names(*flags, at_step + "the copies of the " + pair));
            CHECK(names(*flags, ", dry"));
            if (me == corrupter) *h = saved;
            CHECK_FALSE(sim.audit().has_value());
        }
    }

    SECTION("a negative and a NaN share of an owned particle")
    {
        const int corrupter = first_rank_with(sim, false);
        REQUIRE(corrupter < n_ranks);
        auto [key, h] = pick_bridge(sim, false);  // first end owned here
        std::vector<unsigned long long> ids{me == corrupter ? key.first : 0ULL, me == corrupter ? key.second : 0ULL};
        parallel::allreduce(ids, parallel::Op::Max, comm);
        const std::string about = at_step + "particle " + std::to_string(ids[0]) + " has ";
        const std::string pair = " of its bridge with particle " + std::to_string(ids[1]) + " (rank " +
                                 std::to_string(corrupter) + ")";
        const double saved = me == corrupter ? h->share_first : 0.0;
        for (const double bad : {-1e-18, std::numeric_limits<double>::quiet_NaN()}) {
            if (me == corrupter) h->share_first = bad;
            const auto failure = sim.audit();
            REQUIRE(failure.has_value());
            CHECK(*failure == root_text(*failure, comm));
            CHECK(names(*failure, about + (std::isnan(bad) ? "a non-finite share" : "a negative share")));
            CHECK(names(*failure, pair));
            if (me == corrupter) h->share_first = saved;
        }
        CHECK_FALSE(sim.audit().has_value());
    }
}
