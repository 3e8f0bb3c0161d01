// The capillary bridge law against its formula (Willett et al. 2000 as simplified by Mani et
// al. 2013): f = f_max / (1 + 1.05 S' + 2.5 S'^2), S' = S sqrt(R / V), f_max = 2 pi R sigma
// cos(theta), R = 2 r_i r_j / (r_i + r_j); rupture at S_c = (1 + theta/2) V^(1/3).
#include "physics/liquid_bridge.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace wetdem::physics;
using wetdem::k_pi;
using Catch::Matchers::WithinRel;

namespace {
}

TEST_CASE("The capillary force follows the Willett formula at five separations", "[physics][liquid]")
{
    const double sigma = 0.01859, theta = 20.0 * k_pi / 180.0, r = 1.25e-3, volume = 5e-10;
    const auto p = make_liquid_bridge_params(sigma, theta, 0.6, 0.0, 0.0, 0.5);
    const double R = bridge_radius(r, r);
    REQUIRE(R == r);
    const double f_max = 2.0 * k_pi * r * sigma * std::cos(theta);
    for (double s : {1e-6, 1e-5, 1e-4, 3e-4, 8e-4}) {
        const double scaled = s * std::sqrt(r / volume);
        CHECK_THAT(capillary_force(p, R, volume, s), WithinRel(f_max / (1.0 + 1.05 * scaled + 2.5 * scaled * scaled), 1e-14));
    }
}

TEST_CASE("The capillary force is f_max while touching and zero without liquid", "[physics][liquid]")
{
    const auto p = make_liquid_bridge_params(0.01859, 20.0 * k_pi / 180.0, 0.6, 0.0, 0.0, 0.5);
    // the paper's wet case: f_max = 2 pi r sigma cos(theta) = 0.1372 mN for r = 1.25 mm
    CHECK_THAT(capillary_force(p, 1.25e-3, 1e-10, -1e-6), WithinRel(0.1372e-3, 2e-3));
    CHECK(capillary_force(p, 1.25e-3, 1e-10, 0.0) == capillary_force(p, 1.25e-3, 1e-12, -1e-5));
    CHECK(capillary_force(p, 1.25e-3, 0.0, -1e-6) == 0.0);
    CHECK(capillary_force(p, 1.25e-3, 0.0, 1e-4) == 0.0);
    // unequal spheres use R = 2 r_i r_j / (r_i + r_j)
    CHECK_THAT(bridge_radius(1e-3, 3e-3), WithinRel(1.5e-3, 1e-15));
}

TEST_CASE("A bridge ruptures at S_c = (1 + theta/2) V^(1/3) for theta = 0 and 20 degrees", "[physics][liquid]")
{
    const double volume = 8e-10;
    for (double degrees : {0.0, 20.0}) {
        const double theta = degrees * k_pi / 180.0;
        const auto p = make_liquid_bridge_params(0.02, theta, 0.6, 0.0, 0.0, 0.5);
        CHECK_THAT(rupture_distance(p, volume), WithinRel((1.0 + theta / 2.0) * std::cbrt(volume), 1e-15));
    }
    const auto p0 = make_liquid_bridge_params(0.02, 0.0, 0.6, 0.0, 0.0, 0.5);
    CHECK_THAT(rupture_distance(p0, volume), WithinRel(std::cbrt(volume), 1e-15));
}

TEST_CASE("The largest bridge volume is beta R^3 unless an absolute value is given", "[physics][liquid]")
{
    const double r = 1.25e-3;
    CHECK_THAT(bridge_max_volume(make_liquid_bridge_params(0.02, 0.0, 0.6, 0.0, 0.0, 0.5), r), WithinRel(0.6 * r * r * r, 1e-15));
    CHECK(bridge_max_volume(make_liquid_bridge_params(0.02, 0.0, 0.6, 2e-10, 0.0, 0.5), r) == 2e-10);
}

TEST_CASE("The rupture test without a cube root agrees with S > S_c on both sides of S_c", "[physics][liquid]")
{
    for (double degrees : {0.0, 20.0, 40.0}) {
        const auto p = make_liquid_bridge_params(0.02, degrees * k_pi / 180.0, 0.6, 0.0, 0.0, 0.5);
        for (double volume : {1e-12, 3e-10, 1.2e-9}) {
            const double s_c = rupture_distance(p, volume);
            CHECK_FALSE(bridge_ruptures(p, volume, s_c * (1.0 - 1e-9)));
            CHECK(bridge_ruptures(p, volume, s_c * (1.0 + 1e-9)));
            CHECK_FALSE(bridge_ruptures(p, volume, -1e-6));  // touching never ruptures
        }
    }
}
