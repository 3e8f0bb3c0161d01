#include "physics/damping_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace wetdem::physics {
namespace {

struct OdeState {
    double t;  ///< dimensionless time
    double x;  ///< dimensionless overlap
    double v;  ///< dx/dt
};

// One classical RK4 step of x'' = -max(g(x, v), 0), g the unclipped repulsive force.
template <class Force>
OdeState rk4_step(const Force& g, const OdeState& s, double h)
{
    auto accel = [&g](double x, double v) { return -std::max(g(x, v), 0.0); };
    const double k1x = s.v, k1v = accel(s.x, s.v);
    const double k2x = s.v + 0.5 * h * k1v, k2v = accel(s.x + 0.5 * h * k1x, s.v + 0.5 * h * k1v);
    const double k3x = s.v + 0.5 * h * k2v, k3v = accel(s.x + 0.5 * h * k2x, s.v + 0.5 * h * k2v);
    const double k4x = s.v + h * k3v, k4v = accel(s.x + h * k3x, s.v + h * k3v);
    return {s.t + h, s.x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x),
            s.v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)};
}

// Integrates from x = 0, x' = 1 until the particles separate: either the overlap has closed or
// the total force has been clipped to zero while receding (from then on x'' = 0, so x' is final
// and the overlap closes after a further x / |x'|). Steps grow as grade * t from t = 0, where
// x^{1/4} is not smooth, up to h_max; the step that crosses the end is halved until it is
// shorter than h_event, which locates the end to that precision.
template <class Force>
ImpactResult integrate_impact(const Force& g)
{
    constexpr double h_max = 1e-3, grade = 0.02, h_first = 1e-9, h_event = 1e-14;
    constexpr long max_steps = 20'000'000;
    OdeState s{0.0, 0.0, 1.0};
    double h_limit = h_max;
    for (long step = 0; step < max_steps; ++step) {
        const double h = std::min(h_limit, std::max(h_first, grade * s.t));
        const OdeState next = rk4_step(g, s, h);
        const bool ended = next.v < 0.0 && (next.x <= 0.0 || g(next.x, next.v) <= 0.0);
        if (!ended) {
            s = next;
            continue;
        }
        if (h > h_event) {
            h_limit = 0.5 * h;  // retry the crossing with a shorter step
            continue;
        }
        const double e = -next.v;
        return {e, next.t + next.x / e};
    }
    throw std::runtime_error("damping calibration: impact did not end within the step budget");
}

// The parameter p >= 0 for which impact(p).restitution == e; restitution falls monotonically
// from 1 at p = 0.
template <class Impact>
double bisect_restitution(double e, const Impact& impact, const char* who)
{
    if (!(e > 0.0 && e <= 1.0))
        throw std::invalid_argument(std::string(who) + ": restitution " + std::to_string(e) +
                                    " is outside (0, 1]");
    if (e == 1.0) return 0.0;
    double lo = 0.0, hi = 0.25;
    while (impact(hi).restitution > e) {
        lo = hi;
        hi *= 2.0;
        if (hi > 1e6)
            throw std::invalid_argument(std::string(who) + ": restitution " + std::to_string(e) +
                                        " needs an unphysically large damping");
    }
    for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (impact(mid).restitution > e)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace

ImpactResult hertz_impact(double a)
{
    return integrate_impact([a](double x, double v) {
        const double xp = std::max(x, 0.0);
        const double root = std::sqrt(xp);
        return xp * root + a * std::sqrt(root) * v;  // x^{3/2} + a x^{1/4} x'
    });
}

ImpactResult linear_impact(double zeta)
{
    return integrate_impact([zeta](double x, double v) { return x + 2.0 * zeta * v; });
}

double hertz_damping_factor(double e)
{
    const double a = bisect_restitution(e, hertz_impact, "hertz_damping_factor");
    return a / std::sqrt(1.5);
}

double linear_damping_ratio(double e) { return bisect_restitution(e, linear_impact, "linear_damping_ratio"); }

double linear_contact_duration(double e) { return linear_impact(linear_damping_ratio(e)).duration; }

}  // namespace wetdem::physics
