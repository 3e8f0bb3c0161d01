#pragma once
// Shared set-up for the law-level physics tests: the paper's glass beads and a tiny velocity
// Verlet driver for one or two spheres and a few walls, using only the production pieces
// (ParticleStore, core/integrator.hpp, sphere_pair_state, evaluate_contact, add_wall_forces).
#include "core/contact_history.hpp"
#include "core/integrator.hpp"
#include "core/particle_store.hpp"
#include "core/solid_sphere.hpp"
#include "core/wall_contact_store.hpp"
#include "physics/contact_law.hpp"
#include "physics/material.hpp"
#include "physics/wall_forces.hpp"
#include "physics/walls.hpp"

#include <cmath>
#include <vector>

namespace wetdem::physics::testing {

constexpr double k_radius = 1.25e-3;   // m
constexpr double k_density = 2500.0;   // kg/m^3
constexpr double k_youngs = 63e6;      // Pa
constexpr double k_poisson = 0.21;
constexpr double k_gravity = 9.81;     // m/s^2
constexpr double k_dt = 2.5e-6;        // s

inline double sphere_mass(double r = k_radius) { return solid_sphere_mass(k_density, r); }
inline double sphere_inertia(double r = k_radius) { return solid_sphere_inertia(sphere_mass(r), r); }

/// The paper's softened glass; the linear-law members get a collision time of 1e-4 s and the
/// usual k_t / k_n = 2/7.
inline Material glass(double restitution, double friction = 0.3, double rolling_friction = 0.0)
{
    Material m;
    m.youngs_modulus = k_youngs;
    m.poisson_ratio = k_poisson;
    m.restitution = restitution;
    m.friction = friction;
    m.rolling_friction = rolling_friction;
    m.collision_time = 1e-4;
    m.tangential_stiffness_ratio = 2.0 / 7.0;
    return m;
}

/// One or two spheres, optional walls, uniform gravity; one law for pairs and one parameter set
/// for all walls. step() is kick - drift - forces - kick.
template <class Law>
struct MiniSim {
    ParticleStore store;
    std::vector<Wall> walls;
    typename Law::Params pair_params{};
    typename Law::Params wall_params{};
    Vec3 gravity = Vec3::Zero();
    double dt = k_dt;
    ContactHistory pair_history{};
    WallContactStore wall_contacts;  ///< the sphere(s)' histories with the walls
    ContactForce pair_force{};  ///< result of the last pair evaluation (zero when apart)
    double pair_overlap = 0.0;  ///< overlap of the pair at the last force evaluation, m

    std::size_t add_sphere(const Vec3& x, const Vec3& v, const Vec3& omega = Vec3::Zero(), double r = k_radius)
    {
        return store.add_owned(store.size(), x, v, omega, r, sphere_mass(r), sphere_inertia(r));
    }

    void compute_forces()
    {
        reset_forces_to_gravity(store, gravity);
        pair_force = ContactForce{};
        if (store.num_owned() == 2) {
            const PairState s =
                sphere_pair_state(to_lane(Vec3(store.x[0] - store.x[1])), to_lane(Vec3(store.v[0] - store.v[1])),
                                  to_lane(store.omega[0]), to_lane(store.omega[1]), store.radius[0], store.radius[1],
                                  store.mass[0], store.mass[1]);
            pair_overlap = s.overlap;
            if (s.overlap > 0.0) {
                pair_force = evaluate_contact<Law>(s, pair_params, dt, pair_history);
                pair_history.touching = true;
                store.force[0] += to_vec3(pair_force.force_on_i);
                store.force[1] -= to_vec3(pair_force.force_on_i);
                store.torque[0] += to_vec3(pair_force.torque_on_i);
                store.torque[1] += to_vec3(pair_force.torque_on_j);
            } else {
                pair_history = ContactHistory{};
            }
        }
        if (!walls.empty()) add_wall_forces<Law>(store, walls, wall_contacts, wall_params, dt);
    }

    void step()
    {
        kick_half(store, dt);
        drift(store, dt);
        compute_forces();
        kick_half(store, dt);
    }
};

/// Static overlap of a sphere pressed on a wall by a normal load, Hertz (R* and E* given), m.
inline double hertz_static_overlap(double load, double r_eff, double e_eff)
{
    return std::pow(load / (4.0 / 3.0 * e_eff * std::sqrt(r_eff)), 2.0 / 3.0);
}

}  // namespace wetdem::physics::testing
