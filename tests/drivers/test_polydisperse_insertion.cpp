// Lattice insertion with a radius distribution (issue #16): the beads of the log-normal drum of
// tests/cli/drum_poly_wet.toml lie inside the walls, do not overlap, sit on a lattice of spacing
// 2 r_max + gap, carry the keyed radii, and their number follows the fill rule with E[V] computed
// here by quadrature; a single radius inserts particle.radius everywhere; the cell grid follows
// the largest radius, not an unused particle.radius.
#include "core/keyed_random.hpp"
#include "core/radius_distribution.hpp"
#include "drivers/scenario.hpp"
#include "drivers/simulation.hpp"
#include "io/case_file.hpp"
#include "io/size_distribution.hpp"
#include "physics/liquid_bridge.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <mpi.h>

using namespace wetdem;

namespace {

const char* const k_poly_case = WETDEM_SOURCE_DIR "/tests/cli/drum_poly_wet.toml";
const char* const k_tiny_case = WETDEM_SOURCE_DIR "/tests/cli/drum_tiny.toml";

/// E[r] and E[4/3 pi r^3] of a log-normal law (median m, log std s) truncated to [a, b], by
/// the composite Simpson rule on its density exp(-(ln(r/m))^2 / (2 s^2)) / r.
struct LogNormalMoments {
    double mean_radius, mean_volume;
};

LogNormalMoments lognormal_moments(double m, double s, double a, double b)
{
    const int n = 20000;
    const double h = (b - a) / n;
    double w0 = 0.0, w1 = 0.0, w3 = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double r = a + i * h;
        const double w = ((i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0)) *
                         std::exp(-0.5 * std::pow(std::log(r / m) / s, 2)) / r;
        w0 += w;
        w1 += w * r;
        w3 += w * r * r * r;
    }
    return {w1 / w0, 4.0 / 3.0 * k_pi * w3 / w0};
}

}  // namespace

TEST_CASE("A log-normal drum's beads lie inside the walls, do not overlap and fill as the rule says", "[drivers]")
{
    const io::SimulationSpec spec = io::load_case(k_poly_case, {});
    REQUIRE(spec.init.radius_distribution == io::RadiusLaw::LogNormal);
    const double a = spec.init.radius_min, b = spec.init.radius_max, R = spec.drum.radius, half_w = 0.5 * spec.drum.width;
    const auto particles = drivers::make_initial_particles(spec);
    const std::size_t n = particles.size();

    // the count: fill x V_drum x packing / E[V], E[V] of the truncated law (not of the drawn beads)
    const LogNormalMoments ref = lognormal_moments(spec.particle.radius, spec.init.radius_log_std, a, b);
    const double expected = spec.init.fill_fraction * k_pi * R * R * spec.drum.width * spec.init.packing_fraction / ref.mean_volume;
    INFO("beads " << n << ", fill rule " << expected);
    CHECK(std::abs(static_cast<double>(n) - expected) <= 0.5);
    CHECK(n > 1000);

    const RadiusDistribution law = io::radius_distribution(spec);
    double sum_r = 0.0, sum_r2 = 0.0;
    int outside = 0, not_keyed = 0, out_of_range = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const io::ParticleRecord& p = particles[k];
        CHECK(p.id == k + 1);
        if (std::hypot(p.x.x(), p.x.z()) + p.radius > R || std::abs(p.x.y()) + p.radius > half_w) ++outside;
        if (p.radius != keyed_radius(law, spec.init.seed, p.id)) ++not_keyed;
        if (!(p.radius >= a && p.radius <= b)) ++out_of_range;
        sum_r += p.radius;
        sum_r2 += p.radius * p.radius;
    }
    CHECK(outside == 0);
    CHECK(not_keyed == 0);
    CHECK(out_of_range == 0);
    // the sizes spread as the law says: the sample mean within 5 standard errors of E[r]
    const double mean = sum_r / n, sd = std::sqrt(sum_r2 / n - mean * mean);
    CHECK(std::abs(mean - ref.mean_radius) < 5.0 * sd / std::sqrt(static_cast<double>(n)));
    CHECK(sd > 0.05 * mean);

    // no two beads overlap, and the centres are at least one lattice spacing apart less the jitter
    const double spacing = 2.0 * b + spec.init.lattice_gap;
    double closest = 1e9, deepest = -1e9;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            const double d = (particles[i].x - particles[j].x).norm();
            closest = std::min(closest, d);
            deepest = std::max(deepest, particles[i].radius + particles[j].radius - d);
        }
    CHECK(deepest < 0.0);
    CHECK(closest >= spacing - 2.0 * std::sqrt(3.0) * spec.init.jitter);
    CHECK(closest < spacing + 2.0 * std::sqrt(3.0) * spec.init.jitter);
}

TEST_CASE("A single radius inserts particle.radius everywhere, as before distributions", "[drivers]")
{
    const io::SimulationSpec spec = io::load_case(WETDEM_SOURCE_DIR "/drivers/cases/drum_wet.toml", {});
    const auto particles = drivers::make_initial_particles(spec);
    CHECK(particles.size() == 6494);
    CHECK(std::all_of(particles.begin(), particles.end(), [&](const io::ParticleRecord& p) { return p.radius == spec.particle.radius; }));
    CHECK(drivers::grid_radius(spec, drivers::max_radius(particles)) == spec.particle.radius);
}

TEST_CASE("The cell grid follows the largest radius of the distribution and its bridge", "[drivers]")
{
    // radii in [0.8, 1] mm, particle.radius left at 1.25 mm: it is not a size of this case
    const io::SimulationSpec spec =
        io::load_case(k_tiny_case, {"liquid.enabled=true", "init.radius_distribution=uniform", "init.radius_min=0.8e-3",
                                    "init.radius_max=1e-3", "init.fill_fraction=0.25"});
    REQUIRE(spec.particle.radius == 1.25e-3);
    const auto particles = drivers::make_initial_particles(spec);
    REQUIRE(particles.size() > 100);
    CHECK(drivers::grid_radius(spec, drivers::max_radius(particles)) == 1e-3);
    CHECK(drivers::make_domain(spec).hi.x() == spec.drum.radius + 1e-3);

    const drivers::Simulation sim(spec, particles, MPI_COMM_SELF);
    const physics::LiquidBridgeParams& liquid = *sim.liquid_params();
    const auto least_cell = [&](double r) {
        return 2.0 * r + spec.neighbor.skin +
               physics::rupture_distance(liquid, physics::bridge_max_volume(liquid, physics::bridge_radius(r, r)));
    };
    const double edge = sim.grid().cell_size().minCoeff();
    INFO("cell edge " << edge << ", least for r_max " << least_cell(1e-3) << ", for particle.radius " << least_cell(1.25e-3));
    CHECK(edge >= least_cell(1e-3));
    CHECK(edge < least_cell(1.25e-3));
}
