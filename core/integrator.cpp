#include "core/integrator.hpp"

namespace wetdem {

namespace {

/// The doubles of a vector of Vec3 (three packed doubles each, core/contact_history.hpp checks).
double* as_doubles(std::vector<Vec3>& v) noexcept { return reinterpret_cast<double*>(v.data()); }

}  // namespace

void kick_half(ParticleStore& store, double dt) noexcept
{
    // On the vectors' doubles through restricted pointers, so the loop vectorises; the same
    // operations as v += (dt/2 / m) F per component, so the same bits.
    const double half = 0.5 * dt;
    const std::size_t n = store.num_owned();
    double* __restrict const v = as_doubles(store.v);
    double* __restrict const w = as_doubles(store.omega);
    const double* __restrict const f = as_doubles(store.force);
    const double* __restrict const t = as_doubles(store.torque);
    const double* __restrict const m = store.mass.data();
    const double* __restrict const inertia = store.inertia.data();
    for (std::size_t i = 0; i < n; ++i) {
        const double a = half / m[i], b = half / inertia[i];
        for (std::size_t c = 0; c < 3; ++c) {
            v[3 * i + c] += a * f[3 * i + c];
            w[3 * i + c] += b * t[3 * i + c];
        }
    }
}

void drift(ParticleStore& store, double dt) noexcept
{
    double* __restrict const x = as_doubles(store.x);
    const double* __restrict const v = as_doubles(store.v);
    for (std::size_t k = 0; k < 3 * store.num_owned(); ++k) x[k] += dt * v[k];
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
