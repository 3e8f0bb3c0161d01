// Head-on impacts of the paper's glass beads, sphere-sphere and sphere-wall, for both contact
// laws, driven by velocity Verlet (core/integrator.hpp).
#include "physics/hertz_mindlin.hpp"
#include "physics/linear_spring_dashpot.hpp"
#include "physics_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace wetdem;
using namespace wetdem::physics;
using namespace wetdem::physics::testing;
using Catch::Matchers::WithinRel;

static_assert(is_contact_law<HertzMindlin>::value, "HertzMindlin breaks the contact-law contract");
static_assert(is_contact_law<LinearSpringDashpot>::value, "LinearSpringDashpot breaks the contact-law contract");

namespace {

struct Impact {
    double restitution;  ///< normal rebound speed / approach speed
    double duration;     ///< time with overlap > 0 (crossings interpolated linearly), s
};

// Time at which a quantity changing linearly from `before` (at t - dt) to `after` (at t) is zero.
double crossing_time(double t, double dt, double before, double after) { return t - dt + dt * before / (before - after); }

// Two spheres approaching along x at relative speed v, no gravity; they touch after
// (1 + phase) steps, phase in [0, 1) choosing where in a step the contact begins.
template <class Law>
Impact sphere_sphere_impact(const typename Law::Params& p, double v, double dt, double phase = 0.0)
{
    MiniSim<Law> sim;
    sim.dt = dt;
    sim.pair_params = p;
    const double gap = (1.0 + phase) * v * dt;
    sim.add_sphere(Vec3(k_radius + 0.5 * gap, 0.0, 0.0), Vec3(-0.5 * v, 0.0, 0.0));
    sim.add_sphere(Vec3(-k_radius - 0.5 * gap, 0.0, 0.0), Vec3(0.5 * v, 0.0, 0.0));
    sim.compute_forces();
    double t = 0.0, t_start = -1.0, previous = sim.pair_overlap;
    for (int k = 0; k < 1000000; ++k) {
        sim.step();
        t += dt;
        const double overlap = sim.pair_overlap;
        if (previous <= 0.0 && overlap > 0.0) t_start = crossing_time(t, dt, previous, overlap);
        if (previous > 0.0 && overlap <= 0.0) {
            const double t_end = crossing_time(t, dt, previous, overlap);
            return {(sim.store.v[0].x() - sim.store.v[1].x()) / v, t_end - t_start};
        }
        previous = overlap;
    }
    return {-1.0, -1.0};
}

// A sphere moving at speed v onto the plane z = 0, no gravity; phase as above.
template <class Law>
Impact sphere_wall_impact(const typename Law::Params& p, double v, double dt, double phase = 0.0)
{
    MiniSim<Law> sim;
    sim.dt = dt;
    sim.wall_params = p;
    sim.walls.push_back(make_plane_wall(Vec3::Zero(), Vec3::UnitZ()));
    sim.add_sphere(Vec3(0.0, 0.0, k_radius + (1.0 + phase) * v * dt), Vec3(0.0, 0.0, -v));
    sim.compute_forces();
    auto overlap_now = [&sim] { return wall_contact(sim.walls[0], sim.store.x[0], k_radius).overlap; };
    double t = 0.0, t_start = -1.0, previous = overlap_now();
    for (int k = 0; k < 1000000; ++k) {
        sim.step();
        t += dt;
        const double overlap = overlap_now();
        if (previous <= 0.0 && overlap > 0.0) t_start = crossing_time(t, dt, previous, overlap);
        if (previous > 0.0 && overlap <= 0.0) {
            const double t_end = crossing_time(t, dt, previous, overlap);
            return {sim.store.v[0].z() / v, t_end - t_start};
        }
        previous = overlap;
    }
    return {-1.0, -1.0};
}

// Hertz duration of an undamped impact, 2.868 (m*^2 / (R* E*^2 v))^{1/5}.
double hertz_duration(double m_eff, double r_eff, double e_eff, double v)
{
    return 2.868 * std::pow(m_eff * m_eff / (r_eff * e_eff * e_eff * v), 0.2);
}

// The contact may begin anywhere within a step; these are the phases every impact test samples.
constexpr double k_phases[] = {0.0, 0.25, 0.5, 0.75};

}  // namespace

TEST_CASE("Hertz-Mindlin sphere-sphere impacts rebound with the requested restitution", "[physics]")
{
    for (double e : {0.5, 0.9}) {
        const auto p = make_params(glass(e), glass(e));
        for (double v : {0.05, 0.5}) {
            for (double phase : k_phases) {
                const Impact r = sphere_sphere_impact<HertzMindlin>(p, v, k_dt, phase);
                INFO("e = " << e << ", v = " << v << " m/s, phase " << phase << ": measured " << r.restitution);
                CHECK_THAT(r.restitution, WithinRel(e, 0.01));
            }
        }
    }
}

TEST_CASE("Hertz-Mindlin sphere-wall impacts rebound with the requested restitution", "[physics]")
{
    for (double e : {0.5, 0.9}) {
        const auto p = make_params(glass(e), glass(e), PairKind::particle_wall);
        for (double v : {0.05, 0.5}) {
            for (double phase : k_phases) {
                const Impact r = sphere_wall_impact<HertzMindlin>(p, v, k_dt, phase);
                INFO("e = " << e << ", v = " << v << " m/s, phase " << phase << ": measured " << r.restitution);
                CHECK_THAT(r.restitution, WithinRel(e, 0.01));
            }
        }
    }
}

// The linear law's damping force jumps from 0 to -gamma_n v_n at first touch, so velocity Verlet
// errs in e by O(dt / t_c), with a sign that depends on where in the step the contact begins:
// measured on a wall at e = 0.5, t_c = 1e-4 s: +-1.9 % at dt = 2.5e-6 s (t_c/40), +-0.5 % at
// dt = 5e-7 s, +-0.2 % at dt = 2.5e-7 s. The tests therefore use dt = t_c / 200.
constexpr double k_linear_dt = 5e-7;

TEST_CASE("Linear spring-dashpot impacts rebound with the requested restitution on spheres and walls", "[physics]")
{
    const double m = sphere_mass();
    for (double e : {0.5, 0.9}) {
        const auto pair = make_params(glass(e), glass(e), 0.5 * m);
        const auto wall = make_params(glass(e), glass(e), m, PairKind::particle_wall);
        for (double v : {0.05, 0.5}) {
            for (double phase : k_phases) {
                const Impact rp = sphere_sphere_impact<LinearSpringDashpot>(pair, v, k_linear_dt, phase);
                const Impact rw = sphere_wall_impact<LinearSpringDashpot>(wall, v, k_linear_dt, phase);
                INFO("e = " << e << ", v = " << v << " m/s, phase " << phase << ": pair " << rp.restitution << ", wall "
                            << rw.restitution);
                CHECK_THAT(rp.restitution, WithinRel(e, 0.01));
                CHECK_THAT(rw.restitution, WithinRel(e, 0.01));
            }
        }
    }
}

TEST_CASE("The restitution of a linear contact does not depend on the pair's effective mass", "[physics]")
{
    // One parameter set (k_n from the pair's reference mass) used against a wall, where m* = m.
    const double m = sphere_mass();
    const auto p = make_params(glass(0.5), glass(0.5), 0.5 * m, PairKind::particle_wall);
    for (double phase : k_phases)
        CHECK_THAT(sphere_wall_impact<LinearSpringDashpot>(p, 0.2, k_linear_dt, phase).restitution, WithinRel(0.5, 0.01));
}

TEST_CASE("An undamped Hertz impact lasts 2.868 (m*^2/(R* E*^2 v))^(1/5)", "[physics]")
{
    const Material g = glass(1.0);
    const auto p = make_params(g, g);
    const double e_eff = effective_youngs_modulus(g, g), m = sphere_mass();
    for (double v : {0.05, 0.5}) {
        const Impact pair = sphere_sphere_impact<HertzMindlin>(p, v, k_dt);
        const Impact wall = sphere_wall_impact<HertzMindlin>(make_params(g, g, PairKind::particle_wall), v, k_dt);
        const double expected_pair = hertz_duration(0.5 * m, 0.5 * k_radius, e_eff, v);
        const double expected_wall = hertz_duration(m, k_radius, e_eff, v);
        INFO("v = " << v << ": pair " << pair.duration << " s vs " << expected_pair << " s, wall " << wall.duration
                    << " s vs " << expected_wall << " s; e = " << pair.restitution << ", " << wall.restitution);
        CHECK_THAT(pair.duration, WithinRel(expected_pair, 0.02));
        CHECK_THAT(wall.duration, WithinRel(expected_wall, 0.02));
        CHECK_THAT(pair.restitution, WithinRel(1.0, 1e-3));
    }
}

TEST_CASE("A linear collision lasts the collision time for the reference mass, and sqrt(2) longer on a wall", "[physics]")
{
    const double m = sphere_mass();
    for (double e : {0.5, 0.9}) {
        const Material g = glass(e);  // collision_time 1e-4 s
        const Impact pair = sphere_sphere_impact<LinearSpringDashpot>(make_params(g, g, 0.5 * m), 0.3, 0.1 * k_dt);
        const Impact wall = sphere_wall_impact<LinearSpringDashpot>(make_params(g, g, 0.5 * m, PairKind::particle_wall),
                                                                     0.3, 0.1 * k_dt);
        INFO("e = " << e << ": pair " << pair.duration << " s, wall " << wall.duration << " s");
        CHECK_THAT(pair.duration, WithinRel(1e-4, 2e-3));
        CHECK_THAT(wall.duration, WithinRel(std::sqrt(2.0) * 1e-4, 2e-3));
    }
}
