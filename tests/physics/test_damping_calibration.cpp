// Calibration of the damping of the clipped normal laws (physics/damping_calibration.hpp) and the
// material helpers (physics/material.hpp).
#include "core/vec3.hpp"
#include "physics/damping_calibration.hpp"
#include "physics/material.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace wetdem::physics;
using wetdem::k_pi;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {


// Closed form for the clipped linear law, zeta < 1/sqrt(2) (Schwager & Poschel 2007): the force
// vanishes at omega_d t = pi - atan(2 zeta omega_d / (1 - 2 zeta^2)), where x' = -exp(-zeta t),
// and x = 2 zeta exp(-zeta t), so the overlap closes 2 zeta later.
struct ClosedForm {
    double restitution, duration;
};
ClosedForm clipped_linear_closed_form(double zeta)
{
    const double omega_d = std::sqrt(1.0 - zeta * zeta);
    const double t_end = (k_pi - std::atan(2.0 * zeta * omega_d / (1.0 - 2.0 * zeta * zeta))) / omega_d;
    return {std::exp(-zeta * t_end), t_end + 2.0 * zeta};
}

// A second, cruder solution of the Hertz ODE x'' = -max(x^{3/2} + a x^{1/4} x', 0) with fixed
// steps of the midpoint rule and the end found by linear interpolation; independent of the
// production integrator.
double crude_hertz_restitution(double a)
{
    const double h = 2e-6;
    double x = 0.0, v = 1.0;
    auto force = [a](double xx, double vv) {
        const double xp = std::max(xx, 0.0);
        return xp * std::sqrt(xp) + a * std::sqrt(std::sqrt(xp)) * vv;
    };
    for (long k = 0; k < 100000000; ++k) {
        const double xm = x + 0.5 * h * v, vm = v - 0.5 * h * std::max(force(x, v), 0.0);
        const double xn = x + h * vm, vn = v - h * std::max(force(xm, vm), 0.0);
        if (vn < 0.0 && (xn <= 0.0 || force(xn, vn) <= 0.0)) return -vn;
        x = xn;
        v = vn;
    }
    return -1.0;
}

}  // namespace

TEST_CASE("The clipped linear impact matches the closed form of Schwager and Poschel", "[physics]")
{
    for (double zeta : {0.01, 0.05, 0.2, 0.4, 0.65}) {
        const ImpactResult r = linear_impact(zeta);
        const ClosedForm exact = clipped_linear_closed_form(zeta);
        INFO("zeta = " << zeta);
        CHECK_THAT(r.restitution, WithinAbs(exact.restitution, 1e-10));
        CHECK_THAT(r.duration, WithinAbs(exact.duration, 1e-9));
    }
}

TEST_CASE("The undamped Hertz impact is elastic and lasts the Beta-function time", "[physics]")
{
    // tau_c = 2 x_max (2/5) B(2/5, 1/2), x_max = (5/4)^{2/5}
    const double x_max = std::pow(1.25, 0.4);
    const double tau_c = 2.0 * x_max * 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
    const ImpactResult r = hertz_impact(0.0);
    CHECK_THAT(r.restitution, WithinAbs(1.0, 1e-10));
    CHECK_THAT(r.duration, WithinAbs(tau_c, 1e-9));
}

TEST_CASE("The Hertz impact agrees with an independent fine-step solution", "[physics]")
{
    for (double a : {0.05, 0.6}) {
        INFO("a = " << a);
        CHECK_THAT(hertz_impact(a).restitution, WithinAbs(crude_hertz_restitution(a), 2e-6));
    }
}

TEST_CASE("The calibrated damping gives the requested restitution to 1e-6 for both laws", "[physics]")
{
    for (double e : {0.05, 0.3, 0.5, 0.7, 0.9, 0.99}) {
        INFO("e = " << e);
        const double c = hertz_damping_factor(e);
        CHECK_THAT(hertz_impact(std::sqrt(1.5) * c).restitution, WithinAbs(e, 1e-9));
        const double zeta = linear_damping_ratio(e);
        CHECK_THAT(linear_impact(zeta).restitution, WithinAbs(e, 1e-9));
        if (zeta < 0.7) CHECK_THAT(clipped_linear_closed_form(zeta).restitution, WithinAbs(e, 1e-9));
        CHECK(linear_contact_duration(e) == linear_impact(zeta).duration);
    }
    CHECK(hertz_damping_factor(1.0) == 0.0);
    CHECK(linear_damping_ratio(1.0) == 0.0);
}

TEST_CASE("The calibration is deterministic", "[physics]")
{
    CHECK(hertz_damping_factor(0.9) == hertz_damping_factor(0.9));
    CHECK(linear_damping_ratio(0.5) == linear_damping_ratio(0.5));
}

TEST_CASE("The textbook damping ratio misses the requested restitution of the clipped law", "[physics]")
{
    // zeta = -ln e / sqrt(pi^2 + ln^2 e) gives e only without clipping; clipped it rebounds faster.
    const double e = 0.5;
    const double textbook = -std::log(e) / std::sqrt(k_pi * k_pi + std::log(e) * std::log(e));
    CHECK(linear_impact(textbook).restitution > 1.05 * e);
    CHECK(linear_damping_ratio(e) > 1.1 * textbook);
}

TEST_CASE("A restitution outside (0, 1] is rejected", "[physics]")
{
    CHECK_THROWS_AS(hertz_damping_factor(0.0), std::invalid_argument);
    CHECK_THROWS_AS(hertz_damping_factor(1.2), std::invalid_argument);
    CHECK_THROWS_AS(linear_damping_ratio(-0.1), std::invalid_argument);
    CHECK_THROWS_AS(linear_damping_ratio(std::nan("")), std::invalid_argument);
}

TEST_CASE("Effective moduli of one material reduce to the single-material formulas", "[physics]")
{
    Material m;
    m.youngs_modulus = 63e6;
    m.poisson_ratio = 0.21;
    CHECK_THAT(effective_youngs_modulus(m, m), WithinRel(63e6 / (2.0 * (1.0 - 0.21 * 0.21)), 1e-14));
    CHECK_THAT(effective_shear_modulus(m, m), WithinRel(63e6 / (4.0 * (2.0 - 0.21) * (1.0 + 0.21)), 1e-14));
    Material rigid = m;
    rigid.youngs_modulus = 1e30;  // a rigid wall leaves the particle's own compliance
    CHECK_THAT(effective_youngs_modulus(m, rigid), WithinRel(63e6 / (1.0 - 0.21 * 0.21), 1e-12));
}
