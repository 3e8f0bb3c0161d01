#pragma once
// Hertz-Mindlin contact with calibrated viscous damping, a Coulomb-limited Mindlin spring and
// rolling resistance (EPSD2 spring or constant torque).
//
//   normal:     F_n = max(4/3 E* sqrt(R*) delta^{3/2} - c sqrt(m* S_n) v_n, 0),  S_n = 2 E* sqrt(R* delta)
//   tangential: xi <- rotate_into_plane(xi, n) + v_t dt,   S_t = 8 G* sqrt(R* delta)
//               F_t = -S_t xi - c sqrt(m* S_t) v_t,  |F_t| <= mu F_n
//               (on sliding: F_t <- mu F_n F_t/|F_t| and xi <- -F_t / S_t, the spring alone
//               carrying the capped force; the damping part is not stored)
//   rolling:    M_r from RollingResistance with k_n = S_n, the law of Params::rolling_model
//               (physics/rolling_resistance.hpp)
//   force on i: F_n n + F_t;  torque on i: (-b_i n) x F_t + M_r;  torque on j: (b_j n) x (-F_t) - M_r
//
// Symbols and units: delta overlap (m), n unit normal from j to i, v_n = v_contact . n (m/s, < 0
// approaching), v_t = v_contact - v_n n (m/s), E* and G* effective moduli (Pa, physics/material.hpp),
// R* effective radius (m), m* effective mass (kg), S_n and S_t stiffnesses (N/m), b_i and b_j
// distances from the centres to the contact point (m), c damping factor (-). c is chosen by
// hertz_damping_factor(e) so that the *clipped* law gives the requested restitution e exactly at
// any impact velocity; the tangential damping uses the same c with S_t (as LIGGGHTS does).
// mu F_n uses the repulsive normal force only: a capillary force added outside the law does not
// raise the friction limit. ContactForce::normal_force = F_n.
// History: ContactHistory::tangential_spring (xi, m) and rolling_spring (xi_r, rad).
// Convention: evaluate is called only with overlap > 0; the caller resets the history when the
// contact opens.
// Refs: H. Hertz (1882); R. D. Mindlin, J. Appl. Mech. 16 (1949) 259; Di Renzo & Di Maio,
// Chem. Eng. Sci. 59 (2004) 525, doi:10.1016/j.ces.2003.09.037; LIGGGHTS hertz/history model.
#include "core/lanes.hpp"
#include "physics/contact_law.hpp"
#include "physics/damping_calibration.hpp"
#include "physics/material.hpp"
#include "physics/rolling_resistance.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <stdexcept>

namespace wetdem::physics {

struct HertzMindlin {
    struct Params {
        double e_eff = 0.0;             ///< E*, Pa
        double g_eff = 0.0;             ///< G*, Pa
        double damping_factor = 0.0;    ///< c, - (normal and tangential)
        double friction = 0.0;          ///< mu, -
        double rolling_friction = 0.0;  ///< mu_r, -
        RollingModel rolling_model = RollingModel::epsd2;  ///< rolling law
    };

    /// One contact (physics/contact_law.hpp): the body of the vectorised contact loops
    /// (physics/contact_batch.hpp) and, through evaluate_contact(), of a contact on its own.
    /// xi_t, xi_r: the tangential and rolling springs, updated. Rolling: the rolling law, which
    /// must be p.rolling_model (a template parameter so that the loop is compiled once per law).
    template <RollingModel Rolling>
    [[nodiscard]] [[gnu::always_inline]] static inline ContactForce
    evaluate(const PairState& s, const Params& p, double dt, Lane3<double>& xi_t, Lane3<double>& xi_r) noexcept
    {
        const Lane3<double>& n = s.normal;
        const double sqrt_r_delta = std::sqrt(s.r_eff * s.overlap);
        const double s_n = 2.0 * p.e_eff * sqrt_r_delta;
        const double s_t = 8.0 * p.g_eff * sqrt_r_delta;
        const double v_n = dot(s.v_contact, n);
        const double f_elastic = (2.0 / 3.0) * s_n * s.overlap;  // 4/3 E* sqrt(R*) delta^{3/2}
        const double f_n = std::max(f_elastic - p.damping_factor * std::sqrt(s.m_eff * s_n) * v_n, 0.0);

        const Lane3<double> v_t = s.v_contact - v_n * n;
        const Lane3<double> f_t = limited_spring(n, v_t, s_t, p.damping_factor * std::sqrt(s.m_eff * s_t),
                                                 p.friction * f_n, dt, xi_t);
        const Lane3<double> m_roll =
            RollingResistance::torque<Rolling>(n, s.omega_rel, s.r_eff, s_n, f_n, p.rolling_friction, dt, xi_r);
        const Lane3<double> n_x_ft = cross(n, f_t);  // (-b_i n) x F_t = -b_i (n x F_t), (b_j n) x (-F_t) = -b_j (n x F_t)
        ContactForce out;
        out.force_on_i = f_n * n + f_t;
        out.torque_on_i = m_roll - s.branch_i * n_x_ft;
        out.torque_on_j = -(s.branch_j * n_x_ft + m_roll);
        out.normal_force = f_n;
        return out;
    }
};

static_assert(is_contact_law<HertzMindlin>::value, "HertzMindlin must satisfy the contact-law contract");

/// Parameters for a pair of materials: E*, G* from both; restitution e the mean of the two (the
/// damping factor calibrated for it); friction and rolling friction the mean of the two for
/// particle pairs and the wall's (b's) values for particle-wall pairs, b being the wall; the
/// rolling law from pair_rolling_model.
/// Reads youngs_modulus, poisson_ratio, restitution, friction, rolling_friction, rolling_model.
/// Throws std::invalid_argument for E <= 0, nu outside (-1, 0.5], e outside (0, 1], mu or mu_r < 0,
/// or two particle materials with different rolling laws.
[[nodiscard]] inline HertzMindlin::Params make_params(const Material& a, const Material& b,
                                                      PairKind kind = PairKind::particle_particle)
{
    for (const Material* m : {&a, &b}) {
        if (!(m->youngs_modulus > 0.0) || !(m->poisson_ratio > -1.0 && m->poisson_ratio <= 0.5))
            throw std::invalid_argument("HertzMindlin: Young's modulus must be > 0 and Poisson ratio in (-1, 0.5]");
        if (!(m->friction >= 0.0) || !(m->rolling_friction >= 0.0))
            throw std::invalid_argument("HertzMindlin: friction and rolling friction must be >= 0");
    }
    const bool wall = kind == PairKind::particle_wall;
    HertzMindlin::Params p;
    p.e_eff = effective_youngs_modulus(a, b);
    p.g_eff = effective_shear_modulus(a, b);
    p.damping_factor = hertz_damping_factor(0.5 * (a.restitution + b.restitution));
    p.friction = wall ? b.friction : 0.5 * (a.friction + b.friction);
    p.rolling_friction = wall ? b.rolling_friction : 0.5 * (a.rolling_friction + b.rolling_friction);
    p.rolling_model = pair_rolling_model(a, b, kind);
    return p;
}

}  // namespace wetdem::physics
