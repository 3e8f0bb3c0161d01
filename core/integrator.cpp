#include "core/integrator.hpp"

namespace wetdem {

void kick_half(ParticleStore& store, double dt) noexcept
{
    const double half = 0.5 * dt;
    for (std::size_t i = 0; i < store.num_owned(); ++i) {
        store.v[i] += (half / store.mass[i]) * store.force[i];
        store.omega[i] += (half / store.inertia[i]) * store.torque[i];
    }
}

void drift(ParticleStore& store, double dt) noexcept
{
    for (std::size_t i = 0; i < store.num_owned(); ++i) store.x[i] += dt * store.v[i];
}

void reset_forces_to_gravity(ParticleStore& store, const Vec3& gravity) noexcept
{
    for (std::size_t i = 0; i < store.num_owned(); ++i) {
        store.force[i] = store.mass[i] * gravity;
        store.torque[i].setZero();
    }
}

double kinetic_energy(const ParticleStore& store) noexcept
{
    double e = 0.0;
    for (std::size_t i = 0; i < store.num_owned(); ++i)
        e += 0.5 * store.mass[i] * store.v[i].squaredNorm() + 0.5 * store.inertia[i] * store.omega[i].squaredNorm();
    return e;
}

}  // namespace wetdem
