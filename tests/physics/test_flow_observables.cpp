// Flow velocity, granular temperature and the strain rate of the cross-section maps against
// analytic values (issue #5).
#include "physics/cross_section_maps.hpp"
#include "physics/granular_temperature.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

using namespace wetdem;
using namespace wetdem::physics;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

constexpr double k_r = 1.25e-3, k_a = 2.0 * k_r;  // bead radius, lattice spacing (m)

/// A simple cubic lattice of n^3 beads centred on the origin, flow velocity phi(x).
template <class Field>
std::vector<FlowPoint> lattice(int n, Field phi)
{
    std::vector<FlowPoint> points;
    GlobalId id = 1;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                FlowPoint p;
                p.gid = id++;
                const Vec3 x = k_a * Vec3(i - n / 2, j - n / 2, k - n / 2);
                const Vec3 u = phi(x);
                for (int c = 0; c < 3; ++c) {
                    p.x[c] = x[c];
                    p.phi[c] = u[c];
                }
                points.push_back(p);
            }
    return points;
}

CellGrid box_around(double half) { return CellGrid(Vec3::Constant(-half), Vec3::Constant(half), 0.01, {false, false, false}); }

std::size_t index_at(const std::vector<FlowPoint>& points, const Vec3& x)
{
    for (std::size_t k = 0; k < points.size(); ++k)
        if ((Vec3(points[k].x[0], points[k].x[1], points[k].x[2]) - x).norm() < 1e-9) return k;
    FAIL("no lattice point at the requested position");
    return 0;
}

}  // namespace

TEST_CASE("The flow velocity of a particle turning with the drum is zero, so is its temperature", "[physics]")
{
    const Vec3 omega(0.0, 2.0 * k_pi * 25.0 / 60.0, 0.0);
    auto rigid = [&](const Vec3& x) { return flow_velocity(omega.cross(x), x, omega); };
    const auto points = lattice(5, rigid);
    for (const FlowPoint& p : points) CHECK(Vec3(p.phi[0], p.phi[1], p.phi[2]) == Vec3::Zero());
    const std::vector<double> reach(points.size(), 3.0 * k_r);
    for (const double t : granular_temperature(points, points.size(), reach, box_around(0.02))) CHECK(t == 0.0);
    // and a bead moving at 0.3 m/s relative to the wall has a flow speed of 0.3 m/s
    const Vec3 x(0.05, 0.0, -0.02);
    CHECK_THAT(flow_velocity(omega.cross(x) + Vec3(0.3, 0.0, 0.0), x, omega).norm(), WithinRel(0.3, 1e-14));
}

TEST_CASE("The granular temperature of one moving bead among beads at rest has the analytic value", "[physics]")
{
    // Within 3 r = 1.5 a of a lattice site lie the site itself, its 6 face neighbours (a) and 12
    // edge neighbours (sqrt(2) a); the corner ones (sqrt(3) a) are out: 19 beads in all.
    const Vec3 u(0.2, -0.1, 0.05);
    auto one_moving = [&](const Vec3& x) { return x.norm() < 1e-9 ? u : Vec3::Zero(); };
    const auto points = lattice(5, one_moving);
    const std::vector<double> reach(points.size(), 3.0 * k_r);
    const std::vector<double> t = granular_temperature(points, points.size(), reach, box_around(0.02));
    const double u2 = u.squaredNorm();
    // the moving bead: phi_av = u / 19
    CHECK_THAT(t[index_at(points, Vec3::Zero())], WithinRel(0.5 * u2 * (18.0 / 19.0) * (18.0 / 19.0), 1e-13));
    // a face and an edge neighbour (both with all 19 sites of their neighbourhood in the lattice)
    CHECK_THAT(t[index_at(points, Vec3(k_a, 0, 0))], WithinRel(0.5 * u2 / (19.0 * 19.0), 1e-13));
    CHECK_THAT(t[index_at(points, Vec3(k_a, 0, -k_a))], WithinRel(0.5 * u2 / (19.0 * 19.0), 1e-13));
    // a corner neighbour does not see the moving bead
    CHECK(t[index_at(points, Vec3(k_a, k_a, k_a))] == 0.0);
    // only the points asked for are measured
    CHECK(granular_temperature(points, 3, {3 * k_r, 3 * k_r, 3 * k_r}, box_around(0.02)).size() == 3);
}

TEST_CASE("A uniform shear has no granular temperature inside the lattice; the neighbourhood is symmetric", "[physics]")
{
    const double shear = 40.0;  // 1/s
    auto simple_shear = [&](const Vec3& x) { return Vec3(shear * x.z(), 0.0, 0.0); };
    const auto points = lattice(5, simple_shear);
    const std::vector<double> reach(points.size(), 3.0 * k_r);
    const std::vector<double> t = granular_temperature(points, points.size(), reach, box_around(0.02));
    CHECK_THAT(t[index_at(points, Vec3::Zero())], WithinAbs(0.0, 1e-30));
    // at the top face the neighbourhood is one-sided: phi_av lies below phi by shear a 5/14
    // (of the 14 sites within reach of a face site, 5 lie one layer below, none above)
    CHECK_THAT(t[index_at(points, Vec3(0, 0, 2 * k_a))], WithinRel(0.5 * std::pow(shear * k_a * 5.0 / 14.0, 2), 1e-12));
}

TEST_CASE("The strain rate of a simple shear is its shear rate; a rigid rotation has none", "[physics]")
{
    const CrossSection c = CrossSection::for_drum(0.02, 0.01, 2.5e-3);
    const std::size_t n = static_cast<std::size_t>(c.num_bins());
    std::vector<char> valid(n, 0);
    std::vector<double> ux(n, 0.0), uz(n, 0.0), rx(n, 0.0), rz(n, 0.0);
    const double shear = 12.5, spin = 2.6;
    for (int iz = 0; iz < c.nz; ++iz)
        for (int ix = 0; ix < c.nx; ++ix) {
            const double x = c.x_lo + (ix + 0.5) * c.bin, z = c.z_lo + (iz + 0.5) * c.bin;
            const std::size_t b = static_cast<std::size_t>(iz) * c.nx + ix;
            valid[b] = std::hypot(x, z) < 0.018;  // a disc of valid bins: edges use one-sided differences
            ux[b] = shear * z;
            rx[b] = -spin * z;
            rz[b] = spin * x;
        }
    const std::vector<double> s = strain_rate_magnitude(ux, uz, valid, c);
    const std::vector<double> rot = strain_rate_magnitude(rx, rz, valid, c);
    int checked = 0;
    for (std::size_t b = 0; b < n; ++b) {
        if (!valid[b]) {
            CHECK(std::isnan(s[b]));
            continue;
        }
        CHECK_THAT(s[b], WithinRel(shear, 1e-12));
        CHECK_THAT(rot[b], WithinAbs(0.0, 1e-12));
        ++checked;
    }
    CHECK(checked > 100);
}

TEST_CASE("Binned maps average the particles of each bin over the samples", "[physics]")
{
    const CrossSection c = CrossSection::for_drum(0.01, 0.004, 2.5e-3);  // 8 x 8 bins
    MapAccumulator acc(c);
    const double shear = 7.0;
    for (int sample = 0; sample < 3; ++sample) {
        for (int iz = 0; iz < c.nz; ++iz)
            for (int ix = 0; ix < c.nx; ++ix) {
                if ((ix + iz) % 5 == 0) continue;  // some bins stay empty
                const double x = c.x_lo + (ix + 0.5) * c.bin, z = c.z_lo + (iz + 0.5) * c.bin;
                for (int k = 0; k < 2; ++k) {  // two particles per bin, speeds 1 +- 0.5 (mean 1)
                    MapParticle p;
                    p.x = Vec3(x + 0.1e-3 * k, 0.0, z);
                    p.volume = 1e-9;
                    p.phi = Vec3(shear * z + (k == 0 ? 0.5 : -0.5) * 1e-3, 0.0, 0.0);
                    p.temperature = 1e-4 * (1 + k);
                    p.liquid = 2e-10 * (1 + k);
                    p.bridges = 3 + k;
                    acc.add(p);
                }
            }
        acc.end_sample();
    }
    const CrossSectionMaps m = average_maps(acc.sums(), acc.samples(), c);
    CHECK(m.samples == 3);
    const double space = c.bin * c.bin * c.depth;
    for (int iz = 0; iz < c.nz; ++iz)
        for (int ix = 0; ix < c.nx; ++ix) {
            const std::size_t b = static_cast<std::size_t>(iz) * c.nx + ix;
            if ((ix + iz) % 5 == 0) {
                CHECK(m.solid_fraction[b] == 0.0);
                CHECK(m.particle_count[b] == 0.0);
                CHECK(std::isnan(m.flow_speed[b]));
                CHECK(std::isnan(m.strain_rate[b]));
                continue;
            }
            const double z = c.z_lo + (iz + 0.5) * c.bin;
            CHECK_THAT(m.solid_fraction[b], WithinRel(2e-9 / space, 1e-9));
            CHECK(m.particle_count[b] == 2.0);
            CHECK_THAT(m.flow_velocity_x[b], WithinAbs(shear * z, 2e-9));
            CHECK_THAT(m.flow_speed[b], WithinAbs(std::abs(shear * z + 0.5e-3) / 2 + std::abs(shear * z - 0.5e-3) / 2, 2e-9));
            CHECK_THAT(m.granular_temperature[b], WithinRel(1.5e-4, 1e-9));
            CHECK_THAT(m.liquid_per_particle[b], WithinRel(3e-10, 1e-9));
            CHECK_THAT(m.liquid_per_volume[b], WithinRel(6e-10 / space, 1e-9));
            CHECK(m.bridges_per_particle[b] == 3.5);
        }
    // the strain rate of the binned shear (bin (3, 3): its left and lower neighbours are empty,
    // so both derivatives are one-sided)
    const std::size_t inner = static_cast<std::size_t>(3) * c.nx + 3;
    CHECK_THAT(m.strain_rate[inner], WithinRel(shear, 1e-5));
}

TEST_CASE("Map sums saturate instead of overflowing on absurd values, and skip NaN", "[physics]")
{
    // fuzz case:28 / case:134: a particle CSV velocity of -3.9e97 m/s reached the maps of t = 0
    // (the run is refused one step later); the fixed-point sums overflowed (undefined behaviour)
    const CrossSection c = CrossSection::for_drum(0.01, 0.004, 2.5e-3);
    MapAccumulator acc(c);
    MapParticle p;
    p.x = Vec3(c.x_lo + 0.5 * c.bin, 0.0, c.z_lo + 0.5 * c.bin);
    p.volume = 1e-9;
    p.phi = Vec3(-3.9e97, 0.0, 1.0);
    p.temperature = std::numeric_limits<double>::quiet_NaN();
    for (int k = 0; k < 3; ++k) acc.add(p);
    const std::size_t bins = static_cast<std::size_t>(c.num_bins());
    const auto sum = [&](MapAccumulator::Field f) { return acc.sums()[static_cast<std::size_t>(f) * bins]; };
    CHECK(sum(MapAccumulator::FlowX) == std::numeric_limits<std::int64_t>::min());
    CHECK(sum(MapAccumulator::Speed) == std::numeric_limits<std::int64_t>::max());
    CHECK(sum(MapAccumulator::FlowZ) == 3 * std::llround(1.0 / MapAccumulator::k_speed_quantum));
    CHECK(sum(MapAccumulator::Temperature) == 0);
}
