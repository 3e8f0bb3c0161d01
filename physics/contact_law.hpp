#pragma once
// The contract between the pair loops and the contact laws, in one dialect: plain numbers
// (core/lanes.hpp), the form the vectorised loops (physics/contact_batch.hpp) run.
//
// A law is a struct with a standard-layout Params (with a `rolling_model`) and
//   template <RollingModel Rolling>
//   static ContactForce evaluate(const PairState&, const Params&, double dt, Lane3<double>& xi_t,
//                                Lane3<double>& xi_r) noexcept;
// which sees one contact only (no particle indices, no neighbours) and updates its tangential and
// rolling springs. Conventions: `normal` is the unit vector from j to i (for a wall, from the wall
// to the particle); overlap > 0 means the bodies interpenetrate; velocities are those of i
// relative to j at the contact point. Units: SI.
#include "core/contact_history.hpp"
#include "core/lanes.hpp"
#include "physics/material.hpp"
#include "physics/rolling_resistance.hpp"

#include <cmath>
#include <type_traits>

namespace wetdem::physics {

/// One contact as the law sees it.
struct PairState {
    Lane3<double> normal;     ///< unit, from j to i
    double overlap;           ///< delta = r_i + r_j - |x_i - x_j| (> 0 in contact), m
    Lane3<double> v_contact;  ///< relative velocity of i w.r.t. j at the contact point, m/s
    Lane3<double> omega_rel;  ///< omega_i - omega_j (for a wall, omega_i - wall angular velocity), rad/s
    double r_eff;             ///< R* = r_i r_j / (r_i + r_j) (wall: r_i, or its curvature-corrected value), m
    double m_eff;             ///< m* = m_i m_j / (m_i + m_j) (wall: m_i), kg
    double branch_i;          ///< distance from centre of i to the contact point, m
    double branch_j;          ///< distance from centre of j to the contact point (wall: 0), m
};

/// What a law returns for one contact. Forces on j are -force_on_i (the pair loop applies them).
struct ContactForce {
    Lane3<double> force_on_i;   ///< N
    Lane3<double> torque_on_i;  ///< N m
    Lane3<double> torque_on_j;  ///< N m
    double normal_force;        ///< repulsive normal force magnitude |F_n| >= 0 (no adhesion), N
};

/// Compile-time check of the law contract (C++17 stand-in for a concept).
template <class Law, RollingModel Rolling>
using law_evaluation_t = decltype(Law::template evaluate<Rolling>(
    std::declval<const PairState&>(), std::declval<const typename Law::Params&>(), 0.0,
    std::declval<Lane3<double>&>(), std::declval<Lane3<double>&>()));

template <class Law, class = void>
struct is_contact_law : std::false_type {};
template <class Law>
struct is_contact_law<Law, std::void_t<law_evaluation_t<Law, RollingModel::epsd2>,
                                       law_evaluation_t<Law, RollingModel::constant_torque>,
                                       decltype(std::declval<typename Law::Params&>().rolling_model)>>
    : std::bool_constant<std::is_standard_layout_v<typename Law::Params> &&
                         std::is_same_v<law_evaluation_t<Law, RollingModel::epsd2>, ContactForce> &&
                         std::is_same_v<law_evaluation_t<Law, RollingModel::constant_torque>, ContactForce> &&
                         noexcept(Law::template evaluate<RollingModel::epsd2>(
                             std::declval<const PairState&>(), std::declval<const typename Law::Params&>(), 0.0,
                             std::declval<Lane3<double>&>(), std::declval<Lane3<double>&>()))> {};

/// One contact evaluated on its own (a probe, a test): the rolling law of the parameters chosen
/// at run time, the springs read from and written back to the history. The same function the
/// vectorised loops run, so the same bits.
template <class Law>
[[nodiscard]] ContactForce evaluate_contact(const PairState& s, const typename Law::Params& p, double dt,
                                            ContactHistory& h) noexcept
{
    static_assert(is_contact_law<Law>::value, "not a contact law");
    Lane3<double> xi_t = to_lane(h.tangential_spring), xi_r = to_lane(h.rolling_spring);
    const ContactForce f = with_rolling_model(p.rolling_model, [&](auto rolling) {
        return Law::template evaluate<decltype(rolling)::value>(s, p, dt, xi_t, xi_r);
    });
    h.tangential_spring = to_vec3(xi_t);
    h.rolling_spring = to_vec3(xi_r);
    return f;
}

/// Pair state of two spheres; d = x_i - x_j (minimum image already applied by the caller),
/// dv = v_i - v_j. Branch lengths are r - overlap/2. \pre |d| > 0
[[nodiscard]] inline PairState sphere_pair_state(const Lane3<double>& d, const Lane3<double>& dv,
                                                 const Lane3<double>& omega_i, const Lane3<double>& omega_j,
                                                 double r_i, double r_j, double m_i, double m_j) noexcept
{
    PairState s;
    const double dist = std::sqrt(squared_norm(d));
    s.normal = d / dist;
    s.overlap = r_i + r_j - dist;
    s.branch_i = r_i - 0.5 * s.overlap;
    s.branch_j = r_j - 0.5 * s.overlap;
    s.v_contact = dv - cross(s.branch_i * omega_i + s.branch_j * omega_j, s.normal);
    s.omega_rel = omega_i - omega_j;
    s.r_eff = r_i * r_j / (r_i + r_j);
    s.m_eff = m_i * m_j / (m_i + m_j);
    return s;
}

}  // namespace wetdem::physics
