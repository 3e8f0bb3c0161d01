#pragma once
// Velocity Verlet for translation and rotation of spheres, on owned particles only:
//   kick:  v += (F / m) dt/2,   omega += (T / I) dt/2
//   drift: x += v dt
// A step is kick(dt) - drift(dt) - [forces] - kick(dt). Units: SI.
#include "core/particle_store.hpp"

namespace wetdem {

/// Half-step velocity update from the current force and torque. \pre force/torque sized for owned
void kick_half(ParticleStore& store, double dt) noexcept;

/// Full-step position update.
void drift(ParticleStore& store, double dt) noexcept;

/// Sets force = m g and torque = 0 on owned particles (the start of every force sum).
void reset_forces_to_gravity(ParticleStore& store, const Vec3& gravity) noexcept;

/// Kinetic energy (translational + rotational) of the owned particles, J.
[[nodiscard]] double kinetic_energy(const ParticleStore& store) noexcept;

}  // namespace wetdem
