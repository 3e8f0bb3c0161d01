// Single evaluations of the contact laws: Coulomb limit and truncation of the sliding spring,
// rolling limit, rotation of the springs into a new contact plane, momentum balance, parameters.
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

// A sphere pair touching along z with overlap delta and relative contact velocity v_contact.
PairState touching_pair(double delta, const Vec3& v_contact, const Vec3& normal = Vec3::UnitZ())
{
    PairState s;
    s.normal = to_lane(normal);
    s.overlap = delta;
    s.v_contact = to_lane(v_contact);
    s.omega_rel = {0.0, 0.0, 0.0};
    s.r_eff = 0.5 * k_radius;
    s.m_eff = 0.5 * sphere_mass();
    s.branch_i = k_radius - 0.5 * delta;
    s.branch_j = k_radius - 0.5 * delta;
    return s;
}

double hertz_tangential_stiffness(const HertzMindlin::Params& p, const PairState& s)
{
    return 8.0 * p.g_eff * std::sqrt(s.r_eff * s.overlap);
}
double hertz_normal_stiffness(const HertzMindlin::Params& p, const PairState& s)
{
    return 2.0 * p.e_eff * std::sqrt(s.r_eff * s.overlap);
}

Vec3 tangential_force(const ContactForce& f, const Lane3<double>& n)
{
    return to_vec3(tangential_part(f.force_on_i, n));
}

}  // namespace

TEST_CASE("Both contact laws satisfy the contact-law contract at compile time", "[physics]")
{
    STATIC_REQUIRE(is_contact_law<HertzMindlin>::value);
    STATIC_REQUIRE(is_contact_law<LinearSpringDashpot>::value);
    STATIC_REQUIRE(std::is_trivially_copyable_v<HertzMindlin::Params>);
    STATIC_REQUIRE(std::is_trivially_copyable_v<LinearSpringDashpot::Params>);
}

TEST_CASE("A static Hertz contact pushes with 4/3 E* sqrt(R*) delta^(3/2)", "[physics]")
{
    const auto p = make_params(glass(0.9), glass(0.9));
    const PairState s = touching_pair(2e-6, Vec3::Zero());
    ContactHistory h;
    const ContactForce f = evaluate_contact<HertzMindlin>(s, p, k_dt, h);
    const double expected = 4.0 / 3.0 * p.e_eff * std::sqrt(s.r_eff) * std::pow(s.overlap, 1.5);
    CHECK_THAT(f.normal_force, WithinRel(expected, 1e-12));
    CHECK_THAT(f.force_on_i.z, WithinRel(expected, 1e-12));
    CHECK(to_vec3(f.torque_on_i).norm() == 0.0);
}

TEST_CASE("A receding contact whose damping exceeds its elastic force exerts no pull", "[physics]")
{
    const auto p = make_params(glass(0.3), glass(0.3));
    const PairState s = touching_pair(1e-9, Vec3(0.0, 0.0, 1.0));  // tiny overlap, separating fast
    ContactHistory h;
    const ContactForce f = evaluate_contact<HertzMindlin>(s, p, k_dt, h);
    CHECK(f.normal_force == 0.0);
    CHECK(to_vec3(f.force_on_i).norm() == 0.0);
}

TEST_CASE("A sliding Hertz contact is capped at mu F_n and its spring is truncated to carry the cap", "[physics]")
{
    const double mu = 0.3;
    const auto p = make_params(glass(0.9, mu), glass(0.9, mu));
    const PairState s = touching_pair(2e-6, Vec3(0.02, 0.01, 0.0));
    ContactHistory h;
    h.tangential_spring = Vec3(3e-5, 1e-5, 0.0);  // far beyond the sliding limit
    const ContactForce f = evaluate_contact<HertzMindlin>(s, p, k_dt, h);
    const Vec3 f_t = tangential_force(f, s.normal);
    const double s_t = hertz_tangential_stiffness(p, s);
    REQUIRE(f.normal_force > 0.0);
    CHECK(f_t.norm() <= mu * f.normal_force * (1.0 + 1e-12));
    CHECK_THAT(f_t.norm(), WithinRel(mu * f.normal_force, 1e-12));
    // the spring alone now carries the capped force
    CHECK_THAT((-s_t * h.tangential_spring - f_t).norm(), WithinAbs(0.0, 1e-12 * f_t.norm()));
    CHECK_THAT(h.tangential_spring.dot(to_vec3(s.normal)), WithinAbs(0.0, 1e-20));
    // the truncated spring keeps the direction of the trial force (spring + damping)
    const Vec3 v_contact = to_vec3(s.v_contact);
    const Vec3 trial = -s_t * (Vec3(3e-5, 1e-5, 0.0) + k_dt * v_contact) -
                       p.damping_factor * std::sqrt(s.m_eff * s_t) * v_contact;
    CHECK_THAT(f_t.normalized().dot(trial.normalized()), WithinRel(1.0, 1e-12));
}

TEST_CASE("A sliding linear contact is capped at mu F_n and its spring is truncated to carry the cap", "[physics]")
{
    const double mu = 0.4;
    const auto p = make_params(glass(0.5, mu), glass(0.5, mu), 0.5 * sphere_mass());
    const PairState s = touching_pair(2e-6, Vec3(-0.05, 0.0, -0.01));
    ContactHistory h;
    h.tangential_spring = Vec3(-1e-4, 2e-5, 0.0);
    const ContactForce f = evaluate_contact<LinearSpringDashpot>(s, p, k_dt, h);
    const Vec3 f_t = tangential_force(f, s.normal);
    REQUIRE(f.normal_force > p.normal_stiffness * s.overlap);  // approaching: damping adds
    CHECK(f_t.norm() <= mu * f.normal_force * (1.0 + 1e-12));
    CHECK_THAT(f_t.norm(), WithinRel(mu * f.normal_force, 1e-12));
    CHECK_THAT((-p.tangential_stiffness * h.tangential_spring - f_t).norm(), WithinAbs(0.0, 1e-12 * f_t.norm()));
}

TEST_CASE("A sticking contact's spring grows by v_t dt and pushes back with -S_t xi - damping", "[physics]")
{
    const auto p = make_params(glass(0.9), glass(0.9));
    const PairState s = touching_pair(2e-6, Vec3(1e-3, 0.0, 0.0));
    ContactHistory h;
    h.tangential_spring = Vec3(1e-9, 0.0, 0.0);
    const ContactForce f = evaluate_contact<HertzMindlin>(s, p, k_dt, h);
    const double s_t = hertz_tangential_stiffness(p, s);
    CHECK_THAT(h.tangential_spring.x(), WithinRel(1e-9 + 1e-3 * k_dt, 1e-12));
    const double expected = -s_t * h.tangential_spring.x() - p.damping_factor * std::sqrt(s.m_eff * s_t) * 1e-3;
    CHECK_THAT(f.force_on_i.x, WithinRel(expected, 1e-12));
    CHECK(std::abs(f.force_on_i.x) < p.friction * f.normal_force);
}

TEST_CASE("Both springs are turned into the new contact plane, keeping their length, when the normal rotates", "[physics]")
{
    const double angle = 0.3;
    const Vec3 n_new(std::sin(angle), 0.0, std::cos(angle));
    const Vec3 spring(1e-8, 2e-8, 0.0), rolling(0.0, 3e-4, 0.0);  // both in the old plane (normal z)
    auto check_springs = [&](const ContactHistory& h) {
        CHECK_THAT(h.tangential_spring.dot(n_new), WithinAbs(0.0, 1e-15 * spring.norm()));
        CHECK_THAT(h.tangential_spring.norm(), WithinRel(spring.norm(), 1e-14));
        CHECK_THAT(h.rolling_spring.dot(n_new), WithinAbs(0.0, 1e-15 * rolling.norm()));
        CHECK_THAT(h.rolling_spring.norm(), WithinRel(rolling.norm(), 1e-14));
        // the turned spring is the normalised projection of the old one
        const Vec3 projected = tangential_part(spring, n_new);
        CHECK_THAT(h.tangential_spring.normalized().dot(projected.normalized()), WithinRel(1.0, 1e-14));
    };
    SECTION("Hertz-Mindlin")
    {
        const auto p = make_params(glass(0.9, 0.3, 0.5), glass(0.9, 0.3, 0.5));
        const PairState s = touching_pair(5e-6, Vec3::Zero(), n_new);
        ContactHistory h;
        h.tangential_spring = spring;
        h.rolling_spring = rolling;
        const ContactForce f = evaluate_contact<HertzMindlin>(s, p, k_dt, h);
        check_springs(h);
        // still sticking: the force is the turned spring's
        const Vec3 f_t = tangential_force(f, to_lane(n_new));
        CHECK_THAT((f_t + hertz_tangential_stiffness(p, s) * h.tangential_spring).norm(), WithinAbs(0.0, 1e-12 * f_t.norm()));
    }
    SECTION("linear spring-dashpot")
    {
        const auto p = make_params(glass(0.9, 0.3, 0.5), glass(0.9, 0.3, 0.5), 0.5 * sphere_mass());
        const PairState s = touching_pair(5e-6, Vec3::Zero(), n_new);
        ContactHistory h;
        h.tangential_spring = spring;
        h.rolling_spring = rolling;
        const ContactForce f = evaluate_contact<LinearSpringDashpot>(s, p, k_dt, h);
        check_springs(h);
        const Vec3 f_t = tangential_force(f, to_lane(n_new));
        CHECK_THAT((f_t + p.tangential_stiffness * h.tangential_spring).norm(), WithinAbs(0.0, 1e-12 * f_t.norm()));
    }
}

TEST_CASE("The rolling torque is limited to mu_r R* F_n and its spring truncated to match", "[physics]")
{
    const double mu_r = 0.05;
    const auto p = make_params(glass(0.9, 0.3, mu_r), glass(0.9, 0.3, mu_r));
    PairState s = touching_pair(2e-6, Vec3::Zero());
    s.omega_rel = {5.0, -2.0, 7.0};  // the normal part (z) is twisting, not rolling
    ContactHistory h;
    h.rolling_spring = Vec3(0.1, 0.0, 0.0);
    const ContactForce f = evaluate_contact<HertzMindlin>(s, p, k_dt, h);
    const double limit = mu_r * s.r_eff * f.normal_force;
    const double k_r = 2.25 * hertz_normal_stiffness(p, s) * mu_r * mu_r * s.r_eff * s.r_eff;
    // no sliding force, so the whole torque on i is the rolling torque
    CHECK(tangential_force(f, s.normal).norm() == 0.0);
    CHECK_THAT(to_vec3(f.torque_on_i).norm(), WithinRel(limit, 1e-12));
    CHECK_THAT((to_vec3(f.torque_on_i) + k_r * h.rolling_spring).norm(), WithinAbs(0.0, 1e-12 * limit));
    CHECK(to_vec3(f.torque_on_j) == -to_vec3(f.torque_on_i));
    CHECK(h.rolling_spring.z() == 0.0);
}

TEST_CASE("Below its limit the rolling spring grows by the rolling part of omega_rel dt", "[physics]")
{
    const double mu_r = 0.05;
    const auto p = make_params(glass(0.9, 0.3, mu_r), glass(0.9, 0.3, mu_r), 0.5 * sphere_mass());
    PairState s = touching_pair(2e-6, Vec3::Zero());
    s.omega_rel = {1.0, 0.0, 40.0};
    ContactHistory h;
    const ContactForce f = evaluate_contact<LinearSpringDashpot>(s, p, k_dt, h);
    CHECK_THAT(h.rolling_spring.x(), WithinRel(1.0 * k_dt, 1e-14));
    CHECK(h.rolling_spring.z() == 0.0);
    const double k_r = 2.25 * p.normal_stiffness * mu_r * mu_r * s.r_eff * s.r_eff;
    CHECK_THAT(f.torque_on_i.x, WithinRel(-k_r * k_dt, 1e-12));
}

TEST_CASE("A sphere pair's contact forces and torques conserve linear and angular momentum", "[physics]")
{
    const Vec3 x_i(1e-4, 2e-4, 2.3e-3), x_j(-2e-4, 1e-4, -1e-4);
    const double r_i = 1.25e-3, r_j = 1.3e-3;
    const Vec3 v_i(0.1, -0.2, -0.3), v_j(-0.05, 0.1, 0.2);
    const PairState s = sphere_pair_state(to_lane(Vec3(x_i - x_j)), to_lane(Vec3(v_i - v_j)),
                                          to_lane(Vec3(30.0, -10.0, 5.0)), to_lane(Vec3(-20.0, 15.0, 2.0)), r_i, r_j,
                                          sphere_mass(r_i), sphere_mass(r_j));
    REQUIRE(s.overlap > 0.0);
    auto check = [&](const ContactForce& f) {
        // angular momentum about the origin: x_i x F + T_i + x_j x (-F) + T_j = 0
        const Vec3 force = to_vec3(f.force_on_i);
        const Vec3 total = x_i.cross(force) + to_vec3(f.torque_on_i) - x_j.cross(force) + to_vec3(f.torque_on_j);
        CHECK_THAT(total.norm(), WithinAbs(0.0, 1e-12 * force.norm() * k_radius));
        CHECK(tangential_force(f, s.normal).norm() > 0.0);
    };
    ContactHistory h1, h2;
    h1.tangential_spring = h2.tangential_spring = Vec3(1e-8, -2e-8, 0.0);
    check(evaluate_contact<HertzMindlin>(s, make_params(glass(0.7, 0.3, 0.1), glass(0.7, 0.3, 0.1)), k_dt, h1));
    check(evaluate_contact<LinearSpringDashpot>(s, make_params(glass(0.7, 0.3, 0.1), glass(0.7, 0.3, 0.1), 1e-5),
                                                k_dt, h2));
}

TEST_CASE("Pair parameters take the mean for particle pairs and the wall's friction for wall pairs", "[physics]")
{
    Material particle = glass(0.9, 0.3, 0.01), wall = glass(0.7, 0.5, 0.02);
    wall.youngs_modulus = 2e9;
    const auto pp = make_params(particle, wall);
    CHECK_THAT(pp.friction, WithinRel(0.4, 1e-15));
    CHECK_THAT(pp.rolling_friction, WithinRel(0.015, 1e-15));
    CHECK(pp.damping_factor == hertz_damping_factor(0.8));
    const auto pw = make_params(particle, wall, PairKind::particle_wall);
    CHECK(pw.friction == 0.5);
    CHECK(pw.rolling_friction == 0.02);
    CHECK(pw.e_eff == effective_youngs_modulus(particle, wall));
    CHECK(pw.g_eff == effective_shear_modulus(particle, wall));
    Material bad = particle;
    bad.poisson_ratio = 0.6;
    CHECK_THROWS_AS(make_params(bad, particle), std::invalid_argument);
}

TEST_CASE("Linear parameters come from the stiffness or from the collision time and reference mass", "[physics]")
{
    Material a = glass(0.9);  // collision time 1e-4 s, k_t / k_n = 2/7
    const double m_ref = 1e-5;
    const auto from_time = make_params(a, a, m_ref);
    const double tau = linear_contact_duration(0.9);
    CHECK_THAT(from_time.normal_stiffness, WithinRel(m_ref * tau * tau / 1e-8, 1e-14));
    CHECK_THAT(from_time.tangential_stiffness, WithinRel(2.0 / 7.0 * from_time.normal_stiffness, 1e-14));
    CHECK(from_time.damping_ratio == linear_damping_ratio(0.9));
    CHECK(from_time.tangential_damping_ratio == from_time.damping_ratio);

    Material stiff = a;
    stiff.collision_time = 0.0;
    stiff.stiffness = 500.0;
    Material wall = stiff;
    wall.stiffness = 0.0;  // unset on the wall: the particle's value is used
    wall.friction = 0.6;
    const auto pw = make_params(stiff, wall, m_ref, PairKind::particle_wall);
    CHECK(pw.normal_stiffness == 500.0);
    CHECK(pw.friction == 0.6);

    CHECK_THROWS_AS(make_params(stiff, a, m_ref), std::invalid_argument);  // stiffness and collision time
    Material none = stiff;
    none.stiffness = 0.0;
    CHECK_THROWS_AS(make_params(none, none, m_ref), std::invalid_argument);
    CHECK_THROWS_AS(make_params(a, a, 0.0), std::invalid_argument);
    Material no_ratio = a;
    no_ratio.tangential_stiffness_ratio = 0.0;
    CHECK_THROWS_AS(make_params(no_ratio, no_ratio, m_ref), std::invalid_argument);
}
