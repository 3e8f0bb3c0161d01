// A dense, undamped (e = 1), frictionless packing in a fully periodic box without gravity:
// kinetic plus Hertz elastic energy, U = (8/15) E* sqrt(R*) delta^(5/2) per contact, is
// conserved by velocity Verlet to a relative drift below 1e-4 over 10^4 steps.
#include "drivers/measures.hpp"
#include "drivers/simulation.hpp"
#include "physics/material.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace wetdem;

namespace {

double total_energy(const drivers::Simulation& sim, double e_star)
{
    const ParticleStore& s = sim.particles();
    double kinetic = 0.0, elastic = 0.0;
    for (std::size_t i = 0; i < s.num_owned(); ++i) {
        kinetic += 0.5 * s.mass[i] * s.v[i].squaredNorm() + 0.5 * s.inertia[i] * s.omega[i].squaredNorm();
        for (std::size_t j = i + 1; j < s.num_owned(); ++j) {
            const double overlap = s.radius[i] + s.radius[j] - sim.grid().minimum_image(s.x[i] - s.x[j]).norm();
            if (overlap <= 0.0) continue;
            const double r_eff = s.radius[i] * s.radius[j] / (s.radius[i] + s.radius[j]);
            elastic += 8.0 / 15.0 * e_star * std::sqrt(r_eff) * std::pow(overlap, 2.5);
        }
    }
    return kinetic + elastic;
}

}  // namespace

TEST_CASE("A dense undamped frictionless packing conserves energy over 10^4 steps", "[drivers]")
{
    const double spacing = 2.0 * 1.25e-3 + 0.02e-3;
    auto spec = testing::glass_box_spec(512, Vec3::Constant(8 * spacing), {true, true, true});
    spec.init.lattice_gap = 0.02e-3;
    spec.init.jitter = 0.005e-3;
    spec.init.speed = 0.5;
    spec.gravity = Vec3::Zero();
    spec.particle.material.restitution = 1.0;
    spec.particle.material.friction = 0.0;
    spec.particle.material.rolling_friction = 0.0;
    spec.wall = spec.particle.material;
    drivers::Simulation sim(spec, MPI_COMM_SELF);
    REQUIRE(sim.particles().num_owned() == 512);  // a full 8^3 lattice: packing fraction 0.51

    physics::Material glass;
    glass.youngs_modulus = spec.particle.material.youngs_modulus;
    glass.poisson_ratio = spec.particle.material.poisson_ratio;
    const double e_star = physics::effective_youngs_modulus(glass, glass);
    const double e0 = total_energy(sim, e_star);
    double worst = 0.0;
    std::int64_t contacts_seen = 0;
    for (int block = 0; block < 10; ++block) {
        for (int k = 0; k < 1000; ++k) sim.advance();
        contacts_seen += total_contacts(sim);
        worst = std::max(worst, std::abs(total_energy(sim, e_star) - e0) / e0);
    }
    CHECK(contacts_seen > 500);  // the packing is dense: collisions all the time
    CHECK(worst < 1e-4);
}
