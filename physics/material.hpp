#pragma once
// Material properties of particles and walls, and the effective (pair) values the contact laws use.
//
//   E* = 1 / ((1 - nu_1^2)/E_1 + (1 - nu_2^2)/E_2)                       effective Young's modulus, Pa
//   G* = 1 / (2 (2 - nu_1)(1 + nu_1)/E_1 + 2 (2 - nu_2)(1 + nu_2)/E_2)   effective shear modulus, Pa
//
// Refs: K. L. Johnson, Contact Mechanics (1985), ch. 4 and 7 (E*, G*; G* as used by
// Di Renzo & Di Maio, Chem. Eng. Sci. 59 (2004) 525, doi:10.1016/j.ces.2003.09.037). Units: SI.
// The Rayleigh time of a particle, mass and moment of inertia are in core/solid_sphere.hpp.
#include <cmath>
#include <stdexcept>

namespace wetdem::physics {

/// Which rolling-resistance law a contact uses (physics/rolling_resistance.hpp).
enum class RollingModel : unsigned char {
    epsd2,            ///< elastic-plastic rolling spring with the limit mu_r R* F_n (default)
    constant_torque,  ///< torque mu_r R* F_n against the relative rolling (LIGGGHTS cdt)
};

/// One material. Which members a law reads is stated by that law's make_params.
struct Material {
    double youngs_modulus = 0.0;       ///< E, Pa (Hertz-Mindlin)
    double poisson_ratio = 0.0;        ///< nu, - (Hertz-Mindlin)
    double restitution = 1.0;          ///< requested normal coefficient of restitution e, 0 < e <= 1
    double friction = 0.0;             ///< sliding friction coefficient mu, -
    double rolling_friction = 0.0;     ///< rolling friction coefficient mu_r, -
    RollingModel rolling_model = RollingModel::epsd2;  ///< rolling-resistance law
    double stiffness = 0.0;            ///< linear normal stiffness k_n, N/m (linear law; 0 = unset)
    double collision_time = 0.0;       ///< linear law collision time t_c, s (0 = unset)
    double tangential_stiffness_ratio = 0.0;  ///< k_t / k_n, - (linear law)
};

/// Whether a contact is between two particles or between a particle and a wall; it decides where
/// the pair's restitution and friction coefficients come from (see the laws' make_params).
enum class PairKind { particle_particle, particle_wall };

/// E* of two materials, Pa. \pre both E > 0
[[nodiscard]] inline double effective_youngs_modulus(const Material& a, const Material& b) noexcept
{
    return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                  (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
}

/// G* of two materials, Pa. \pre both E > 0
[[nodiscard]] inline double effective_shear_modulus(const Material& a, const Material& b) noexcept
{
    return 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.youngs_modulus +
                  2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.youngs_modulus);
}

/// Rolling law of a pair: the wall's (b's) for particle-wall pairs; particle pairs need one law.
/// Throws std::invalid_argument for two particle materials with different rolling laws.
[[nodiscard]] inline RollingModel pair_rolling_model(const Material& a, const Material& b, PairKind kind)
{
    if (kind == PairKind::particle_wall) return b.rolling_model;
    if (a.rolling_model != b.rolling_model)
        throw std::invalid_argument("the two particle materials of a pair have different rolling models");
    return a.rolling_model;
}

/// Pair value of a coefficient where 0 means "unset": the mean when both are set, else the one set.
[[nodiscard]] inline double combine_optional(double a, double b) noexcept
{
    if (a > 0.0 && b > 0.0) return 0.5 * (a + b);
    return a > 0.0 ? a : b;
}

}  // namespace wetdem::physics
