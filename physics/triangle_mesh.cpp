#include "physics/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <unordered_map>

namespace wetdem::physics {
namespace {

/// Vertex welding: corners within `tolerance` of a vertex already seen become that vertex (the
/// lowest id among those within reach); tolerance 0 welds identical coordinates only.
class VertexWelder {
public:
    explicit VertexWelder(double tolerance) : tolerance_(tolerance) {}

    std::uint32_t vertex_of(const Vec3& p, std::vector<Vec3>& vertices)
    {
        const Cell home = cell_of(p);
        std::uint32_t best = k_none;
        const int reach = tolerance_ > 0.0 ? 1 : 0;
        for (int dx = -reach; dx <= reach; ++dx)
            for (int dy = -reach; dy <= reach; ++dy)
                for (int dz = -reach; dz <= reach; ++dz) {
                    const auto found = cells_.find(key_of({home[0] + dx, home[1] + dy, home[2] + dz}));
                    if (found == cells_.end()) continue;
                    for (const std::uint32_t v : found->second)
                        if ((vertices[v] - p).norm() <= tolerance_ && v < best) best = v;
                }
        if (best != k_none) return best;
        const auto id = static_cast<std::uint32_t>(vertices.size());
        vertices.push_back(p);
        cells_[key_of(home)].push_back(id);
        return id;
    }

private:
    using Cell = std::array<std::int64_t, 3>;
    static constexpr std::uint32_t k_none = 0xffffffffu;

    Cell cell_of(const Vec3& p) const
    {
        Cell c{};
        for (int k = 0; k < 3; ++k) {
            if (tolerance_ > 0.0) {
                c[k] = static_cast<std::int64_t>(std::floor(p[k] / tolerance_));
            } else {
                const double value = p[k] == 0.0 ? 0.0 : p[k];  // -0 and +0 are one coordinate
                std::memcpy(&c[k], &value, sizeof(double));
            }
        }
        return c;
    }
    static std::uint64_t key_of(const Cell& c)
    {
        std::uint64_t h = 1469598103934665603ull;
        for (const std::int64_t k : c) h = (h ^ static_cast<std::uint64_t>(k)) * 1099511628211ull;
        return h;
    }

    double tolerance_;
    // cells by hash; a collision only puts two cells' vertices in one list, the distance decides
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

/// Compressed rows: for each of `rows` items, the triangles listing it, in triangle order.
void incidence(std::size_t rows, const std::vector<std::array<std::uint32_t, 3>>& items_of_triangle,
               std::vector<std::uint32_t>& offsets, std::vector<std::uint32_t>& triangles)
{
    offsets.assign(rows + 1, 0);
    for (const auto& items : items_of_triangle)
        for (const std::uint32_t i : items) ++offsets[i + 1];
    for (std::size_t r = 0; r < rows; ++r) offsets[r + 1] += offsets[r];
    triangles.assign(offsets.back(), 0);
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t t = 0; t < items_of_triangle.size(); ++t)
        for (const std::uint32_t i : items_of_triangle[t]) triangles[fill[i]++] = static_cast<std::uint32_t>(t);
}

bool contains(const std::vector<std::uint32_t>& offsets, const std::vector<std::uint32_t>& triangles,
              std::uint32_t row, std::uint32_t t) noexcept
{
    const auto first = triangles.begin() + offsets[row];
    const auto last = triangles.begin() + offsets[row + 1];
    return std::binary_search(first, last, t);
}

}  // namespace

bool TriangleMesh::edge_has_triangle(std::uint32_t e, std::uint32_t t) const noexcept
{
    return contains(edge_offsets, edge_triangles, e, t);
}

bool TriangleMesh::vertex_has_triangle(std::uint32_t v, std::uint32_t t) const noexcept
{
    return contains(vertex_offsets, vertex_triangles, v, t);
}

TriangleMesh build_triangle_mesh(const TriangleSoup& soup, double weld_tolerance)
{
    if (!(weld_tolerance >= 0.0) || !std::isfinite(weld_tolerance))
        throw std::invalid_argument("the weld tolerance must be finite and >= 0");
    Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
    for (const auto& tri : soup)
        for (const Vec3& p : tri) {
            if (!p.allFinite()) throw std::invalid_argument("a triangle corner is not finite");
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
    const double diagonal = soup.empty() ? 0.0 : (hi - lo).norm();
    const double min_area = k_degenerate_area_ratio * diagonal * diagonal;

    TriangleMesh mesh;
    VertexWelder welder(weld_tolerance);
    std::unordered_map<std::uint64_t, std::uint32_t> edge_ids;
    for (const auto& tri : soup) {
        const Vec3 doubled_area = (tri[1] - tri[0]).cross(tri[2] - tri[0]);
        std::array<std::uint32_t, 3> v{};
        for (int k = 0; k < 3; ++k) v[k] = welder.vertex_of(tri[k], mesh.vertices);
        if (!(0.5 * doubled_area.norm() > min_area) || v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) {
            ++mesh.dropped_degenerate;
            continue;
        }
        std::array<std::uint32_t, 3> side{};
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = std::min(v[k], v[(k + 1) % 3]);
            const std::uint32_t b = std::max(v[k], v[(k + 1) % 3]);
            const std::uint64_t key = (static_cast<std::uint64_t>(a) << 32) | b;
            const auto [it, added] = edge_ids.emplace(key, static_cast<std::uint32_t>(mesh.edges.size()));
            if (added) mesh.edges.push_back({a, b});
            side[k] = it->second;
        }
        mesh.corners.push_back(v);
        mesh.sides.push_back(side);
        mesh.normals.push_back(doubled_area.normalized());
    }
    incidence(mesh.edges.size(), mesh.sides, mesh.edge_offsets, mesh.edge_triangles);
    incidence(mesh.vertices.size(), mesh.corners, mesh.vertex_offsets, mesh.vertex_triangles);
    return mesh;
}

}  // namespace wetdem::physics
