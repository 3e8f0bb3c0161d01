#pragma once
// Liquid bridge between two particles of different wettability (contact angles theta_i, theta_j,
// rad), in the form of physics/liquid_bridge.hpp:
//
//   f_max = 2 pi R sigma (cos theta_i + cos theta_j) / 2        force at contact, N
//   S_c   = (1 + theta_ij / 2) V_b^(1/3),  theta_ij = (theta_i + theta_j) / 2   rupture distance, m
//
// The force at contact is the Derjaguin (small-volume) limit of a pendular bridge, in which each
// solid pulls with sigma cos(theta) of its own wetted rim: Israelachvili, Intermolecular and
// Surface Forces, 3rd ed. (2011), sec. 17.8, F = 2 pi R_s sigma (cos theta_1 + cos theta_2) for a
// sphere of radius R_s on a flat (R_s = R/2 for two spheres, R = 2 r_i r_j / (r_i + r_j)); it is
// the law of Willett et al. 2000 at equal angles. Lian et al. 1993 give the rupture distance for
// one angle; for two we take their law at the mean angle, a stated rule (it is theirs at equal
// angles, and a pair [[pair]] table may give the pair's angle instead). The S' dependence of the
// force is Willett's with these two values. Refs: J. N. Israelachvili (2011), Academic Press;
// C. D. Willett et al., Langmuir 16 (2000) 9396; G. Lian et al., J. Colloid Interface Sci. 161 (1993) 138.
#include "physics/liquid_bridge.hpp"

#include <cmath>

namespace wetdem::physics {

/// The bridge parameters of a pair of contact angles theta_i, theta_j (rad); the other
/// parameters (beta, V_max, V_min, C_D, the viscous force's) are those of `base`. Equal angles
/// give exactly make_liquid_bridge_params(sigma, theta, ...).
[[nodiscard]] inline LiquidBridgeParams mixed_bridge_params(const LiquidBridgeParams& base, double sigma, double theta_i,
                                                            double theta_j) noexcept
{
    if (theta_i == theta_j)
        return make_liquid_bridge_params(sigma, theta_i, base.beta, base.v_max_absolute, base.v_min, base.distribution,
                                         base.viscous);
    LiquidBridgeParams p = base;
    const double theta = 0.5 * (theta_i + theta_j);
    const double factor = 1.0 + 0.5 * theta;
    p.sigma_cos_theta = sigma * 0.5 * (std::cos(theta_i) + std::cos(theta_j));
    p.rupture_factor = factor;
    p.rupture_factor_cubed = factor * factor * factor;
    return p;
}

}  // namespace wetdem::physics
