#pragma once
// Linear spring-dashpot contact with calibrated damping, a Coulomb-limited tangential spring and
// rolling resistance (EPSD2 spring or constant torque).
//
//   normal:     F_n = max(k_n delta - gamma_n v_n, 0),       gamma_n = 2 zeta sqrt(m* k_n)
//   tangential: xi <- rotate_into_plane(xi, n) + v_t dt,
//               F_t = -k_t xi - gamma_t v_t,  gamma_t = 2 zeta_t sqrt(m* k_t),  |F_t| <= mu F_n
//               (on sliding: F_t <- mu F_n F_t/|F_t| and xi <- -F_t / k_t, the spring alone
//               carrying the capped force; the damping part is not stored)
//   rolling:    M_r from RollingResistance with the normal stiffness k_n, the law of
//               Params::rolling_model (physics/rolling_resistance.hpp)
//   force on i: F_n n + F_t;  torque on i: (-b_i n) x F_t + M_r;  torque on j: (b_j n) x (-F_t) - M_r
//
// Symbols and units: delta overlap (m), n unit normal from j to i, v_n = v_contact . n (m/s, < 0
// approaching), v_t = v_contact - v_n n (m/s), k_n, k_t stiffnesses (N/m), m* the pair's effective
// mass (kg), zeta and zeta_t damping ratios (-), b_i, b_j distances from the centres to the contact
// point (m). zeta = linear_damping_ratio(e) makes the *clipped* law give the requested restitution
// e exactly, whatever the impact velocity and whatever the pair's mass, because gamma_n is formed
// from the pair's own m* (as LIGGGHTS' hooke model does; MercuryDPM instead stores one gamma_n).
// zeta_t = zeta. mu F_n uses the repulsive normal force only (a capillary force added outside the
// law does not raise the friction limit). ContactForce::normal_force = F_n.
// History: ContactHistory::tangential_spring (xi, m) and rolling_spring (xi_r, rad).
// Convention: evaluate is called only with overlap > 0; the caller resets the history when the
// contact opens.
// Refs: P. A. Cundall & O. D. L. Strack, Geotechnique 29 (1979) 47, doi:10.1680/geot.1979.29.1.47;
// T. Schwager & T. Poschel, Granular Matter 9 (2007) 465, doi:10.1007/s10035-007-0065-z (clipping).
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

struct LinearSpringDashpot {
    struct Params {
        double normal_stiffness = 0.0;          ///< k_n, N/m
        double tangential_stiffness = 0.0;      ///< k_t, N/m
        double damping_ratio = 0.0;             ///< zeta, - (normal)
        double tangential_damping_ratio = 0.0;  ///< zeta_t, -
        double friction = 0.0;                  ///< mu, -
        double rolling_friction = 0.0;          ///< mu_r, -
        RollingModel rolling_model = RollingModel::epsd2;  ///< rolling law
    };

    /// One contact (physics/contact_law.hpp), as HertzMindlin::evaluate. The torques are formed as
    /// (-b_i n) x F_t and (b_j n) x (-F_t), not from n x F_t as Hertz-Mindlin does: the two
    /// orders round differently, and each law keeps the bits of its reference runs.
    template <RollingModel Rolling>
    [[nodiscard]] [[gnu::always_inline]] static inline ContactForce
    evaluate(const PairState& s, const Params& p, double dt, Lane3<double>& xi_t, Lane3<double>& xi_r) noexcept
    {
        const Lane3<double>& n = s.normal;
        const double v_n = dot(s.v_contact, n);
        const double gamma_n = 2.0 * p.damping_ratio * std::sqrt(s.m_eff * p.normal_stiffness);
        const double f_n = std::max(p.normal_stiffness * s.overlap - gamma_n * v_n, 0.0);

        const Lane3<double> v_t = s.v_contact - v_n * n;
        const double gamma_t = 2.0 * p.tangential_damping_ratio * std::sqrt(s.m_eff * p.tangential_stiffness);
        const Lane3<double> f_t =
            limited_spring(n, v_t, p.tangential_stiffness, gamma_t, p.friction * f_n, dt, xi_t);
        const Lane3<double> m_roll = RollingResistance::torque<Rolling>(n, s.omega_rel, s.r_eff, p.normal_stiffness,
                                                                         f_n, p.rolling_friction, dt, xi_r);
        ContactForce out;
        out.force_on_i = f_n * n + f_t;
        out.torque_on_i = cross((-s.branch_i) * n, f_t) + m_roll;
        out.torque_on_j = cross(s.branch_j * n, -f_t) - m_roll;
        out.normal_force = f_n;
        return out;
    }
};

static_assert(is_contact_law<LinearSpringDashpot>::value, "LinearSpringDashpot must satisfy the contact-law contract");

/// Parameters for a pair of materials.
///  - k_n: the pair's `stiffness` if set, else from its `collision_time` t_c and the reference
///    effective mass m_ref (kg): k_n = m_ref (tau_c / t_c)^2 with tau_c = linear_contact_duration(e).
///    A pair value is the mean of a's and b's when both set it, else the one that is set; setting
///    stiffness for one and collision time for the other, or neither, throws.
///  - "Collision time" means the duration of a head-on collision of a pair with effective mass
///    m_ref under this clipped law: the time from first touch until the overlap is zero again (the
///    clipped force has vanished a little earlier, and the particles separate at their final
///    speed). It is exact for any impact speed; a pair of another effective mass m* collides for
///    t_c sqrt(m*/m_ref) (a particle of mass m on a wall: m* = m). MercuryDPM's
///    setCollisionTimeAndRestitutionCoefficient uses the unclipped half period instead,
///    k_n = m (pi^2 + ln^2 e) / t_c^2; the two k_n differ by 2e-5 at e = 0.9 and by 0.54 %
///    at e = 0.5.
///  - k_t = ratio k_n with the pair's tangential_stiffness_ratio (mean or the one set; must be > 0).
///  - zeta = zeta_t = linear_damping_ratio(e), e the mean of a's and b's restitution.
///  - friction and rolling friction: the mean for particle pairs, the wall's (b's) for particle-wall
///    pairs; the rolling law from pair_rolling_model (throws for two particle laws that differ).
/// Throws std::invalid_argument when a value is missing or out of range.
[[nodiscard]] inline LinearSpringDashpot::Params make_params(const Material& a, const Material& b,
                                                             double reference_effective_mass,
                                                             PairKind kind = PairKind::particle_particle)
{
    for (const Material* m : {&a, &b}) {
        if (m->stiffness < 0.0 || m->collision_time < 0.0 || m->tangential_stiffness_ratio < 0.0)
            throw std::invalid_argument("LinearSpringDashpot: stiffness, collision time and stiffness ratio must be >= 0");
        if (!(m->friction >= 0.0) || !(m->rolling_friction >= 0.0))
            throw std::invalid_argument("LinearSpringDashpot: friction and rolling friction must be >= 0");
    }
    const double e = 0.5 * (a.restitution + b.restitution);
    const double zeta = linear_damping_ratio(e);
    const double stiffness = combine_optional(a.stiffness, b.stiffness);
    const double collision_time = combine_optional(a.collision_time, b.collision_time);
    const double ratio = combine_optional(a.tangential_stiffness_ratio, b.tangential_stiffness_ratio);
    if (stiffness > 0.0 && collision_time > 0.0)
        throw std::invalid_argument("LinearSpringDashpot: set either stiffness or collision time, not both");
    if (!(ratio > 0.0)) throw std::invalid_argument("LinearSpringDashpot: tangential stiffness ratio must be > 0");

    LinearSpringDashpot::Params p;
    if (stiffness > 0.0) {
        p.normal_stiffness = stiffness;
    } else if (collision_time > 0.0) {
        if (!(reference_effective_mass > 0.0))
            throw std::invalid_argument("LinearSpringDashpot: a collision time needs a reference effective mass > 0");
        const double tau = linear_contact_duration(e) / collision_time;
        p.normal_stiffness = reference_effective_mass * tau * tau;
    } else {
        throw std::invalid_argument("LinearSpringDashpot: neither stiffness nor collision time is set");
    }
    const bool wall = kind == PairKind::particle_wall;
    p.tangential_stiffness = ratio * p.normal_stiffness;
    p.damping_ratio = zeta;
    p.tangential_damping_ratio = zeta;
    p.friction = wall ? b.friction : 0.5 * (a.friction + b.friction);
    p.rolling_friction = wall ? b.rolling_friction : 0.5 * (a.rolling_friction + b.rolling_friction);
    p.rolling_model = pair_rolling_model(a, b, kind);
    return p;
}

}  // namespace wetdem::physics
