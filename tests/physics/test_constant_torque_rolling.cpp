// The constant-torque rolling law (rolling_model = "constant_torque", LIGGGHTS cdt):
//   M_r = -mu_r R* F_n omega_r / |omega_r| on i, zero at omega_r = 0, no rolling spring.
// On a single contact (both laws), for a sphere rolling on a plane wall, and its known weakness:
// a sphere that should rest chatters about omega_r = 0.
#include "physics/hertz_mindlin.hpp"
#include "physics/linear_spring_dashpot.hpp"
#include "physics_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

using namespace wetdem;
using namespace wetdem::physics;
using namespace wetdem::physics::testing;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

Material constant_torque_glass(double friction, double rolling_friction)
{
    Material m = glass(0.9, friction, rolling_friction);
    m.rolling_model = RollingModel::constant_torque;
    return m;
}

HertzMindlin::Params hertz_wall_params(const Material& m) { return make_params(m, m, PairKind::particle_wall); }
LinearSpringDashpot::Params linear_wall_params(const Material& m)
{
    return make_params(m, m, sphere_mass(), PairKind::particle_wall);
}

// A sphere pair touching along z, no relative motion at the contact point.
PairState resting_pair(const Vec3& omega_rel)
{
    PairState s;
    s.normal = {0.0, 0.0, 1.0};
    s.overlap = 2e-6;
    s.v_contact = {0.0, 0.0, 0.0};
    s.omega_rel = to_lane(omega_rel);
    s.r_eff = 0.5 * k_radius;
    s.m_eff = 0.5 * sphere_mass();
    s.branch_i = s.branch_j = k_radius - 0.5 * s.overlap;
    return s;
}

// The rolling part of a contact's torque on i: torque_on_i = M_r + (-b_i n) x F_t.
Vec3 rolling_torque(const ContactForce& f, const PairState& s)
{
    const Vec3 n = to_vec3(s.normal), f_t = tangential_part(to_vec3(f.force_on_i), n);
    return to_vec3(f.torque_on_i) - (-s.branch_i * n).cross(f_t);
}

// A sphere at its static overlap on the plane z = 0 (gravity -z), moving along +x and spinning
// about +y as rolling without slip demands (v = omega b, b = r - delta).
template <class Law>
MiniSim<Law> sphere_on_flat(const typename Law::Params& wall_params, double static_overlap, double v0)
{
    MiniSim<Law> sim;
    sim.wall_params = wall_params;
    sim.walls.push_back(make_plane_wall(Vec3::Zero(), Vec3::UnitZ()));
    sim.gravity = Vec3(0.0, 0.0, -k_gravity);
    const double b = k_radius - static_overlap;
    sim.add_sphere(Vec3(0.0, 0.0, b), Vec3(v0, 0.0, 0.0), Vec3(0.0, v0 / b, 0.0));
    sim.compute_forces();
    return sim;
}

double hertz_flat_overlap(const HertzMindlin::Params& p)
{
    return hertz_static_overlap(sphere_mass() * k_gravity, k_radius, p.e_eff);
}
double linear_flat_overlap(const LinearSpringDashpot::Params& p) { return sphere_mass() * k_gravity / p.normal_stiffness; }

// What a run of a sphere on the flat wall measured: the mean acceleration between t1 and t2 and,
// at every step from t1 on, how far the wall contact's rolling torque is from -mu_r R* F_n
// omega_r/|omega_r| and how fast the contact point slips.
struct RollingRun {
    double acceleration = 0.0;      ///< (v(t2) - v(t1)) / (t2 - t1), m/s^2
    double worst_magnitude = 0.0;   ///< max | |M_r| / (mu_r R* F_n) - 1 |
    double worst_direction = 0.0;   ///< max | cos(M_r, omega_r) + 1 |
    double max_slip = 0.0;          ///< max |v_x - omega_y b|, m/s
    bool spring_stays_zero = true;  ///< the rolling spring of the wall contact stayed zero
};

template <class Law>
RollingRun roll(MiniSim<Law>& sim, double mu_r, double t1, double t2)
{
    RollingRun out;
    const long n1 = std::lround(t1 / sim.dt), n2 = std::lround(t2 / sim.dt);
    double v1 = 0.0;
    for (long k = 1; k <= n2; ++k) {
        sim.step();
        out.spring_stays_zero = out.spring_stays_zero && sim.wall_contacts.history_of(0, 0).rolling_spring == Vec3::Zero();
        if (k == n1) v1 = sim.store.v[0].x();
        if (k < n1) continue;
        // the wall contact evaluated once more, on a copy of its history, to read its rolling torque
        WallHistory h = sim.wall_contacts.history_of(0, 0);
        PairState s;
        REQUIRE(wall_pair_state(sim.store, 0, sim.walls[0], h, s));
        const ContactForce f = evaluate_contact<Law>(s, sim.wall_params, sim.dt, h);
        const Vec3 m_r = rolling_torque(f, s), omega_r = to_vec3(tangential_part(s.omega_rel, s.normal));
        const double limit = mu_r * s.r_eff * f.normal_force;
        out.worst_magnitude = std::max(out.worst_magnitude, std::abs(m_r.norm() / limit - 1.0));
        out.worst_direction =
            std::max(out.worst_direction, std::abs(m_r.dot(omega_r) / (m_r.norm() * omega_r.norm()) + 1.0));
        out.max_slip = std::max(out.max_slip, std::abs(sim.store.v[0].x() - sim.store.omega[0].y() * s.branch_i));
    }
    out.acceleration = (sim.store.v[0].x() - v1) / (t2 - t1);
    return out;
}

}  // namespace

TEST_CASE("The constant-torque law gives mu_r R* F_n against omega_r, zero at omega_r = 0, and keeps no spring",
          "[physics][rolling]")
{
    const double mu_r = 0.05;
    const Material m = constant_torque_glass(0.3, mu_r);
    auto check = [&](auto law, const auto& params) {
        using Law = decltype(law);
        ContactHistory h;
        h.rolling_spring = Vec3(1e-3, 0.0, 0.0);  // left from an earlier law: cleared, never used
        const PairState s = resting_pair(Vec3(3.0, -4.0, 7.0));  // z is twisting, not rolling
        const ContactForce f = evaluate_contact<Law>(s, params, k_dt, h);
        REQUIRE(f.normal_force > 0.0);
        const Vec3 omega_r(3.0, -4.0, 0.0), torque_on_i = to_vec3(f.torque_on_i);
        // no sliding force (v_contact = 0, no spring), so the torque on i is the rolling torque
        CHECK(to_vec3(tangential_part(f.force_on_i, s.normal)).norm() == 0.0);
        CHECK_THAT(torque_on_i.norm(), WithinRel(mu_r * s.r_eff * f.normal_force, 1e-14));
        CHECK_THAT(torque_on_i.dot(omega_r) / (torque_on_i.norm() * omega_r.norm()), WithinAbs(-1.0, 1e-14));
        CHECK(to_vec3(f.torque_on_j) == -torque_on_i);
        CHECK(h.rolling_spring == Vec3::Zero());

        // twisting only: no rolling, no torque
        ContactHistory h2;
        const ContactForce g = evaluate_contact<Law>(resting_pair(Vec3(0.0, 0.0, 7.0)), params, k_dt, h2);
        CHECK(to_vec3(g.torque_on_i) == Vec3::Zero());
        CHECK(h2.rolling_spring == Vec3::Zero());
    };
    SECTION("Hertz-Mindlin") { check(HertzMindlin{}, make_params(m, m)); }
    SECTION("linear spring-dashpot") { check(LinearSpringDashpot{}, make_params(m, m, 0.5 * sphere_mass())); }
}

TEST_CASE("The pair and wall parameters carry the rolling model", "[physics][rolling]")
{
    const Material spring = glass(0.9, 0.3, 0.01), torque = constant_torque_glass(0.3, 0.01);
    CHECK(make_params(spring, spring).rolling_model == RollingModel::epsd2);
    CHECK(make_params(torque, torque).rolling_model == RollingModel::constant_torque);
    // the wall's law for particle-wall pairs
    CHECK(make_params(spring, torque, PairKind::particle_wall).rolling_model == RollingModel::constant_torque);
    CHECK(make_params(torque, spring, sphere_mass(), PairKind::particle_wall).rolling_model == RollingModel::epsd2);
    // two particle materials must agree
    CHECK_THROWS_AS(make_params(spring, torque), std::invalid_argument);
    CHECK_THROWS_AS(make_params(spring, torque, sphere_mass()), std::invalid_argument);
}


// Rolling without slip on a flat, with the rolling torque M = mu_r R* F_n (R* = r on a plane,
// F_n = m g), the contact point at b = r - delta below the centre, I = (2/5) m r^2:
//   m dv/dt = -F_t,   I domega/dt = F_t b - mu_r r m g,   v = omega b
//   => dv/dt = -mu_r g r b / (2/5 r^2 + b^2) = -(5/7) mu_r g (1 + O(delta/r)).
// The O(delta/r) term is +0.43 delta/r: 9e-5 for Hertz (delta/r = 2e-4), 1e-5 for the linear
// law. What else moves the measured mean deceleration over 0.02..0.1 s: the start-up ringing of
// the normal and sliding springs (periods ~0.1 ms, damped (e = 0.9) long before t1) and
// round-off. The tolerance, 0.05 %, leaves five times the geometric term for these and fails
// for a torque 0.05 % off (measured: 9e-5 Hertz, 3e-6 linear).
TEST_CASE("With the constant-torque law a sphere rolling on a flat wall decelerates at (5/7) mu_r g",
          "[physics][rolling]")
{
    const double mu_r = 0.05, v0 = 0.1, t1 = 0.02, t2 = 0.1;
    const Material m = constant_torque_glass(0.3, mu_r);
    const double expected = -5.0 / 7.0 * mu_r * k_gravity;
    auto check = [&](const RollingRun& r) {
        INFO("measured a = " << r.acceleration << " m/s^2, expected " << expected << "; max slip " << r.max_slip
                             << " m/s; worst | |M_r| / (mu_r R* F_n) - 1 | = " << r.worst_magnitude);
        CHECK_THAT(r.acceleration, WithinRel(expected, 5e-4));
        CHECK(r.max_slip < 1e-3 * v0);  // it rolls, it does not slide
        CHECK(r.worst_magnitude < 1e-12);
        CHECK(r.worst_direction < 1e-12);
        CHECK(r.spring_stays_zero);
    };
    SECTION("Hertz-Mindlin")
    {
        const auto p = hertz_wall_params(m);
        auto sim = sphere_on_flat<HertzMindlin>(p, hertz_flat_overlap(p), v0);
        check(roll(sim, mu_r, t1, t2));
    }
    SECTION("linear spring-dashpot")
    {
        const auto p = linear_wall_params(m);
        auto sim = sphere_on_flat<LinearSpringDashpot>(p, linear_flat_overlap(p), v0);
        check(roll(sim, mu_r, t1, t2));
    }
}

// The known weakness (physics/rolling_resistance.hpp): no rest state. A sphere set down on a flat
// with a tiny spin never comes to rest: the rolling torque, of full strength mu_r r m g, reverses
// every step, and the angular velocity at which the forces are evaluated (the half-step one,
// omega - dt/2 torque / I after the step) swings about zero by ~1.25 mu_r g dt / r.
// (The EPSD2 spring brings it to rest on its rolling spring instead.)
TEST_CASE("With the constant-torque law a sphere on a flat chatters about omega = 0 with amplitude ~ mu_r g dt / r",
          "[physics][rolling]")
{
    const double mu_r = 0.05;
    const double scale = mu_r * k_gravity * k_dt / k_radius;  // 1e-3 rad/s
    const double full_torque = mu_r * k_radius * sphere_mass() * k_gravity;
    const auto p = hertz_wall_params(constant_torque_glass(0.3, mu_r));
    auto sim = sphere_on_flat<HertzMindlin>(p, hertz_flat_overlap(p), 0.0);
    sim.store.omega[0] = Vec3(0.0, 10.0 * scale, 0.0);
    int torque_reversals = 0;
    double min_torque = full_torque, max_spin = 0.0, min_spin = 0.0;
    const int n = 8000;  // 0.02 s
    for (int k = 1; k <= n; ++k) {
        const double torque_before = sim.store.torque[0].y();
        sim.step();
        if (k <= n / 2) continue;
        const double torque = sim.store.torque[0].y();
        torque_reversals += (torque_before > 0.0) != (torque > 0.0);
        min_torque = std::min(min_torque, std::abs(torque));
        const double evaluated_spin = sim.store.omega[0].y() - 0.5 * sim.dt * torque / sphere_inertia();
        max_spin = std::max(max_spin, evaluated_spin);
        min_spin = std::min(min_spin, evaluated_spin);
    }
    INFO("torque reversals in the last " << n / 2 << " steps: " << torque_reversals << "; smallest |torque_y| "
                                         << min_torque << " N m (mu_r r m g = " << full_torque
                                         << "); evaluated omega_y in [" << min_spin << ", " << max_spin
                                         << "] rad/s (mu_r g dt / r = " << scale << ")");
    CHECK(torque_reversals > n / 2 - 10);               // every step
    CHECK(min_torque > 0.99 * full_torque);             // never less than the full torque: no rest
    CHECK(max_spin > 0.5 * scale);                      // swings to both sides ...
    CHECK(min_spin < -0.5 * scale);
    CHECK(std::max(max_spin, -min_spin) < 2.0 * scale); // ... by ~1.25 mu_r g dt / r
}
