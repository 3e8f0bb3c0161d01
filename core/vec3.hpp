#pragma once
// Basic types shared by every layer: 3-vectors, global ids and small vector helpers.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace wetdem {

using Vec3 = Eigen::Vector3d;
using GlobalId = std::uint64_t;  ///< particle id, unique over all ranks, stable for a whole run

inline constexpr double k_pi = 3.14159265358979323846;

/// Volume of a sphere of radius r, 4/3 pi r^3 (m^3 for r in m).
[[nodiscard]] constexpr double sphere_volume(double r) noexcept { return 4.0 / 3.0 * k_pi * r * r * r; }

/// v / |v|, or the zero vector when |v| == 0 (used for directions of possibly vanishing motion).
inline Vec3 normalized_or_zero(const Vec3& v) noexcept
{
    const double n = v.norm();
    return n > 0.0 ? Vec3(v / n) : Vec3::Zero();
}

/// Component of v in the plane normal to the unit vector n.
inline Vec3 tangential_part(const Vec3& v, const Vec3& n) noexcept { return v - v.dot(n) * n; }

}  // namespace wetdem
