// Two beads approaching through a liquid bridge in a running simulation (issue #16 item 3): no
// gravity, no capillary force (sigma = 0), no contact. Their surface separation s and its rate
// w = ds/dt (the normal relative velocity v_n) obey
//   m* dw/dt = -F_v(s, w),   ds/dt = w,   m* = m/2,
// with F_v the viscous bridge force of physics/viscous_bridge.hpp. The run is compared with an
// RK4 integration of that ODE (step dt/10) over 6 ms: the beads decelerate from 50 mm/s to
// 1 mm/s at s = 16 um, short of their rest at 15.4 um. Runs on 1, 2, 3 and 4 ranks.
#include "core/solid_sphere.hpp"
#include "drivers/measures.hpp"
#include "drivers/simulation.hpp"
#include "parallel/comm.hpp"
#include "physics/viscous_bridge.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace wetdem;
using testing::bead;
using testing::k_bead_volume;

namespace {

constexpr double r = 1.25e-3;
constexpr double k_eta = 0.05;      // Pa s
constexpr double k_s_min = 1e-5;    // m
constexpr double k_gap = 2e-4;      // m, the starting surface separation
constexpr double k_speed = 0.05;    // m/s, the starting approach speed

/// s and w = ds/dt of the pair (bead 1 at the left, bead 2 at the right), on every rank.
struct Gap {
    double s, w;
};

Gap measure(const drivers::Simulation& sim)
{
    const auto state = testing::gather_state(sim);
    std::vector<double> out{0.0, 0.0};
    if (parallel::rank(MPI_COMM_WORLD) == 0) {
        const auto& a = state.particles[0];
        const auto& b = state.particles[1];
        const Vec3 n = (b.x - a.x).normalized();
        out = {(b.x - a.x).norm() - 2.0 * r, (b.v - a.v).dot(n)};
    }
    parallel::broadcast(out, 0, MPI_COMM_WORLD);
    return {out[0], out[1]};
}

/// The ODE m* dw/dt = -F_v(s, w) by RK4 from `start` over `time`, n_sub steps.
Gap integrate(Gap start, double time, int n_sub, double m_eff, const physics::ViscousBridgeParams& p, double volume)
{
    const double r_star = physics::viscous_radius(r, r);
    auto rate = [&](const Gap& g) { return Gap{g.w, -physics::viscous_bridge_force(p, r_star, volume, g.s, g.w) / m_eff}; };
    const double h = time / n_sub;
    Gap g = start;
    for (int k = 0; k < n_sub; ++k) {
        const Gap k1 = rate(g);
        const Gap k2 = rate({g.s + 0.5 * h * k1.s, g.w + 0.5 * h * k1.w});
        const Gap k3 = rate({g.s + 0.5 * h * k2.s, g.w + 0.5 * h * k2.w});
        const Gap k4 = rate({g.s + h * k3.s, g.w + h * k3.w});
        g.s += h / 6.0 * (k1.s + 2.0 * k2.s + 2.0 * k3.s + k4.s);
        g.w += h / 6.0 * (k1.w + 2.0 * k2.w + 2.0 * k3.w + k4.w);
    }
    return g;
}

}  // namespace

TEST_CASE("Two beads approaching through a viscous bridge decelerate as m* dw/dt = -F_v(s, w) says",
          "[drivers][liquid][viscous][mpi]")
{
    auto spec = testing::wet_box_spec(0.5);
    spec.liquid.surface_tension = 0.0;  // the viscous force alone
    spec.liquid.viscosity = k_eta;
    spec.liquid.viscous_min_separation = k_s_min;
    const double film = 0.5e-10;        // each: the bridge holds 1e-10 m^3 (< V_max)
    REQUIRE(2.0 * film < 0.6 * r * r * r);
    REQUIRE(film < 0.05 * k_bead_volume);

    // touching at the start: the bridge forms at once; then the beads are set apart, approaching
    const double overlap = 1e-9;
    const std::vector<io::ParticleRecord> beads{bead(1, Vec3(-r + overlap / 2, 0, 0), Vec3::Zero(), film),
                                                bead(2, Vec3(r - overlap / 2, 0, 0), Vec3::Zero(), film)};
    drivers::Simulation sim(spec, beads, MPI_COMM_WORLD);
    const double volume = testing::bridge_volume(sim, 1, 2);
    REQUIRE(volume == 2.0 * film);
    testing::move_particle(sim, 1, Vec3(-r - k_gap / 2, 0, 0), Vec3(0.5 * k_speed, 0, 0));
    testing::move_particle(sim, 2, Vec3(r + k_gap / 2, 0, 0), Vec3(-0.5 * k_speed, 0, 0));
    sim.advance();  // the first step after the move starts from a zero force: the ODE starts after it

    const double m_eff = 0.5 * solid_sphere_mass(spec.particle.density, r);
    const physics::ViscousBridgeParams& viscous = sim.liquid_params()->viscous;
    const double dt = sim.dt();
    const int every = 200, windows = 12;  // 2400 steps, 6 ms
    Gap ode = measure(sim);
    REQUIRE(ode.w < -0.99 * k_speed);
    double max_dw = 0.0, max_ds = 0.0;
    for (int w = 0; w < windows; ++w) {
        for (int k = 0; k < every; ++k) sim.advance();
        ode = integrate(ode, every * dt, 10 * every, m_eff, viscous, volume);
        const Gap run = measure(sim);
        INFO("t = " << sim.time() << " s: run s = " << run.s << " m, w = " << run.w << " m/s; ODE s = " << ode.s
                    << " m, w = " << ode.w << " m/s");
        REQUIRE(run.s > k_s_min);  // never in contact, never at the cut-off
        max_dw = std::max(max_dw, std::abs(run.w - ode.w));
        max_ds = std::max(max_ds, std::abs(run.s - ode.s));
    }
    const Gap end = measure(sim);
    // decelerated from 50 mm/s to below 2 mm/s, short of contact, near the ODE's rest at s = 15.4 um
    CHECK(std::abs(end.w) < 0.04 * k_speed);
    CHECK(end.s > 1.4e-5);
    CHECK(end.s < 1.8e-5);
    // the whole way the run follows the ODE to 0.05 % of the starting speed and 0.05 um of
    // separation (measured: 0.02 %, 0.022 um; velocity Verlet takes the force at the half-step
    // velocity, an O(dt) error)
    INFO("largest differences: w " << max_dw << " m/s, s " << max_ds << " m");
    CHECK(max_dw < 5e-4 * k_speed);
    CHECK(max_ds < 5e-8);
    CHECK(testing::bridge_volume(sim, 1, 2) == volume);  // the bridge holds, its liquid unchanged
    CHECK(std::abs(liquid_drift(sim)) < 1e-15);
}
