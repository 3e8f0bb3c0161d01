#pragma once
// Rolling resistance, two laws (the case chooses one per contact kind, `rolling_model`), and the
// spring kinematics shared with the sliding (tangential) springs of the contact laws.
//
//   omega_r = omega_rel - (omega_rel . n) n                  relative rolling velocity, rad/s
//
// 1. "epsd2" (default): elastic-plastic spring with a limit (EPSD2-like)
//   xi_r   <- rotate_into_plane(xi_r, n) + omega_r dt         rolling spring (angle), rad
//   M_r     = -k_r xi_r,  k_r = 2.25 k_n mu_r^2 R*^2          torque on i, N m; k_r in N m/rad
//   |M_r|  <= mu_r R* F_n; on the limit M_r is capped and xi_r = -M_r / k_r
//
// 2. "constant_torque": a torque of constant magnitude against the rolling
//   M_r     = -mu_r R* F_n omega_r / |omega_r|,  M_r = 0 when |omega_r| = 0      torque on i, N m
//   no history: xi_r is kept at zero.
//
// k_n is the current normal stiffness of the law (N/m; Hertz: S_n = 2 E* sqrt(R* delta)),
// R* the effective radius (m), F_n the repulsive normal force (N, no capillary part), mu_r (-)
// the rolling friction coefficient. The torque on j is -M_r. History: xi_r in
// ContactHistory::rolling_spring (kept in the contact plane).
//
// Why a spring with a limit is the default and not the constant torque (LIGGGHTS cdt): a
// constant torque has no equilibrium at omega_r = 0; it flips sign every step about
// omega_r = 0, so a sphere on a slope chatters and creeps. The spring holds a sphere at rest
// on a slope with tan(alpha) < mu_r exactly (the spring takes the torque r m g sin(alpha) at a
// finite angle), and while rolling it sits on its limit, which is the constant torque
// mu_r R* F_n; a sphere rolling on a flat then decelerates at (5/7) mu_r g with either law.
// The stiffness k_r = 2.25 k_n mu_r^2 R*^2 is the one Ai et al. 2011 recommend; the limit is
// reached after a rolling angle F_n / (2.25 k_n mu_r R*). No rolling damping (as EPSD2), so a
// held sphere may keep a small undamped rocking about its rest position.
//
// The constant torque is there to match codes that use it (the reference case names LIGGGHTS
// cdt). Its known weakness, stated again: a sphere that should be at rest never is. The torque
// mu_r R* F_n (mu_r r m g on a flat) changes omega by mu_r r m g dt / I = 2.5 mu_r g dt / r in a
// step (I = 2/5 m r^2), so it reverses omega_r every step: the sphere "chatters" about
// omega_r = 0, the rolling torque and the sliding spring flip sign every step, and the angular
// velocity at which the forces are evaluated (the half-step one of velocity Verlet) swings
// between about +-1.25 mu_r g dt / r, an amplitude of order mu_r g dt / r
// (1e-3 rad/s for mu_r = 0.05, dt = 2.5 us, r = 1.25 mm; tests/physics/test_constant_torque_rolling.cpp).
// Refs: J. Ai, J.-F. Chen, J. M. Rotter, J. Y. Ooi, Powder Technol. 206 (2011) 269-282,
// doi:10.1016/j.powtec.2010.09.030 (the spring: model type C; the constant torque: model
// type A); LIGGGHTS rolling_friction epsd2 and cdt.
#include "core/lanes.hpp"
#include "physics/material.hpp"

#include <cmath>
#include <type_traits>

namespace wetdem::physics {

/// A spring vector carried over from the last step, turned into the plane normal to the current
/// unit normal n: projected onto that plane and rescaled to its old length (zero if it was
/// parallel to n). The caller's spring length is kept, so a rotating contact does not relax it.
[[nodiscard]] inline Lane3<double> rotate_into_plane(const Lane3<double>& spring, const Lane3<double>& n) noexcept
{
    const Lane3<double> projected = tangential_part(spring, n);
    const double p2 = squared_norm(projected);
    return select(p2 > 0.0, std::sqrt(squared_norm(spring) / p2) * projected, Lane3<double>{0.0, 0.0, 0.0});
}

/// Elastic-plastic spring in the contact plane with viscous damping and a limit:
///   spring <- rotate_into_plane(spring, n) + rate dt;   F = -stiffness spring - damping rate;
///   if |F| > limit: F <- limit F/|F| and spring <- -F / stiffness (the spring alone then carries
///   the capped force, so the contact slides at the limit and sticks again without a jump).
/// Used for sliding (rate = tangential velocity, F a force, limit mu F_n) and rolling (rate =
/// rolling angular velocity, F a torque, no damping: Damped = false skips the damping term).
/// Branch-free (both outcomes computed, one selected) so that it vectorises.
/// \pre rate is in the plane normal to n, stiffness > 0, limit >= 0
template <bool Damped = true>
[[nodiscard]] inline Lane3<double> limited_spring(const Lane3<double>& n, const Lane3<double>& rate, double stiffness,
                                                  double damping, double limit, double dt,
                                                  Lane3<double>& spring) noexcept
{
    spring = rotate_into_plane(spring, n) + dt * rate;
    Lane3<double> f = -stiffness * spring;
    if constexpr (Damped) f = f - damping * rate;
    const double f2 = squared_norm(f);
    const bool sliding = f2 > limit * limit;
    const Lane3<double> capped = (limit / std::sqrt(f2)) * f;
    spring = select(sliding, (-1.0 / stiffness) * capped, spring);
    return select(sliding, capped, f);
}

/// The run-time rolling model as a compile-time constant: calls f(tag) with
/// tag = std::integral_constant<RollingModel, model>, so that a loop over contacts is compiled
/// once per model and the (run-constant) choice is made outside it.
template <class F>
decltype(auto) with_rolling_model(RollingModel model, F&& f)
{
    if (model == RollingModel::constant_torque)
        return f(std::integral_constant<RollingModel, RollingModel::constant_torque>{});
    return f(std::integral_constant<RollingModel, RollingModel::epsd2>{});
}

/// -magnitude omega_r / |omega_r|, or zero when omega_r = 0 (branch-free).
[[nodiscard]] inline Lane3<double> torque_against(const Lane3<double>& omega_r, double magnitude) noexcept
{
    const double w2 = squared_norm(omega_r);
    const double scale = select(w2 > 0.0, magnitude / std::sqrt(select(w2 > 0.0, w2, 1.0)), 0.0);
    return (-scale) * omega_r;
}

struct RollingResistance {
    /// Rolling torque on i by the law `Model` (see the header); updates the rolling spring
    /// (the constant torque sets it to zero).
    /// normal: unit, from j to i; omega_rel = omega_i - omega_j (rad/s); r_eff = R* (m);
    /// normal_stiffness = k_n (N/m); normal_force = F_n >= 0 (N); mu_r >= 0; dt (s).
    template <RollingModel Model>
    [[nodiscard]] static Lane3<double> torque(const Lane3<double>& normal, const Lane3<double>& omega_rel, double r_eff,
                                              double normal_stiffness, double normal_force, double mu_r, double dt,
                                              Lane3<double>& spring) noexcept
    {
        const Lane3<double> zero{0.0, 0.0, 0.0};
        if (!(mu_r > 0.0)) {  // the same for every contact of a run
            spring = zero;
            return zero;
        }
        const Lane3<double> omega_r = tangential_part(omega_rel, normal);
        const double limit = mu_r * r_eff * normal_force;
        if constexpr (Model == RollingModel::constant_torque) {
            spring = zero;
            return torque_against(omega_r, limit);
        } else {
            const double k_r = 2.25 * normal_stiffness * mu_r * mu_r * r_eff * r_eff;
            return limited_spring<false>(normal, omega_r, k_r, 0.0, limit, dt, spring);
        }
    }
};

}  // namespace wetdem::physics
