#pragma once
// Walls: infinite planes and the inside of a cylinder whose axis is the y axis through the
// origin (the drum shell). Wall geometry never changes; a wall moves only within its own surface,
// with surface velocity at a point q
//   u(q) = velocity + omega_wall x q                                      m/s
// (a plane translating within its plane, or a drum shell and its end plates turning about the
// y axis; for a turning plane omega_wall must be along its normal and for the shell along y, so
// that u stays tangential; the builders keep to this).
//
// Contact of a sphere (centre x, radius r) with a wall, as seen by the contact laws:
//   plane:    d = (x - p) . n_w,  overlap = r - d,  normal = n_w (into the domain),
//             contact point q = x - d n_w (on the plane),  R* = r
//   cylinder: rho = distance of x from the axis, overlap = rho + r - R, normal = -(radial unit
//             vector) (towards the axis), q = the point of the shell on that radius,
//             R* = r R / (R - r)  (a sphere inside a concave surface of radius R: 1/R* = 1/r - 1/R)
// The distance from the centre to q is r - overlap (the branch length b_i of the law).
// Units: SI.
#include "core/vec3.hpp"

#include <array>
#include <cmath>
#include <vector>

namespace wetdem::physics {

enum class WallShape {
    plane,            ///< infinite plane through `point` with unit `normal` into the domain
    cylinder_inside,  ///< inside of the cylinder of `radius` about the y axis through the origin
};

struct Wall {
    WallShape shape = WallShape::plane;
    Vec3 point = Vec3::Zero();       ///< plane: a point of the plane, m
    Vec3 normal = Vec3::UnitZ();     ///< plane: unit normal, pointing into the domain
    double radius = 0.0;             ///< cylinder: radius R, m
    Vec3 velocity = Vec3::Zero();    ///< translational surface velocity (tangential), m/s
    Vec3 omega_wall = Vec3::Zero();  ///< angular velocity about the origin, rad/s
};

/// Geometry and kinematics of a sphere-wall contact (filled whether or not touching).
struct WallContact {
    bool touching = false;                 ///< overlap > 0
    Vec3 normal = Vec3::Zero();            ///< unit, from the wall to the particle
    double overlap = 0.0;                  ///< m (negative: surface gap)
    Vec3 point = Vec3::Zero();             ///< contact point on the wall surface, m
    Vec3 surface_velocity = Vec3::Zero();  ///< wall surface velocity at `point`, m/s
    double r_eff = 0.0;                    ///< effective radius R*, m
};

/// Surface velocity of the wall at q, m/s.
[[nodiscard]] inline Vec3 wall_surface_velocity(const Wall& w, const Vec3& q) noexcept
{
    return w.velocity + w.omega_wall.cross(q);
}

/// Cheap test that a sphere at x with radius r does not touch wall w (no square root): false
/// means "maybe touching", then wall_contact() decides.
[[nodiscard]] inline bool clear_of_wall(const Wall& w, const Vec3& x, double r) noexcept
{
    if (w.shape == WallShape::plane) return (x - w.point).dot(w.normal) >= r;
    const double inner = w.radius - r;
    return inner > 0.0 && x.x() * x.x() + x.z() * x.z() < inner * inner;
}

/// Contact of a sphere at x with radius r with wall w (see the header). A sphere centred on the
/// cylinder axis has no defined normal and is reported as not touching.
[[nodiscard]] inline WallContact wall_contact(const Wall& w, const Vec3& x, double r) noexcept
{
    WallContact c;
    if (w.shape == WallShape::plane) {
        const double d = (x - w.point).dot(w.normal);
        c.normal = w.normal;
        c.overlap = r - d;
        c.point = x - d * w.normal;
        c.r_eff = r;
    } else {
        const Vec3 radial(x.x(), 0.0, x.z());
        const double rho = radial.norm();
        if (!(rho > 0.0)) return c;
        c.normal = (-1.0 / rho) * radial;
        c.overlap = rho + r - w.radius;
        c.point = Vec3(x.x() * (w.radius / rho), x.y(), x.z() * (w.radius / rho));
        c.r_eff = r * w.radius / (w.radius - r);
    }
    c.touching = c.overlap > 0.0;
    c.surface_velocity = wall_surface_velocity(w, c.point);
    return c;
}

/// A plane through `point` with normal along `normal` (normalised here), moving with `velocity`.
/// Throws std::invalid_argument if normal is zero or velocity has a component along it.
[[nodiscard]] Wall make_plane_wall(const Vec3& point, const Vec3& normal, const Vec3& velocity = Vec3::Zero());

/// The drum: shell of radius R about the y axis (particles inside), then, with end_plates, the
/// end plates at y = -width/2 (normal +y) and y = +width/2 (normal -y), all at rest (see
/// set_rotation). An axially periodic drum (drivers/scenario.hpp) has the shell only.
/// Throws std::invalid_argument unless R > 0 and width > 0.
[[nodiscard]] std::vector<Wall> make_drum_walls(double radius, double width, bool end_plates = true);

/// Planes bounding the box [lo, hi] in its non-periodic directions, in the order xlo xhi ylo yhi
/// zlo zhi (skipping periodic directions); velocities[k] is the velocity of face k in that full
/// order. Throws std::invalid_argument if lo >= hi in a walled direction or a velocity is not
/// within its face.
[[nodiscard]] std::vector<Wall> make_box_walls(const Vec3& lo, const Vec3& hi, const std::array<bool, 3>& periodic,
                                               const std::array<Vec3, 6>& velocities = {
                                                   Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(),
                                                   Vec3::Zero(), Vec3::Zero()});

/// Sets every wall's angular velocity about the origin (e.g. (0, Omega, 0) for the drum).
/// Throws std::invalid_argument if that would move a wall out of its own surface (omega not
/// along a turning plane's normal, or not along y for a cylinder).
void set_rotation(std::vector<Wall>& walls, const Vec3& omega);

}  // namespace wetdem::physics
