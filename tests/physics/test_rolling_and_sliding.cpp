// A sphere on an incline (gravity tilted against the plane wall z = 0) and on a flat: rolling
// without slipping, sliding, rolling resistance. Analytic results for a solid sphere,
// I = (2/5) m r^2, slope angle alpha, friction mu, rolling friction mu_r:
//   rolling, no resistance (tan alpha < 7/2 mu):  a = (5/7) g sin alpha
//   sliding (tan alpha > 7/2 mu):  a = g (sin alpha - mu cos alpha),  d omega/dt = 5 mu g cos alpha / (2 r)
//   rolling with resistance (mu_r < tan alpha):  a = (5/7) g (sin alpha - mu_r cos alpha)
//   at rest with resistance (tan alpha < mu_r)
//   rolling on a flat with resistance: deceleration (5/7) mu_r g
#include "physics/hertz_mindlin.hpp"
#include "physics/linear_spring_dashpot.hpp"
#include "physics_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace wetdem;
using namespace wetdem::physics;
using namespace wetdem::physics::testing;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// A sphere resting (at its static overlap) on the plane z = 0, gravity tilted by alpha towards +x.
template <class Law>
MiniSim<Law> sphere_on_incline(const typename Law::Params& wall_params, double alpha, double static_overlap,
                               const Vec3& v0 = Vec3::Zero(), const Vec3& omega0 = Vec3::Zero())
{
    MiniSim<Law> sim;
    sim.wall_params = wall_params;
    sim.walls.push_back(make_plane_wall(Vec3::Zero(), Vec3::UnitZ()));
    sim.gravity = k_gravity * Vec3(std::sin(alpha), 0.0, -std::cos(alpha));
    sim.add_sphere(Vec3(0.0, 0.0, k_radius - static_overlap), v0, omega0);
    sim.compute_forces();
    return sim;
}

double hertz_overlap(const HertzMindlin::Params& p, double alpha)
{
    return hertz_static_overlap(sphere_mass() * k_gravity * std::cos(alpha), k_radius, p.e_eff);
}
double linear_overlap(const LinearSpringDashpot::Params& p, double alpha)
{
    return sphere_mass() * k_gravity * std::cos(alpha) / p.normal_stiffness;
}

// Down-slope velocity, spin about +y, and the slip velocity of the contact point, sampled at t1 and t2.
struct Samples {
    double v1, v2, w1, w2, x1, x2;
    double max_slip = 0.0;  ///< max |v_x - omega_y b| between t1 and t2, m/s
    double max_excursion = 0.0;  ///< max |x - x(0)| over the run, m
};

template <class Law>
Samples run(MiniSim<Law>& sim, double t1, double t2)
{
    Samples s{};
    const long n1 = std::lround(t1 / sim.dt), n2 = std::lround(t2 / sim.dt);
    const double x0 = sim.store.x[0].x();
    for (long k = 1; k <= n2; ++k) {
        sim.step();
        const double b = sim.store.x[0].z();  // centre to contact point
        s.max_excursion = std::max(s.max_excursion, std::abs(sim.store.x[0].x() - x0));
        if (k >= n1) s.max_slip = std::max(s.max_slip, std::abs(sim.store.v[0].x() - sim.store.omega[0].y() * b));
        if (k == n1) {
            s.v1 = sim.store.v[0].x();
            s.w1 = sim.store.omega[0].y();
            s.x1 = sim.store.x[0].x();
        }
    }
    s.v2 = sim.store.v[0].x();
    s.w2 = sim.store.omega[0].y();
    s.x2 = sim.store.x[0].x();
    return s;
}

constexpr double k_t1 = 0.02, k_t2 = 0.1;  // s

}  // namespace

TEST_CASE("A sphere rolls down a gentle incline without slipping at (5/7) g sin(alpha)", "[physics]")
{
    const double mu = 0.3, alpha = 20.0 * k_pi / 180.0;  // tan(alpha) = 0.36 < 3.5 mu
    const Material g = glass(0.9, mu);
    const double expected = 5.0 / 7.0 * k_gravity * std::sin(alpha);
    auto check = [&](const Samples& s) {
        const double a = (s.v2 - s.v1) / (k_t2 - k_t1);
        INFO("measured a = " << a << " m/s^2, expected " << expected << "; max slip " << s.max_slip << " m/s");
        CHECK_THAT(a, WithinRel(expected, 0.005));
        CHECK(s.max_slip < 1e-3 * s.v2);
    };
    SECTION("Hertz-Mindlin")
    {
        const auto p = make_params(g, g, PairKind::particle_wall);
        auto sim = sphere_on_incline<HertzMindlin>(p, alpha, hertz_overlap(p, alpha));
        check(run(sim, k_t1, k_t2));
    }
    SECTION("linear spring-dashpot")
    {
        const auto p = make_params(g, g, sphere_mass(), PairKind::particle_wall);
        auto sim = sphere_on_incline<LinearSpringDashpot>(p, alpha, linear_overlap(p, alpha));
        check(run(sim, k_t1, k_t2));
    }
}

TEST_CASE("A sphere slides down a steep incline at g (sin - mu cos) and spins up at 5 mu g cos / (2 r)", "[physics]")
{
    const double mu = 0.1, alpha = 30.0 * k_pi / 180.0;  // tan(alpha) = 0.58 > 3.5 mu = 0.35
    const Material g = glass(0.9, mu);
    const double expected_a = k_gravity * (std::sin(alpha) - mu * std::cos(alpha));
    const double expected_spin = 5.0 * mu * k_gravity * std::cos(alpha) / (2.0 * k_radius);
    auto check = [&](const Samples& s) {
        const double a = (s.v2 - s.v1) / (k_t2 - k_t1), spin = (s.w2 - s.w1) / (k_t2 - k_t1);
        INFO("measured a = " << a << " (expected " << expected_a << ") m/s^2, d omega/dt = " << spin << " (expected "
                             << expected_spin << ") rad/s^2");
        CHECK_THAT(a, WithinRel(expected_a, 0.005));
        CHECK_THAT(spin, WithinRel(expected_spin, 0.005));
    };
    SECTION("Hertz-Mindlin")
    {
        const auto p = make_params(g, g, PairKind::particle_wall);
        auto sim = sphere_on_incline<HertzMindlin>(p, alpha, hertz_overlap(p, alpha));
        check(run(sim, k_t1, k_t2));
    }
    SECTION("linear spring-dashpot")
    {
        const auto p = make_params(g, g, sphere_mass(), PairKind::particle_wall);
        auto sim = sphere_on_incline<LinearSpringDashpot>(p, alpha, linear_overlap(p, alpha));
        check(run(sim, k_t1, k_t2));
    }
}

TEST_CASE("Rolling resistance holds a sphere at rest on a slope with tan(alpha) < mu_r", "[physics]")
{
    const double mu = 0.3, mu_r = 0.2, alpha = std::atan(0.1);
    const Material g = glass(0.9, mu, mu_r);
    // Free rolling would cover (5/7) g sin(alpha) t^2 / 2 = 3.5 mm in 0.1 s.
    auto check = [&](const Samples& s) {
        INFO("max excursion " << s.max_excursion << " m, final velocity " << s.v2 << " m/s");
        CHECK(s.max_excursion < 1e-6);
        CHECK(std::abs(s.x2 - s.x1) < 1e-6);
    };
    SECTION("Hertz-Mindlin")
    {
        const auto p = make_params(g, g, PairKind::particle_wall);
        auto sim = sphere_on_incline<HertzMindlin>(p, alpha, hertz_overlap(p, alpha));
        check(run(sim, k_t1, k_t2));
    }
    SECTION("linear spring-dashpot")
    {
        const auto p = make_params(g, g, sphere_mass(), PairKind::particle_wall);
        auto sim = sphere_on_incline<LinearSpringDashpot>(p, alpha, linear_overlap(p, alpha));
        check(run(sim, k_t1, k_t2));
    }
}

TEST_CASE("Above tan(alpha) = mu_r a sphere rolls down at (5/7) g (sin - mu_r cos)", "[physics]")
{
    const double mu = 0.3, mu_r = 0.05, alpha = 20.0 * k_pi / 180.0;
    const Material g = glass(0.9, mu, mu_r);
    const auto p = make_params(g, g, PairKind::particle_wall);
    auto sim = sphere_on_incline<HertzMindlin>(p, alpha, hertz_overlap(p, alpha));
    const Samples s = run(sim, k_t1, k_t2);
    const double a = (s.v2 - s.v1) / (k_t2 - k_t1);
    const double expected = 5.0 / 7.0 * k_gravity * (std::sin(alpha) - mu_r * std::cos(alpha));
    INFO("measured a = " << a << " m/s^2, expected " << expected);
    CHECK_THAT(a, WithinRel(expected, 0.005));
}

TEST_CASE("A sphere rolling on a flat wall decelerates at (5/7) mu_r g", "[physics]")
{
    const double mu = 0.3, mu_r = 0.05, v0 = 0.1;
    const Material g = glass(0.9, mu, mu_r);
    const double expected = -5.0 / 7.0 * mu_r * k_gravity;
    auto check = [&](const Samples& s) {
        const double a = (s.v2 - s.v1) / (k_t2 - k_t1);
        INFO("measured a = " << a << " m/s^2, expected " << expected << "; max slip " << s.max_slip << " m/s");
        CHECK_THAT(a, WithinRel(expected, 0.005));
        CHECK(s.max_slip < 1e-3 * s.v2);
    };
    SECTION("Hertz-Mindlin")
    {
        const auto p = make_params(g, g, PairKind::particle_wall);
        const double delta = hertz_overlap(p, 0.0);
        auto sim = sphere_on_incline<HertzMindlin>(p, 0.0, delta, Vec3(v0, 0.0, 0.0),
                                                   Vec3(0.0, v0 / (k_radius - delta), 0.0));
        check(run(sim, k_t1, k_t2));
    }
    SECTION("linear spring-dashpot")
    {
        const auto p = make_params(g, g, sphere_mass(), PairKind::particle_wall);
        const double delta = linear_overlap(p, 0.0);
        auto sim = sphere_on_incline<LinearSpringDashpot>(p, 0.0, delta, Vec3(v0, 0.0, 0.0),
                                                          Vec3(0.0, v0 / (k_radius - delta), 0.0));
        check(run(sim, k_t1, k_t2));
    }
}
