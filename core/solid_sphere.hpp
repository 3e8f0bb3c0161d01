#pragma once
// Mass, moment of inertia and Rayleigh time of a homogeneous solid sphere, written once for the
// particle store (drivers/simulation.cpp), the contact model (drivers/contact_model.cpp) and the
// time-step check of the case file (io/case_file.cpp). Units: SI.
//
//   m   = rho V,  V = 4/3 pi r^3                                    mass, kg
//   I   = 2/5 m r^2                                                 moment of inertia about a diameter, kg m^2
//   t_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766),  G = E / (2 (1 + nu))   Rayleigh time, s
//
// Rayleigh time as in Li, Xu & Thornton, Powder Technol. 160 (2005) 219,
// doi:10.1016/j.powtec.2005.09.002; the usual upper bound for a stable time step is a fraction
// (0.1-0.3) of it.
//
// The order of the floating-point operations is part of the result (the particles' masses enter
// every trajectory): m = rho * sphere_volume(r), I = ((0.4 m) r) r.
#include "core/vec3.hpp"

#include <cmath>

namespace wetdem {

/// Mass of a sphere of density `density` (kg/m^3) and radius r (m), kg.
[[nodiscard]] constexpr double solid_sphere_mass(double density, double r) noexcept { return density * sphere_volume(r); }

/// Moment of inertia of a solid sphere of mass m (kg) and radius r (m) about a diameter, kg m^2.
[[nodiscard]] constexpr double solid_sphere_inertia(double m, double r) noexcept { return 0.4 * m * r * r; }

/// Rayleigh time of a sphere of radius r (m), density rho (kg/m^3), Young's modulus E (Pa) and
/// Poisson ratio nu, s.
[[nodiscard]] inline double rayleigh_time(double r, double rho, double youngs_modulus, double poisson_ratio) noexcept
{
    const double shear_modulus = youngs_modulus / (2.0 * (1.0 + poisson_ratio));
    return k_pi * r * std::sqrt(rho / shear_modulus) / (0.1631 * poisson_ratio + 0.8766);
}

}  // namespace wetdem
