#pragma once
// The contract between the pair loops and the contact laws.
//
// The pair loop computes a PairState once per contact and hands it to a law's static
// evaluate(state, params, history); the law cannot see particle indices or neighbours.
// Conventions: `normal` is the unit vector from j to i (for a wall, from the wall to the
// particle); overlap > 0 means the bodies interpenetrate; velocities are those of i relative
// to j at the contact point. Units: SI.
#include "core/contact_history.hpp"
#include "core/lanes.hpp"
#include "core/vec3.hpp"

#include <cmath>

#include <type_traits>

namespace wetdem::physics {

struct PairState {
    Vec3 normal;         ///< unit, from j to i
    double overlap;      ///< delta = r_i + r_j - |x_i - x_j| (> 0 in contact), m
    Vec3 v_contact;      ///< relative velocity of i w.r.t. j at the contact point, m/s
    Vec3 omega_rel;      ///< omega_i - omega_j (for a wall, omega_i - wall angular velocity), rad/s
    double r_eff;        ///< R* = r_i r_j / (r_i + r_j) (wall: r_i, or its curvature-corrected value), m
    double m_eff;        ///< m* = m_i m_j / (m_i + m_j) (wall: m_i), kg
    double branch_i;     ///< distance from centre of i to the contact point, m
    double branch_j;     ///< distance from centre of j to the contact point (wall: 0), m
    double dt;           ///< time step, s
};

/// What a law returns for one contact. Forces on j are -force_on_i (the pair loop applies them).
struct ContactForce {
    Vec3 force_on_i = Vec3::Zero();   ///< N
    Vec3 torque_on_i = Vec3::Zero();  ///< N m
    Vec3 torque_on_j = Vec3::Zero();  ///< N m
    double normal_force = 0.0;        ///< repulsive normal force magnitude |F_n| >= 0 (no adhesion), N
};

/// Compile-time check of the law contract (C++17 stand-in for a concept).
template <class Law, class = void>
struct is_contact_law : std::false_type {};
template <class Law>
struct is_contact_law<Law, std::void_t<decltype(Law::evaluate(std::declval<const PairState&>(),
                                                              std::declval<const typename Law::Params&>(),
                                                              std::declval<ContactHistory&>()))>>
    : std::bool_constant<std::is_standard_layout_v<typename Law::Params> &&
                         std::is_same_v<decltype(Law::evaluate(std::declval<const PairState&>(),
                                                               std::declval<const typename Law::Params&>(),
                                                               std::declval<ContactHistory&>())),
                                        ContactForce> &&
                         noexcept(Law::evaluate(std::declval<const PairState&>(),
                                                std::declval<const typename Law::Params&>(),
                                                std::declval<ContactHistory&>()))> {};

}  // namespace wetdem::physics

namespace wetdem::physics {

/// PairState of one contact as plain numbers (core/lanes.hpp), for laws that also run in the
/// vectorised contact loop (physics/contact_batch.hpp). dt is passed to the law separately.
struct LanePairState {
    Lane3<double> normal;
    double overlap;
    Lane3<double> v_contact;
    Lane3<double> omega_rel;
    double r_eff, m_eff, branch_i, branch_j;
};

/// ContactForce as plain numbers.
struct LaneContactForce {
    Lane3<double> force_on_i, torque_on_i, torque_on_j;
    double normal_force;
};

[[nodiscard]] inline LanePairState lane_state(const PairState& s) noexcept
{
    return {to_lane(s.normal), s.overlap,  to_lane(s.v_contact), to_lane(s.omega_rel),
            s.r_eff,           s.m_eff,    s.branch_i,           s.branch_j};
}

[[nodiscard]] inline ContactForce to_contact_force(const LaneContactForce& f) noexcept
{
    ContactForce out;
    out.force_on_i = to_vec3(f.force_on_i);
    out.torque_on_i = to_vec3(f.torque_on_i);
    out.torque_on_j = to_vec3(f.torque_on_j);
    out.normal_force = f.normal_force;
    return out;
}

/// Pair state of two spheres; d = x_i - x_j (minimum image already applied by the caller),
/// dv = v_i - v_j. Branch lengths are r - overlap/2. \pre |d| > 0
[[nodiscard]] inline LanePairState sphere_pair_state(const Lane3<double>& d, const Lane3<double>& dv,
                                                     const Lane3<double>& omega_i, const Lane3<double>& omega_j,
                                                     double r_i, double r_j, double m_i, double m_j) noexcept
{
    LanePairState s;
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

/// The same with Vec3 in and a PairState out (single contacts, tests).
inline PairState make_sphere_pair_state(const Vec3& d, const Vec3& v_i, const Vec3& v_j,
                                        const Vec3& omega_i, const Vec3& omega_j, double r_i,
                                        double r_j, double m_i, double m_j, double dt) noexcept
{
    const LanePairState l = sphere_pair_state(to_lane(d), to_lane(Vec3(v_i - v_j)), to_lane(omega_i),
                                              to_lane(omega_j), r_i, r_j, m_i, m_j);
    PairState s;
    s.normal = to_vec3(l.normal);
    s.overlap = l.overlap;
    s.v_contact = to_vec3(l.v_contact);
    s.omega_rel = to_vec3(l.omega_rel);
    s.r_eff = l.r_eff;
    s.m_eff = l.m_eff;
    s.branch_i = l.branch_i;
    s.branch_j = l.branch_j;
    s.dt = dt;
    return s;
}

}  // namespace wetdem::physics
