#include "physics/mesh_contacts.hpp"

#include <cmath>

namespace wetdem::physics {
namespace {

/// Order of precedence among the near contacts: the deeper first, then face before edge
/// before vertex, then the lower triangle (a total order, so exactly one contact of a group wins).
bool precedes(const MeshContact& a, const MeshContact& b) noexcept
{
    if (a.overlap != b.overlap) return a.overlap > b.overlap;
    if (a.feature != b.feature) return a.feature < b.feature;
    return a.triangle < b.triangle;
}

/// Whether contact c on an edge or a vertex is shadowed: a near contact on a triangle of that
/// edge or vertex precedes it.
bool shadowed(const TriangleMesh& mesh, const std::vector<MeshContact>& near, const MeshContact& c) noexcept
{
    const bool on_edge = c.feature == TriangleFeature::edge;
    for (const MeshContact& other : near) {
        if (&other == &c || !precedes(other, c)) continue;
        if (on_edge ? mesh.edge_has_triangle(c.feature_id, other.triangle)
                    : mesh.vertex_has_triangle(c.feature_id, other.triangle))
            return true;
    }
    return false;
}

/// The contact of the sphere (x, r) with triangle t whose closest point to x is q.
MeshContact contact_at(const TriangleMesh& mesh, const Vec3& x, double r, std::uint32_t t, const ClosestPoint& q) noexcept
{
    const Vec3 gap = x - q.point;
    const double d = gap.norm();
    MeshContact c;
    c.triangle = t;
    c.feature = q.feature;
    c.feature_id = q.feature == TriangleFeature::face   ? t
                   : q.feature == TriangleFeature::edge ? mesh.sides[t][q.index]
                                                        : mesh.corners[t][q.index];
    c.point = q.point;
    c.normal = d > 0.0 ? Vec3(gap / d) : Vec3(mesh.normals[t].dot(gap) >= 0.0 ? mesh.normals[t] : -mesh.normals[t]);
    c.overlap = r - d;
    return c;
}

}  // namespace

MeshContact sphere_triangle_contact(const TriangleMesh& mesh, const Vec3& x, double r, std::uint32_t t) noexcept
{
    return contact_at(mesh, x, r, t, closest_point_on_triangle(x, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)));
}

void sphere_mesh_contacts(const TriangleMesh& mesh, const Vec3& x, double r, double s, const std::uint32_t* candidates,
                          std::size_t count, std::vector<MeshContact>& out, std::vector<MeshContact>& scratch)
{
    std::vector<MeshContact>& near = scratch;
    near.clear();
    out.clear();
    const double reach = r + s;
    for (std::size_t k = 0; k < count; ++k) {
        const std::uint32_t t = candidates[k];
        const ClosestPoint q = closest_point_on_triangle(x, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2));
        if (!((x - q.point).squaredNorm() < reach * reach)) continue;
        near.push_back(contact_at(mesh, x, r, t, q));
    }
    for (const MeshContact& c : near)
        if (c.feature == TriangleFeature::face || !shadowed(mesh, near, c)) out.push_back(c);
}

}  // namespace wetdem::physics
