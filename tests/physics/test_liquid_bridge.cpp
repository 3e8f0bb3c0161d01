// The capillary bridge law against its formula (Willett et al. 2000 as simplified by Mani et
// al. 2013): f = f_max / (1 + 1.05 S' + 2.5 S'^2), S' = S sqrt(R / V), f_max = 2 pi R sigma
// cos(theta), R = 2 r_i r_j / (r_i + r_j); rupture at S_c = (1 + theta/2) V^(1/3).
#include "physics/liquid_bridge.hpp"
#include "physics/liquid_migration.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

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

TEST_CASE("A capped bridge never leaves an end a negative share", "[physics][liquid]")
{
    // Bridges at V_max (one end holding nothing in a third of them) that receive liquid and are
    // capped again: without the bound on each end's excess, rounding leaves about half of the
    // empty ends an ulp below zero (the audit then stops the run).
    std::mt19937_64 random(20261218);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int capped = 0, naive_negative = 0;
    for (int t = 0; t < 100000; ++t) {
        const double v_max = 0.6 * std::pow(1.25e-3, 3) * (0.5 + unit(random));
        double before_first = v_max * unit(random), before_second = v_max - before_first;
        if (unit(random) < 0.3) before_first = v_max, before_second = 0.0;
        const double added_first = 1e-2 * v_max * unit(random);
        const double added_second = (unit(random) < 0.5 ? 1e-2 : 1e-9) * v_max * unit(random);
        const double first = before_first + added_first, second = before_second + added_second;
        const BridgeExcess e = split_bridge_excess(first, second, added_first, added_second, v_max);
        if (!(first + second > v_max)) {
            REQUIRE((e.first == 0.0 && e.second == 0.0));
            continue;
        }
        ++capped;
        REQUIRE(e.first >= 0.0);
        REQUIRE(e.second >= 0.0);
        REQUIRE(first - e.first >= 0.0);
        REQUIRE(second - e.second >= 0.0);
        // what the films take back is what leaves the bridge, within an ulp of V_max of the excess
        REQUIRE(std::abs((e.first + e.second) - (first + second - v_max)) <= 4e-16 * v_max);
        const double naive_first = (first + second - v_max) * (added_first / (added_first + added_second));
        naive_negative += second - ((first + second - v_max) - naive_first) < 0.0 || first - naive_first < 0.0;
    }
    CHECK(capped > 90000);
    CHECK(naive_negative > 1000);  // the case the bound is for does occur in this sample
}
