#pragma once
// A triangulated surface with its connectivity: vertices shared between triangles (welded from
// the triangle soup of an STL file), the edges, and which triangles meet at each edge and each
// vertex. The connectivity lets a sphere that touches an edge or a vertex shared by several
// triangles get one contact (physics/mesh_contacts.hpp), and lets a contact's history follow
// it onto a neighbouring triangle.
//
// Welding: two corners closer than `weld_tolerance` (m) are one vertex; vertices are numbered in
// the order their first corner appears in the soup, edges in the order of their first triangle
// (then corner), so the numbering depends on the soup only. A triangle whose area is at most
// k_degenerate_area_ratio x (diagonal of the bounding box)^2, or whose corners weld together, is
// degenerate: it is dropped and counted. Normals follow the corner order (right hand).
// Units: m.
#include "core/vec3.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace wetdem::physics {

using TriangleSoup = std::vector<std::array<Vec3, 3>>;

inline constexpr double k_degenerate_area_ratio = 1e-14;

struct TriangleMesh {
    std::vector<Vec3> vertices;
    std::vector<std::array<std::uint32_t, 3>> corners;  ///< per triangle, its vertex ids
    std::vector<std::array<std::uint32_t, 3>> sides;    ///< per triangle, edge k (corner k to k+1) as edge id
    std::vector<std::array<std::uint32_t, 2>> edges;    ///< per edge, its vertex ids (lower first)
    std::vector<Vec3> normals;                          ///< per triangle, unit
    // incidence lists in compressed rows: the triangles of edge e are
    // edge_triangles[edge_offsets[e] .. edge_offsets[e + 1]), ascending; likewise for vertices
    std::vector<std::uint32_t> edge_offsets, edge_triangles;
    std::vector<std::uint32_t> vertex_offsets, vertex_triangles;
    std::size_t dropped_degenerate = 0;  ///< soup triangles dropped as degenerate

    [[nodiscard]] std::size_t size() const noexcept { return corners.size(); }
    [[nodiscard]] const Vec3& corner(std::size_t t, int k) const noexcept { return vertices[corners[t][k]]; }
    /// Whether triangle t touches edge e (is one of its triangles).
    [[nodiscard]] bool edge_has_triangle(std::uint32_t e, std::uint32_t t) const noexcept;
    /// Whether triangle t has vertex v as a corner.
    [[nodiscard]] bool vertex_has_triangle(std::uint32_t v, std::uint32_t t) const noexcept;
};

/// The mesh of a triangle soup (see the header). Throws std::invalid_argument if a coordinate
/// is not finite or weld_tolerance < 0.
[[nodiscard]] TriangleMesh build_triangle_mesh(const TriangleSoup& soup, double weld_tolerance);

}  // namespace wetdem::physics
