#pragma once
// Dimensionless groups of the reference paper, from the case:
//   Froude number      Fr = sqrt(Omega^2 R / g)                 (R drum radius, Omega in rad/s)
//   Bond number        Bo = 3 sigma cos(theta) / (2 r^2 rho g)  (capillary over gravity, r bead radius)
//   capillary force    F_c = 2 pi r sigma cos(theta), N         (f_max of a bridge between two beads
//                                                                of radius r: R* = r; 0.1372 mN in the paper)
#include "core/vec3.hpp"

#include <cmath>

namespace wetdem::physics {

[[nodiscard]] inline double froude_number(double omega, double drum_radius, double g) noexcept
{
    return std::sqrt(omega * omega * drum_radius / g);
}

[[nodiscard]] inline double bond_number(double sigma_cos_theta, double radius, double density, double g) noexcept
{
    return 3.0 * sigma_cos_theta / (2.0 * radius * radius * density * g);
}

[[nodiscard]] inline double capillary_force_scale(double sigma_cos_theta, double radius) noexcept
{
    return 2.0 * k_pi * radius * sigma_cos_theta;
}

}  // namespace wetdem::physics
