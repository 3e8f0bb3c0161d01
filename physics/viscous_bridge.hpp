#pragma once
// Normal viscous force of a liquid bridge between two spheres (Pitois, Moucheront and Chateau
// 2000): Reynolds' lubrication force between two spheres, corrected for the finite bridge
// volume (the lubrication pressure vanishes at the bridge's edge instead of at infinity).
//
//   F_v  = 6 pi eta R*^2 (v_n / s) X^2                  N; > 0 opposes separation (attracts)
//   X    = 1 - 1 / sqrt(1 + q),   q = V_b / (pi R* s^2)  finite-volume factor, in [0, 1)
//   s    = max(S, s_min)                                 separation used by the law, m
//   R*   = r_i r_j / (r_i + r_j)                         effective radius, m (= r/2 for equal spheres)
// eta the liquid's dynamic viscosity (Pa s), V_b the bridge volume (m^3), S = |x_i - x_j| - r_i - r_j
// the surface separation (m), v_n = (v_i - v_j) . n the normal relative velocity (m/s, > 0 when the
// beads separate, n the unit vector from j to i), s_min the lubrication cut-off (m): below it
// (touching and overlapping pairs included) the law takes s = s_min, so the force stays finite.
// The force on i is -F_v n, on j +F_v n: repulsive on approach, attractive on separation, along
// the line of centres, no torque. Limits: V_b -> infinity gives Reynolds' 6 pi eta R*^2 v_n / s;
// V_b = 0 gives 0.
//
// Where it comes from: between two spheres the gap is h(r) = s + r^2 / (2 R*) near the axis
// (Derjaguin), the same as between a sphere of radius R* and a plane. Squeeze flow with the
// pressure zero at the bridge's edge h_m gives F = 6 pi eta R*^2 (v_n / s) (1 - s / h_m)^2, and the
// liquid volume between the surfaces fixes the edge, V_b = pi R* (h_m^2 - s^2), hence
// s / h_m = 1 / sqrt(1 + q). For equal spheres of radius r this is Pitois et al.'s
// F = (3/2) pi eta r^2 (v / s) [1 - 1 / sqrt(1 + 2 V / (pi r s^2))]^2 (their R is the bead radius,
// so R* = r/2 here). X is computed as q / (w (w + 1)), w = sqrt(1 + q), which has no cancellation
// at small q. It is added outside the contact law like the capillary force (physics/liquid_bridge.hpp).
// Ref: O. Pitois, P. Moucheront, X. Chateau, J. Colloid Interface Sci. 231 (2000) 26-31,
//      doi:10.1006/jcis.2000.7096.

#include "core/vec3.hpp"

#include <algorithm>
#include <cmath>

namespace wetdem::physics {

struct ViscousBridgeParams {
    double viscosity = 0.0;       ///< eta, Pa s; 0 = no viscous force
    double min_separation = 0.0;  ///< s_min, m; > 0 when viscosity > 0
};

/// R* = r_i r_j / (r_i + r_j), m: the effective radius of the lubrication law.
[[nodiscard]] inline double viscous_radius(double r_i, double r_j) noexcept { return r_i * r_j / (r_i + r_j); }

/// X = 1 - 1/sqrt(1 + q), q = V_b / (pi R* s^2), as q / (w (w + 1)), w = sqrt(1 + q). \pre s > 0
[[nodiscard]] inline double viscous_volume_factor(double r_star, double volume, double s) noexcept
{
    const double q = volume / (k_pi * r_star * s * s);
    const double w = std::sqrt(1.0 + q);
    return q / (w * (w + 1.0));
}

/// F_v, N: > 0 when v_n > 0 (separating; it attracts), < 0 when approaching (it repels).
/// \pre p.min_separation > 0, volume >= 0
[[nodiscard]] inline double viscous_bridge_force(const ViscousBridgeParams& p, double r_star, double volume,
                                                 double separation, double v_n) noexcept
{
    const double s = std::max(separation, p.min_separation);
    const double x = viscous_volume_factor(r_star, volume, s);
    return 6.0 * k_pi * p.viscosity * r_star * r_star * (v_n / s) * (x * x);
}

/// The viscous damping coefficient's bound c_max = 6 pi eta R*^2 / s_min (X < 1), kg/s: an
/// explicit step needs dt well below m* / c_max.
[[nodiscard]] inline double viscous_damping_bound(const ViscousBridgeParams& p, double r_star) noexcept
{
    return 6.0 * k_pi * p.viscosity * r_star * r_star / p.min_separation;
}

}  // namespace wetdem::physics
