#pragma once
// The point of a triangle (a, b, c) closest to a point p, and which feature of the triangle it
// lies on: the face (interior), one of the three edges, or one of the three vertices.
//
// With the barycentric coordinates of p's projection, the plane around the triangle splits into
// seven Voronoi regions: three vertex regions, three edge regions and the face. The region of p
// is found from the dot products
//   d1 = ab.ap, d2 = ac.ap, d3 = ab.bp, d4 = ac.bp, d5 = ab.cp, d6 = ac.cp      (ab = b - a, ...)
// and the signed areas va, vb, vc of the sub-triangles (C. Ericson, Real-Time Collision
// Detection, Morgan Kaufmann 2005, sec. 5.1.5). A point whose projection lies on an edge, or
// within a relative band of k_feature_band of it, is given to the edge, and one at or near a
// corner to the corner, so that two triangles sharing an edge or a corner name the same feature
// for it however the rounding falls (physics/mesh_contacts.hpp keeps one contact per feature).
// Units: those of the coordinates.
#include "core/vec3.hpp"

#include <cstdint>

namespace wetdem::physics {

/// Feature of a triangle: its interior, an edge (k: from corner k to corner k+1 mod 3) or a
/// corner k.
enum class TriangleFeature : std::uint8_t { face, edge, vertex };

struct ClosestPoint {
    Vec3 point = Vec3::Zero();                  ///< the closest point of the triangle
    TriangleFeature feature = TriangleFeature::face;
    std::uint8_t index = 0;                     ///< edge or corner number (0, 1, 2); 0 for the face
};

/// Barycentric band, relative, within which a point near an edge is given to the edge and a
/// point near a corner to the corner. Rounding can put the projection of a point on a shared
/// edge inside both triangles; with the band, both name the edge instead (and likewise at a
/// shared corner), so the two faces never both claim it.
inline constexpr double k_feature_band = 1e-10;

/// Closest point of triangle (a, b, c) to p. \pre the triangle is not degenerate (non-zero area)
[[nodiscard]] inline ClosestPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                                            const Vec3& c) noexcept
{
    const Vec3 ab = b - a;
    const Vec3 ac = c - a;
    const Vec3 ap = p - a;
    const double d1 = ab.dot(ap);
    const double d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0) return {a, TriangleFeature::vertex, 0};

    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp);
    const double d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3) return {b, TriangleFeature::vertex, 1};

    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp);
    const double d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6) return {c, TriangleFeature::vertex, 2};

    // a point on edge k at parameter t from corner k to corner k+1, or that corner within the band
    const auto on_edge = [&](std::uint8_t k, const Vec3& from, const Vec3& to, double t) -> ClosestPoint {
        if (t < k_feature_band) return {from, TriangleFeature::vertex, k};
        if (t > 1.0 - k_feature_band) return {to, TriangleFeature::vertex, static_cast<std::uint8_t>((k + 1) % 3)};
        return {Vec3(from + t * (to - from)), TriangleFeature::edge, k};
    };
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return on_edge(0, a, b, d1 / (d1 - d3));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return on_edge(1, b, c, (d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return on_edge(2, c, a, 1.0 - d2 / (d2 - d6));

    // inside: barycentric (u, v, w) of corners (a, b, c); within the band of an edge, on that edge
    const double inv = 1.0 / (va + vb + vc);
    const double v = vb * inv;
    const double w = vc * inv;
    const double u = 1.0 - v - w;
    if (w < k_feature_band) return on_edge(0, a, b, v / (u + v));
    if (u < k_feature_band) return on_edge(1, b, c, w / (v + w));
    if (v < k_feature_band) return on_edge(2, c, a, u / (w + u));
    return {Vec3(a + v * ab + w * ac), TriangleFeature::face, 0};
}

}  // namespace wetdem::physics
