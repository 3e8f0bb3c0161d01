#pragma once
// Whether the segment from a to b crosses the triangle (p0, p1, p2): the Moeller-Trumbore test
// (T. Moeller, B. Trumbore, J. Graphics Tools 2 (1997) 21) with the segment's parameter
//   x(s) = a + s (b - a),  0 <= s <= 1,
// and the barycentric coordinates (u, v) of the crossing point, u, v >= 0, u + v <= 1. A segment
// in the triangle's plane (|det| below a relative 1e-12) counts as not crossing. Used to find
// the lattice sites that a mesh wall hides from a point known to be in the open (drivers/scenario.cpp).
// Units: those of the coordinates.
#include "core/vec3.hpp"

#include <cmath>

namespace wetdem::physics {

[[nodiscard]] inline bool segment_crosses_triangle(const Vec3& a, const Vec3& b, const Vec3& p0, const Vec3& p1,
                                                   const Vec3& p2) noexcept
{
    const Vec3 d = b - a, e1 = p1 - p0, e2 = p2 - p0;
    const Vec3 h = d.cross(e2);
    const double det = e1.dot(h);
    if (!(std::abs(det) > 1e-12 * d.norm() * e1.norm() * e2.norm())) return false;
    const double inv = 1.0 / det;
    const Vec3 s = a - p0;
    const double u = inv * s.dot(h);
    if (u < 0.0 || u > 1.0) return false;
    const Vec3 q = s.cross(e1);
    const double v = inv * d.dot(q);
    if (v < 0.0 || u + v > 1.0) return false;
    const double t = inv * e2.dot(q);
    return t >= 0.0 && t <= 1.0;
}

}  // namespace wetdem::physics
