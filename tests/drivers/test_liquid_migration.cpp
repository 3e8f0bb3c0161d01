// Liquid bridges in a running simulation (issue #3): formation with proportional draw and the
// V_max cap, rupture at S_c with half of the bridge to each particle and C_D of it spread over
// the particle's other bridges, dry contacts that stay dry. Hand-placed beads of the paper
// (r = 1.25 mm), no gravity; every case runs on 1, 2, 3 and 4 ranks.
#include "drivers/measures.hpp"
#include "drivers/simulation.hpp"
#include "parallel/comm.hpp"
#include "physics/liquid_bridge.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace wetdem;
using Catch::Matchers::WithinRel;
using testing::bead;
using testing::k_bead_volume;

namespace {

constexpr double r = 1.25e-3;
const double v_max = 0.6 * r * r * r;  // beta R^3 with R = r for equal beads
const double theta = 20.0 * k_pi / 180.0;

/// Two beads approaching head-on along x, with films a and b.
struct TwoBeads {
    double a, b;
    double volume_in_contact = -1.0;   // bridge volume while touching
    double separation_last_wet = 0.0;  // surface separation at the last step with a bridge
    double separation_ruptured = 0.0;  // ... at the first step without
    double volume_at_rupture = 0.0;
    double film_a = 0.0, film_b = 0.0; // after the rupture
    double drift = 0.0;
};

void run(TwoBeads& t)
{
    auto spec = testing::wet_box_spec(0.5);
    const double gap = 0.2e-3;
    const std::vector<io::ParticleRecord> beads{bead(1, Vec3(-r - gap / 2, 0, 0), Vec3(0.5, 0, 0), t.a),
                                                bead(2, Vec3(r + gap / 2, 0, 0), Vec3(-0.5, 0, 0), t.b)};
    drivers::Simulation sim(spec, beads, MPI_COMM_WORLD);
    double previous_volume = 0.0, previous_separation = 0.0;
    for (int k = 0; k < 4000; ++k) {
        sim.advance();
        const double volume = testing::bridge_volume(sim, 1, 2);
        const auto state = testing::gather_state(sim);
        std::vector<double> sep{0.0};
        if (parallel::rank(MPI_COMM_WORLD) == 0) sep[0] = (state.particles[1].x - state.particles[0].x).norm() - 2 * r;
        parallel::broadcast(sep, 0, MPI_COMM_WORLD);
        if (sep[0] < 0.0 && t.volume_in_contact < 0.0 && volume > 0.0) t.volume_in_contact = volume;
        if (previous_volume > 0.0 && volume <= 0.0) {
            t.separation_last_wet = previous_separation;
            t.separation_ruptured = sep[0];
            t.volume_at_rupture = previous_volume;
            break;
        }
        previous_volume = volume;
        previous_separation = sep[0];
    }
    t.film_a = testing::film_of(sim, 1);
    t.film_b = testing::film_of(sim, 2);
    t.drift = liquid_drift(sim);
}

}  // namespace

TEST_CASE("Two wet beads meet and part: the bridge takes all their liquid below V_max, half returns to each",
          "[drivers][liquid][mpi]")
{
    TwoBeads t{0.03 * k_bead_volume, 0.07 * k_bead_volume};
    REQUIRE(t.a + t.b < v_max);
    run(t);
    CHECK_THAT(t.volume_in_contact, WithinRel(t.a + t.b, 1e-14));
    REQUIRE(t.volume_at_rupture > 0.0);
    // each film: what it kept (nothing) plus half of the bridge
    CHECK_THAT(t.film_a, WithinRel(0.5 * (t.a + t.b), 1e-14));
    CHECK_THAT(t.film_b, WithinRel(0.5 * (t.a + t.b), 1e-14));
    // rupture exactly when S passes S_c = (1 + theta/2) V^(1/3)
    const double s_c = (1.0 + theta / 2.0) * std::cbrt(t.volume_at_rupture);
    CHECK(t.separation_last_wet <= s_c);
    CHECK(t.separation_ruptured > s_c);
    CHECK(std::abs(t.drift) < 1e-14);
}

TEST_CASE("Two wet beads meet and part: above V_max the bridge draws V_max in proportion to the films",
          "[drivers][liquid][mpi]")
{
    TwoBeads t{0.06 * k_bead_volume, 0.14 * k_bead_volume};
    REQUIRE(t.a + t.b > v_max);
    run(t);
    CHECK_THAT(t.volume_in_contact, WithinRel(v_max, 1e-14));
    const double kept_a = t.a - v_max * t.a / (t.a + t.b), kept_b = t.b - v_max * t.b / (t.a + t.b);
    CHECK_THAT(t.film_a, WithinRel(kept_a + 0.5 * v_max, 1e-14));
    CHECK_THAT(t.film_b, WithinRel(kept_b + 0.5 * v_max, 1e-14));
    CHECK(std::abs(t.drift) < 1e-14);
}

TEST_CASE("A ruptured bridge feeds the other bridge of each bead by C_D V_b / 2, capped at V_max",
          "[drivers][liquid][mpi]")
{
    // Chain A(1) - B(2) - C(3) along x, all touching: bridges A-B and B-C form in the first
    // step (B draws for A first: its partners in id order). A flies off and A-B ruptures.
    const double a = 0.05 * k_bead_volume, b = 0.05 * k_bead_volume, c = 0.10 * k_bead_volume;
    for (double cd : {0.0, 0.5, 1.0}) {
        auto spec = testing::wet_box_spec(cd);
        const std::vector<io::ParticleRecord> beads{bead(1, Vec3(-(2 * r - 5e-6), 0, 0), Vec3(-1.0, 0, 0), a),
                                                    bead(2, Vec3(0, 0, 0), Vec3::Zero(), b),
                                                    bead(3, Vec3(2 * r - 1e-7, 0, 0), Vec3::Zero(), c)};
        drivers::Simulation sim(spec, beads, MPI_COMM_WORLD);
        sim.advance();
        const double v_ab = a + b;  // below V_max: all of both films; B has nothing left for C
        const double v_bc = c * std::min(1.0, v_max / (b + c));
        CHECK_THAT(testing::bridge_volume(sim, 1, 2), WithinRel(v_ab, 1e-14));
        CHECK_THAT(testing::bridge_volume(sim, 2, 3), WithinRel(v_bc, 1e-14));
        for (int k = 0; k < 1500 && testing::bridge_volume(sim, 1, 2) > 0.0; ++k) sim.advance();
        REQUIRE(testing::bridge_volume(sim, 1, 2) <= 0.0);
        const double half = 0.5 * v_ab;
        const double fed = std::min(v_bc + cd * half, v_max);
        const double excess = v_bc + cd * half - fed;
        INFO("C_D = " << cd);
        CHECK_THAT(testing::film_of(sim, 1), WithinRel(half, 1e-13));  // A has no other bridge
        CHECK_THAT(testing::bridge_volume(sim, 2, 3), WithinRel(fed, 1e-13));
        if (cd == 0.0)
            CHECK(testing::film_of(sim, 2) == half);
        else
            CHECK_THAT(testing::film_of(sim, 2), WithinRel((1.0 - cd) * half + excess, 1e-12));
        if (cd == 1.0) CHECK(excess > 0.0);  // the cap was exercised
        CHECK_THAT(testing::film_of(sim, 3), WithinRel(c - v_bc, 1e-12));
        CHECK(std::abs(liquid_drift(sim)) < 1e-14);
    }
}

TEST_CASE("A contact formed with dry films stays dry while it lasts and wets on the next contact",
          "[drivers][liquid][mpi]")
{
    auto spec = testing::wet_box_spec(0.5);
    const std::vector<io::ParticleRecord> beads{bead(1, Vec3(-r - 0.05e-3, 0, 0), Vec3(0.1, 0, 0), 0.0),
                                                bead(2, Vec3(r + 0.05e-3, 0, 0), Vec3(-0.1, 0, 0), 0.0)};
    drivers::Simulation sim(spec, beads, MPI_COMM_WORLD);
    auto touching = [&] {
        const auto h = contact_history(sim, 1, 2);
        return parallel::allreduce(h && h->touching ? 1 : 0, parallel::Op::Max, sim.comm()) == 1;
    };
    int k = 0;
    while (!touching() && k++ < 1000) sim.advance();
    REQUIRE(touching());
    CHECK(testing::bridge_volume(sim, 1, 2) == 0.0);
    const double film = 0.02 * k_bead_volume;
    testing::set_film(sim, 1, film);  // liquid arrives while the dry contact lasts
    testing::set_film(sim, 2, film);
    sim.advance();
    CHECK(touching());
    CHECK(testing::bridge_volume(sim, 1, 2) == 0.0);
    while (touching() && k++ < 2000) sim.advance();
    REQUIRE_FALSE(touching());
    CHECK(testing::bridge_volume(sim, 1, 2) <= 0.0);
    // turn them round: the next contact forms a bridge from both films
    testing::set_velocity(sim, 1, Vec3(0.1, 0, 0));
    testing::set_velocity(sim, 2, Vec3(-0.1, 0, 0));
    while (!touching() && k++ < 4000) sim.advance();
    REQUIRE(touching());
    sim.advance();
    CHECK_THAT(testing::bridge_volume(sim, 1, 2), WithinRel(2 * film, 1e-14));
}

TEST_CASE("With wall bridges on, a wet bead on the floor forms a wall bridge, is held by it and gets it back on rupture",
          "[drivers][liquid][mpi]")
{
    auto spec = testing::wet_box_spec(0.5);
    spec.liquid.wall_bridges = true;
    spec.liquid.wall_beta = 0.1;
    const double film = 0.05 * k_bead_volume;  // more than V_max,w = 0.1 r^3
    const double floor = spec.box.lo.z();
    const std::vector<io::ParticleRecord> beads{bead(1, Vec3(0, 0, floor + r + 0.02e-3), Vec3(0, 0, -0.1), film)};
    drivers::Simulation sim(spec, beads, MPI_COMM_WORLD);
    const double v_max_w = 0.1 * r * r * r;
    for (int k = 0; k < 200; ++k) sim.advance();
    // the bridge took V_max,w and pulls the bead to the floor (f_max = 4 pi r sigma cos theta)
    CHECK_THAT(testing::film_of(sim, 1), WithinRel(film - v_max_w, 1e-14));
    CHECK(std::abs(liquid_drift(sim)) < 1e-15);
    // pull it off fast: the bridge ruptures and all of it returns to the film
    testing::set_velocity(sim, 1, Vec3(0, 0, 2.0));
    for (int k = 0; k < 400; ++k) sim.advance();
    CHECK_THAT(testing::film_of(sim, 1), WithinRel(film, 1e-14));
    CHECK(std::abs(liquid_drift(sim)) < 1e-15);
}

TEST_CASE("Beads that touch at the start get their bridges at once, in proportion to their films",
          "[drivers][liquid][mpi]")
{
    // A packed bed read from a file: its contacts exist before the first step. They are contacts
    // without a bridge, so the bridges form when the run starts, by the same rule as on touching.
    const double a = 0.06 * k_bead_volume, b = 0.14 * k_bead_volume, c = 0.01 * k_bead_volume;
    REQUIRE(a + b > v_max);
    const double overlap = 1e-6;
    const std::vector<io::ParticleRecord> beads{bead(1, Vec3(-r + overlap / 2, 0, 0), Vec3::Zero(), a),
                                                bead(2, Vec3(r - overlap / 2, 0, 0), Vec3::Zero(), b),
                                                bead(3, Vec3(0, 0, 3 * r), Vec3::Zero(), c)};  // apart
    drivers::Simulation sim(testing::wet_box_spec(0.5), beads, MPI_COMM_WORLD);
    CHECK_THAT(testing::bridge_volume(sim, 1, 2), WithinRel(v_max, 1e-14));
    CHECK_THAT(testing::film_of(sim, 1), WithinRel(a - v_max * a / (a + b), 1e-14));
    CHECK_THAT(testing::film_of(sim, 2), WithinRel(b - v_max * b / (a + b), 1e-14));
    CHECK(testing::film_of(sim, 3) == c);
    CHECK(testing::bridge_volume(sim, 1, 3) <= 0.0);  // not listed (-1) or listed without a bridge (0)
    CHECK(std::abs(liquid_drift(sim)) < 1e-15);
}
