#pragma once
// 3-vectors of plain numbers for kernels written once and run both on one contact (T = double,
// e.g. a wall contact) and inside loops over many contacts that the compiler vectorises (the
// batched pair loop, physics/contact_batch.hpp). Everything here is branch-free: a choice per
// contact is `select(condition, a, b)`, which the vectoriser turns into a blend.
//
// Every operation is written in the order Eigen uses for Vec3, so a kernel gives the same bits
// as the Vec3 expressions it replaces: dot(a, b) = (a.x b.x + a.y b.y) + a.z b.z; cross as
// Eigen's cross(). -ffp-contract=off (CMakeLists.txt) keeps multiply and add separate.
#include "core/vec3.hpp"

namespace wetdem {

template <class T>
struct Lane3 {
    T x, y, z;
};

template <class T>
[[nodiscard]] inline Lane3<T> operator+(const Lane3<T>& a, const Lane3<T>& b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T>
[[nodiscard]] inline Lane3<T> operator-(const Lane3<T>& a, const Lane3<T>& b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T>
[[nodiscard]] inline Lane3<T> operator-(const Lane3<T>& a) noexcept { return {-a.x, -a.y, -a.z}; }
template <class T>
[[nodiscard]] inline Lane3<T> operator*(const T& s, const Lane3<T>& a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
template <class T>
[[nodiscard]] inline Lane3<T> operator/(const Lane3<T>& a, const T& s) noexcept { return {a.x / s, a.y / s, a.z / s}; }
template <class T>
[[nodiscard]] inline T dot(const Lane3<T>& a, const Lane3<T>& b) noexcept { return (a.x * b.x + a.y * b.y) + a.z * b.z; }
template <class T>
[[nodiscard]] inline T squared_norm(const Lane3<T>& a) noexcept { return dot(a, a); }
template <class T>
[[nodiscard]] inline Lane3<T> cross(const Lane3<T>& a, const Lane3<T>& b) noexcept
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// a - (a . n) n: the part of a in the plane normal to the unit vector n.
template <class T>
[[nodiscard]] inline Lane3<T> tangential_part(const Lane3<T>& a, const Lane3<T>& n) noexcept { return a - dot(a, n) * n; }

/// condition ? a : b, per component.
[[nodiscard]] inline double select(bool condition, double a, double b) noexcept { return condition ? a : b; }
template <class T>
[[nodiscard]] inline Lane3<T> select(bool condition, const Lane3<T>& a, const Lane3<T>& b) noexcept
{
    return {select(condition, a.x, b.x), select(condition, a.y, b.y), select(condition, a.z, b.z)};
}

[[nodiscard]] inline Lane3<double> to_lane(const Vec3& v) noexcept { return {v.x(), v.y(), v.z()}; }
[[nodiscard]] inline Vec3 to_vec3(const Lane3<double>& v) noexcept { return {v.x, v.y, v.z}; }

}  // namespace wetdem
