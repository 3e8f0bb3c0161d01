#include "physics/mesh_contacts.hpp"

#include <algorithm>
#include <cmath>

namespace wetdem::physics {
namespace {

bool has_face_contact_on(const std::vector<MeshContact>& touching, std::uint32_t triangle) noexcept
{
    return std::any_of(touching.begin(), touching.end(), [&](const MeshContact& c) {
        return c.feature == TriangleFeature::face && c.triangle == triangle;
    });
}

bool kept(const std::vector<MeshContact>& out, TriangleFeature feature, std::uint32_t id) noexcept
{
    return std::any_of(out.begin(), out.end(),
                       [&](const MeshContact& c) { return c.feature == feature && c.feature_id == id; });
}

/// Whether an edge contact is shadowed: a triangle of the edge touches with its face.
bool edge_shadowed(const TriangleMesh& mesh, const std::vector<MeshContact>& touching, std::uint32_t edge) noexcept
{
    for (std::uint32_t k = mesh.edge_offsets[edge]; k < mesh.edge_offsets[edge + 1]; ++k)
        if (has_face_contact_on(touching, mesh.edge_triangles[k])) return true;
    return false;
}

/// Whether a vertex contact is shadowed: a triangle of the vertex touches with its face, or an
/// edge ending at the vertex has a kept contact.
bool vertex_shadowed(const TriangleMesh& mesh, const std::vector<MeshContact>& touching,
                     const std::vector<MeshContact>& out, std::uint32_t vertex) noexcept
{
    for (std::uint32_t k = mesh.vertex_offsets[vertex]; k < mesh.vertex_offsets[vertex + 1]; ++k)
        if (has_face_contact_on(touching, mesh.vertex_triangles[k])) return true;
    return std::any_of(out.begin(), out.end(), [&](const MeshContact& c) {
        if (c.feature != TriangleFeature::edge) return false;
        const auto& ends = mesh.edges[c.feature_id];
        return ends[0] == vertex || ends[1] == vertex;
    });
}

}  // namespace

void sphere_mesh_contacts(const TriangleMesh& mesh, const Vec3& x, double r, const std::uint32_t* candidates,
                          std::size_t count, std::vector<MeshContact>& out, std::vector<MeshContact>& scratch)
{
    std::vector<MeshContact>& touching = scratch;
    touching.clear();
    out.clear();
    for (std::size_t k = 0; k < count; ++k) {
        const std::uint32_t t = candidates[k];
        const ClosestPoint q = closest_point_on_triangle(x, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2));
        const Vec3 gap = x - q.point;
        const double d2 = gap.squaredNorm();
        if (!(d2 < r * r)) continue;
        MeshContact c;
        c.triangle = t;
        c.feature = q.feature;
        c.feature_id = q.feature == TriangleFeature::face   ? t
                       : q.feature == TriangleFeature::edge ? mesh.sides[t][q.index]
                                                            : mesh.corners[t][q.index];
        c.point = q.point;
        const double d = std::sqrt(d2);
        c.normal = d > 0.0 ? Vec3(gap / d) : Vec3(mesh.normals[t].dot(gap) >= 0.0 ? mesh.normals[t] : -mesh.normals[t]);
        c.overlap = r - d;
        touching.push_back(c);
    }
    // faces, then edges, then vertices decide; each pass reads the decisions of the ones before
    for (const MeshContact& c : touching)
        if (c.feature == TriangleFeature::face) out.push_back(c);
    for (const MeshContact& c : touching)
        if (c.feature == TriangleFeature::edge && !kept(out, TriangleFeature::edge, c.feature_id) &&
            !edge_shadowed(mesh, touching, c.feature_id))
            out.push_back(c);
    for (const MeshContact& c : touching)
        if (c.feature == TriangleFeature::vertex && !kept(out, TriangleFeature::vertex, c.feature_id) &&
            !vertex_shadowed(mesh, touching, out, c.feature_id))
            out.push_back(c);
    std::sort(out.begin(), out.end(),
              [](const MeshContact& a, const MeshContact& b) { return a.triangle < b.triangle; });
}

}  // namespace wetdem::physics
