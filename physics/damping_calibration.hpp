#pragma once
// Damping coefficients that give a requested coefficient of restitution e exactly for the
// *clipped* normal laws used in wetdem, whose repulsive force is F_n = max(elastic + damping, 0).
//
// The textbook relations (e = exp(-pi zeta / sqrt(1 - zeta^2)) for the linear law, the
// Tsuji / LIGGGHTS beta = ln e / sqrt(ln^2 e + pi^2) for Hertz) ignore the clipping: the damping
// force turns attractive before the overlap closes, and once the total is clipped to zero the
// particles separate at the velocity they have then. Both laws reduce to velocity-independent
// dimensionless impact problems (x = overlap / length scale, ' = d/d tau, x(0) = 0, x'(0) = 1,
// contact ends when x returns to 0, e = -x'(end)):
//
//   Hertz:   F_n = max(4/3 E* sqrt(R*) delta^{3/2} - c sqrt(m* S_n) v_n, 0),  S_n = 2 E* sqrt(R* delta)
//            ->  x'' = -max(x^{3/2} + a x^{1/4} x', 0),   a = sqrt(3/2) c
//            (scales: K = 4/3 E* sqrt(R*), T^{5/2} = m* / (K sqrt(v_0)), L = v_0 T)
//   linear:  F_n = max(k_n delta - gamma_n v_n, 0),  gamma_n = 2 zeta sqrt(m* k_n)
//            ->  x'' = -max(x + 2 zeta x', 0)    (scales: T = sqrt(m*/k_n), L = v_0 T)
//
// v_n = (relative velocity of i w.r.t. j) . n < 0 while approaching, so -v_n = d delta / dt.
// The ODEs are integrated with RK4 (steps graded from tau = 0, where x^{1/4} is not smooth, and
// halved onto the end event), and c or zeta is found by bisection. Accuracy: |e - e_requested| < 1e-9
// (checked in tests/physics/test_damping_calibration.cpp against the closed form of Schwager & Poschel,
// Granular Matter 9 (2007) 465, doi:10.1007/s10035-007-0065-z, for the linear law). No cache is kept:
// every call is a pure function of its argument (a few ms), so results are deterministic.
namespace wetdem::physics {

/// Outcome of one dimensionless head-on impact.
struct ImpactResult {
    double restitution;  ///< -x' at the end of contact, -
    double duration;     ///< dimensionless time from first touch until the overlap is zero again, -
};

/// Solves x'' = -max(x^{3/2} + a x^{1/4} x', 0). \pre a >= 0
[[nodiscard]] ImpactResult hertz_impact(double a);

/// Solves x'' = -max(x + 2 zeta x', 0). \pre zeta >= 0
[[nodiscard]] ImpactResult linear_impact(double zeta);

/// Hertz damping factor c in F_damp = -c sqrt(m* S_n) v_n that gives restitution e (a = sqrt(3/2) c).
/// \pre 0 < e <= 1 (throws std::invalid_argument otherwise); e = 1 gives 0.
[[nodiscard]] double hertz_damping_factor(double e);

/// Linear damping ratio zeta in gamma_n = 2 zeta sqrt(m* k_n) that gives restitution e.
/// \pre 0 < e <= 1 (throws std::invalid_argument otherwise); e = 1 gives 0.
[[nodiscard]] double linear_damping_ratio(double e);

/// Dimensionless duration of a linear-law impact with restitution e: the overlap lasts
/// linear_contact_duration(e) * sqrt(m*/k_n) seconds, whatever the impact velocity.
[[nodiscard]] double linear_contact_duration(double e);

}  // namespace wetdem::physics
