// The angle of repose of a synthetic bed: beads packed in the drum below a plane through its
// axis region at a known angle alpha; the free-surface fit must return alpha within 0.5 deg.
#include "physics/angle_of_repose.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace wetdem;
using namespace wetdem::physics;

namespace {


/// A close-packed-ish bed: a simple cubic lattice of beads (spacing d) inside the drum of radius
/// R and width w, kept where z < tan(alpha) x + offset.
ParticleStore inclined_bed(double alpha_deg, double offset, double R, double w, double r)
{
    ParticleStore s;
    const double d = 2.0 * r, slope = std::tan(alpha_deg * k_pi / 180.0);
    GlobalId id = 1;
    for (double x = -R + r; x < R; x += d)
        for (double z = -R + r; z < R; z += d)
            for (double y = -0.5 * w + r; y < 0.5 * w; y += d) {
                if (std::hypot(x, z) > R - r || z > slope * x + offset) continue;
                s.add_owned(id++, Vec3(x, y, z), Vec3::Zero(), Vec3::Zero(), r, 1.0, 1.0);
            }
    return s;
}

}  // namespace

TEST_CASE("The free-surface fit finds the angle of an inclined synthetic bed within 0.5 degrees", "[physics]")
{
    const double R = 0.0605, w = 0.022, r = 1.25e-3;
    const auto section = CrossSection::for_drum(R, w, 2.0 * r);
    for (double alpha : {20.0, 30.0, 40.0}) {
        for (double offset : {-0.015, 0.0}) {
            const ParticleStore bed = inclined_bed(alpha, offset, R, w, r);
            const SurfaceFit fit = fit_free_surface(solid_fraction(bin_solid_volume(bed, section), section), section);
            INFO("alpha = " << alpha << " deg, offset = " << offset << " m, fitted " << fit.angle_deg);
            REQUIRE(fit.valid);
            CHECK(std::abs(fit.angle_deg - alpha) < 0.5);
            CHECK(fit.slope > 0.0);  // the bed rises towards +x
            CHECK(fit.points >= 8);
        }
    }
}

TEST_CASE("Fixed-point bin volumes add up exactly in any order", "[physics]")
{
    const double R = 0.0605, w = 0.022, r = 1.25e-3;
    const auto section = CrossSection::for_drum(R, w, 2.0 * r);
    const ParticleStore bed = inclined_bed(30.0, 0.0, R, w, r);
    const auto all = bin_solid_volume(bed, section);
    // the same particles split into two stores, summed the other way round
    ParticleStore a, b;
    for (std::size_t i = 0; i < bed.num_owned(); ++i)
        (i % 3 == 0 ? a : b).add_owned(bed.gid[i], bed.x[i], Vec3::Zero(), Vec3::Zero(), bed.radius[i], 1.0, 1.0);
    auto split = bin_solid_volume(b, section);
    const auto first = bin_solid_volume(a, section);
    for (std::size_t k = 0; k < split.size(); ++k) split[k] += first[k];
    CHECK(split == all);
    // the solid fraction of a full bin of the lattice is the simple-cubic packing pi/6
    const auto phi = solid_fraction(all, section);
    CHECK(*std::max_element(phi.begin(), phi.end()) == Approx(k_pi / 6.0 * 1.0).epsilon(0.15));
}
