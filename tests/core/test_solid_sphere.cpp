// core/solid_sphere.hpp: mass, moment of inertia and Rayleigh time of a solid sphere.
#include "core/solid_sphere.hpp"

#include <catch2/catch.hpp>

using namespace wetdem;
using Catch::Matchers::WithinRel;

TEST_CASE("The paper's glass bead: mass, moment of inertia, Rayleigh time of about 42 microseconds", "[core]")
{
    const double r = 1.25e-3, rho = 2500.0;
    const double m = solid_sphere_mass(rho, r);
    CHECK(m == rho * sphere_volume(r));  // the particle store's order of operations, bit for bit
    CHECK_THAT(m, WithinRel(2.0453077171808547e-05, 1e-15));
    CHECK(solid_sphere_inertia(m, r) == 0.4 * m * r * r);
    CHECK_THAT(solid_sphere_inertia(m, r), WithinRel(2.0 / 5.0 * m * r * r, 1e-15));
    CHECK_THAT(rayleigh_time(r, rho, 63e6, 0.21), WithinRel(42e-6, 0.01));
}
