// The viscous bridge force against its formula (Pitois, Moucheront and Chateau 2000):
// F_v = 6 pi eta R*^2 (v_n / s) [1 - 1/sqrt(1 + V_b / (pi R* s^2))]^2, R* = r_i r_j / (r_i + r_j),
// s = max(S, s_min); its limits (Reynolds' force for an unbounded bridge, nothing without
// liquid), the cut-off, its sign, and its symmetry in the two beads, alone and in the bridge loop.
#include "physics/bridge_batch.hpp"
#include "physics/viscous_bridge.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace wetdem;
using namespace wetdem::physics;
using Catch::Matchers::WithinRel;

namespace {

constexpr double k_eta = 0.05;     // Pa s
constexpr double k_s_min = 1e-6;   // m
const ViscousBridgeParams k_viscous{k_eta, k_s_min};

/// The formula as printed, with the cancelling 1 - 1/sqrt(1 + q), in long double.
double pitois(double r_star, double volume, double s, double v_n)
{
    const long double q = volume / (static_cast<long double>(k_pi) * r_star * s * s);
    const long double x = 1.0L - 1.0L / std::sqrt(1.0L + q);
    return static_cast<double>(6.0L * static_cast<long double>(k_pi) * k_eta * r_star * r_star * (v_n / s) * x * x);
}

}  // namespace

TEST_CASE("The viscous bridge force follows the Pitois formula over separations, volumes and speeds",
          "[physics][liquid][viscous]")
{
    const double r_star = viscous_radius(1.0e-3, 1.5e-3);
    REQUIRE_THAT(r_star, WithinRel(0.6e-3, 1e-15));
    for (double s : {2e-6, 1e-5, 1e-4, 5e-4})
        for (double volume : {1e-13, 1e-11, 5e-10})
            for (double v_n : {-0.3, -1e-3, 2e-2}) {
                INFO("s = " << s << ", V_b = " << volume << ", v_n = " << v_n);
                CHECK_THAT(viscous_bridge_force(k_viscous, r_star, volume, s, v_n), WithinRel(pitois(r_star, volume, s, v_n), 1e-12));
            }
    // for equal beads of radius r the paper's (3/2) pi eta r^2 (v / s) [1 - 1/sqrt(1 + 2 V / (pi r s^2))]^2
    const double r = 1.25e-3, volume = 3e-10, s = 4e-5, v = 0.01;
    const double x = 1.0 - 1.0 / std::sqrt(1.0 + 2.0 * volume / (k_pi * r * s * s));
    CHECK_THAT(viscous_bridge_force(k_viscous, viscous_radius(r, r), volume, s, v),
               WithinRel(1.5 * k_pi * k_eta * r * r * (v / s) * x * x, 1e-12));
}

TEST_CASE("An unbounded bridge gives Reynolds' lubrication force, an empty one none", "[physics][liquid][viscous]")
{
    const double r_star = 0.625e-3, s = 2e-5, v_n = -0.05;
    const double reynolds = 6.0 * k_pi * k_eta * r_star * r_star * v_n / s;
    // X = 1 - 1/sqrt(1 + q) -> 1 - q^(-1/2): the force approaches Reynolds' as 1 - 2 q^(-1/2)
    double previous = 0.0;
    for (double q : {1e2, 1e4, 1e8, 1e12}) {
        const double f = viscous_bridge_force(k_viscous, r_star, q * k_pi * r_star * s * s, s, v_n);
        CHECK(std::abs(f) > std::abs(previous));  // more liquid, a wider lubricated film
        CHECK(std::abs(f / reynolds - 1.0) < 2.1 / std::sqrt(q));
        previous = f;
    }
    CHECK(viscous_bridge_force(k_viscous, r_star, 0.0, s, v_n) == 0.0);
    CHECK(viscous_bridge_force(k_viscous, r_star, 1e-10, s, 0.0) == 0.0);
    CHECK(viscous_bridge_force(ViscousBridgeParams{0.0, k_s_min}, r_star, 1e-10, s, v_n) == 0.0);
    // a thin film (small q) without cancellation: X ~ q/2, F ~ Reynolds x q^2 / 4
    const double q = 1e-6;
    CHECK_THAT(viscous_bridge_force(k_viscous, r_star, q * k_pi * r_star * s * s, s, v_n),
               WithinRel(reynolds * q * q / 4.0, 2e-6));
}

TEST_CASE("Below the cut-off and in contact the viscous force is that at the cut-off", "[physics][liquid][viscous]")
{
    const double r_star = 0.625e-3, volume = 2e-10, v_n = -0.1;
    const double at_cut_off = viscous_bridge_force(k_viscous, r_star, volume, k_s_min, v_n);
    CHECK_THAT(at_cut_off, WithinRel(pitois(r_star, volume, k_s_min, v_n), 1e-12));
    for (double s : {0.999 * k_s_min, 1e-9, 0.0, -1e-6, -1e-4})
        CHECK(viscous_bridge_force(k_viscous, r_star, volume, s, v_n) == at_cut_off);
    CHECK(std::abs(viscous_bridge_force(k_viscous, r_star, volume, 1.001 * k_s_min, v_n)) < std::abs(at_cut_off));
    // the bound of the damping coefficient: c(s) = F / v_n <= 6 pi eta R*^2 / s_min
    CHECK(at_cut_off / v_n < viscous_damping_bound(k_viscous, r_star));
    CHECK_THAT(viscous_damping_bound(k_viscous, r_star), WithinRel(6.0 * k_pi * k_eta * r_star * r_star / k_s_min, 1e-15));
}

TEST_CASE("The viscous force opposes the normal motion and is odd in the normal speed", "[physics][liquid][viscous]")
{
    const double r_star = 0.5e-3, volume = 1e-10, s = 3e-5;
    for (double v : {1e-4, 0.02, 1.5}) {
        const double apart = viscous_bridge_force(k_viscous, r_star, volume, s, v);
        CHECK(apart > 0.0);  // separating: attractive (the sign of the capillary force)
        CHECK(viscous_bridge_force(k_viscous, r_star, volume, s, -v) == -apart);  // approaching: repulsive
        CHECK_THAT(viscous_bridge_force(k_viscous, r_star, volume, s, 2.0 * v), WithinRel(2.0 * apart, 1e-15));
    }
    CHECK(viscous_radius(1e-3, 1.4e-3) == viscous_radius(1.4e-3, 1e-3));
}

TEST_CASE("In the bridge loop the viscous force acts along the line of centres, equal and opposite, "
          "repulsive on approach and attractive on separation",
          "[physics][liquid][viscous][batch]")
{
    const double r_i = 1.1e-3, r_j = 1.3e-3, volume = 2e-10, gap = 5e-5;
    const Vec3 n = Vec3(1.0, -2.0, 0.5).normalized();  // from j to i
    const Vec3 d = (r_i + r_j + gap) * n;
    const Vec3 tangential = Vec3(2.0, 1.0, 0.0);        // normal to n: no normal speed
    REQUIRE(std::abs(tangential.dot(n)) < 1e-15);
    const LiquidBridgeParams wet = make_liquid_bridge_params(0.0, 0.0, 0.6, 0.0, 0.0, 0.5, k_viscous);  // sigma = 0
    BridgeBatch b;
    b.clear(8);
    b.add(0, to_lane(d), to_lane(Vec3(-0.04 * n)), r_i, r_j, volume);           // approaching
    b.add(1, to_lane(d), to_lane(Vec3(0.04 * n)), r_i, r_j, volume);            // separating
    b.add(2, to_lane(Vec3(-d)), to_lane(Vec3(0.04 * n)), r_j, r_i, volume);     // pair 0 seen from the other bead
    b.add(3, to_lane(d), to_lane(Vec3(0.04 * n + tangential)), r_i, r_j, volume);  // pair 1 plus sliding
    evaluate_bridges(b, wet);
    const Vec3 f_approach = to_vec3(b.get(column::force_on_first{}, 0));
    const Vec3 f_separate = to_vec3(b.get(column::force_on_first{}, 1));
    const double expected = viscous_bridge_force(k_viscous, viscous_radius(r_i, r_j), volume, gap, 0.04);
    CHECK(f_approach.dot(n) > 0.0);  // pushes i away from j
    CHECK(f_separate.dot(n) < 0.0);  // pulls i towards j
    CHECK_THAT(f_approach.dot(n), WithinRel(expected, 1e-12));
    CHECK_THAT(f_separate.dot(n), WithinRel(-expected, 1e-12));
    CHECK(f_approach.cross(n).norm() < 1e-12 * f_approach.norm());  // along n
    CHECK_THAT(to_vec3(b.get(column::force_on_first{}, 2)).dot(n), WithinRel(-expected, 1e-12));  // = -f on i
    CHECK_THAT(to_vec3(b.get(column::force_on_first{}, 3)).dot(n), WithinRel(-expected, 1e-12));  // sliding adds nothing
}
