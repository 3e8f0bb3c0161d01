#pragma once
// Flow velocity and granular temperature of the particles of a rotating drum (reference paper,
// Figs. 3 and 7):
//
//   flow velocity        phi_i = v_i - Omega x x_i                      m/s
//   granular temperature T_i   = 1/2 |phi_i - phi_av,i|^2               m^2/s^2
//   phi_av,i = mean of phi_j over the particles j with |x_j - x_i| <= c r_i (i itself included),
//   c = observables.temperature_radius (3 in the paper).
//
// Omega x x_i is the velocity the particle would have if it turned rigidly with the drum, so
// phi is the motion relative to the drum and T the local velocity fluctuation. The mean over the
// neighbourhood is summed in global-id order: T is the same bit for bit on any number of ranks.
#include "core/cell_grid.hpp"
#include "core/vec3.hpp"

#include <vector>

namespace wetdem::physics {

/// phi = v - Omega x x, m/s.
[[nodiscard]] inline Vec3 flow_velocity(const Vec3& v, const Vec3& x, const Vec3& omega) noexcept
{
    return v - omega.cross(x);
}

/// A particle as the granular temperature sees it (trivially copyable, sent between ranks).
struct FlowPoint {
    GlobalId gid = 0;
    double x[3] = {0, 0, 0};    ///< position, m
    double phi[3] = {0, 0, 0};  ///< flow velocity, m/s
};

/// T_i of points[0, n_measured), each over the points of `points` (all of them, measured or not)
/// within reach[i] of it. `domain` supplies the minimum image of periodic directions and the
/// box. \pre reach.size() == n_measured <= points.size(); gids distinct.
[[nodiscard]] std::vector<double> granular_temperature(const std::vector<FlowPoint>& points, std::size_t n_measured,
                                                       const std::vector<double>& reach, const CellGrid& domain);

}  // namespace wetdem::physics
