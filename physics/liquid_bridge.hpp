#pragma once
// Capillary liquid bridge between two spheres (Willett et al. 2000 force as simplified by Mani
// et al. 2013; rupture distance of Lian et al. 1993), as used by the reference paper.
//
//   R      = 2 r_i r_j / (r_i + r_j)                         bridge radius, m (= r for equal spheres)
//   f_max  = 2 pi R sigma cos(theta)                         force at contact, N
//   f      = f_max                              while the spheres overlap (S <= 0)
//   f      = f_max / (1 + 1.05 S' + 2.5 S'^2),  S' = S sqrt(R / V_b),   for 0 < S <= S_c
//   S_c    = (1 + theta/2) V_b^(1/3)                         rupture separation, m (theta in rad)
//   V_max  = beta R^3 (or an absolute value)                 largest bridge volume, m^3
// S is the surface separation |x_i - x_j| - r_i - r_j (m), V_b the bridge volume (m^3),
// sigma the surface tension (N/m), theta the contact angle. The force is attractive, along the
// line of centres, and zero when V_b = 0. It is added outside the contact law, so it enters
// neither the normal damping nor the Coulomb limit. An optional viscous force of the bridge
// (physics/viscous_bridge.hpp) is added the same way.
// Refs: C. D. Willett et al., Langmuir 16 (2000) 9396, doi:10.1021/la000657y;
//       R. Mani, D. Kadau, H. J. Herrmann, Granular Matter 15 (2013) 447, doi:10.1007/s10035-013-0408-x;
//       G. Lian, C. Thornton, M. J. Adams, J. Colloid Interface Sci. 161 (1993) 138.
#include "core/lanes.hpp"
#include "core/vec3.hpp"
#include "physics/viscous_bridge.hpp"

#include <cmath>

namespace wetdem::physics {

struct LiquidBridgeParams {
    double sigma_cos_theta = 0.0;   ///< sigma cos(theta), N/m
    double rupture_factor = 1.0;    ///< 1 + theta/2 (theta in rad), -
    double rupture_factor_cubed = 1.0;  ///< (1 + theta/2)^3, for the test without a cube root
    double beta = 0.0;              ///< V_max = beta R^3 when v_max_absolute == 0, -
    double v_max_absolute = 0.0;    ///< m^3, > 0 replaces beta
    double v_min = 0.0;             ///< no bridge forms when the available liquid is <= v_min, m^3
    double distribution = 0.5;      ///< C_D, share of a ruptured half spread over the other bridges, -
    ViscousBridgeParams viscous;    ///< the optional viscous force of the bridge (physics/viscous_bridge.hpp)
};

[[nodiscard]] inline LiquidBridgeParams make_liquid_bridge_params(double sigma, double contact_angle_rad, double beta,
                                                                  double v_max_absolute, double v_min,
                                                                  double distribution,
                                                                  ViscousBridgeParams viscous = {}) noexcept
{
    const double factor = 1.0 + 0.5 * contact_angle_rad;
    return {sigma * std::cos(contact_angle_rad), factor, factor * factor * factor, beta, v_max_absolute, v_min, distribution,
            viscous};
}

/// R = 2 r_i r_j / (r_i + r_j), m.
[[nodiscard]] inline double bridge_radius(double r_i, double r_j) noexcept { return 2.0 * r_i * r_j / (r_i + r_j); }

/// Largest bridge volume for a pair of bridge radius R, m^3.
[[nodiscard]] inline double bridge_max_volume(const LiquidBridgeParams& p, double R) noexcept
{
    return p.v_max_absolute > 0.0 ? p.v_max_absolute : p.beta * R * R * R;
}

/// Separation beyond which a bridge of volume V_b ruptures, m.
[[nodiscard]] inline double rupture_distance(const LiquidBridgeParams& p, double volume) noexcept
{
    return p.rupture_factor * std::cbrt(volume);
}

/// separation > rupture_distance(volume), decided as S^3 > (1 + theta/2)^3 V without a cube root.
[[nodiscard]] inline bool bridge_ruptures(const LiquidBridgeParams& p, double volume, double separation) noexcept
{
    return (separation > 0.0) & (separation * separation * separation > p.rupture_factor_cubed * volume);  // no branch
}

/// Magnitude of the attractive capillary force, N. \pre volume >= 0, separation <= rupture distance
/// Branch-free (every case computed, one selected), so that loops over bridges vectorise.
[[nodiscard]] inline double capillary_force(const LiquidBridgeParams& p, double R, double volume,
                                            double separation) noexcept
{
    const double f_max = 2.0 * k_pi * R * p.sigma_cos_theta;
    const double s = separation * std::sqrt(R / volume);
    const double f_apart = f_max / (1.0 + 1.05 * s + 2.5 * s * s);
    return select(volume > 0.0, select(separation <= 0.0, f_max, f_apart), 0.0);
}

}  // namespace wetdem::physics
