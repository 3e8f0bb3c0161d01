#include "physics/mesh_contacts.hpp"

#include <cmath>

namespace wetdem::physics {
namespace {

/// Order of precedence among the touching contacts: the deeper first, then face before edge
/// before vertex, then the lower triangle (a total order, so exactly one contact of a group wins).
bool precedes(const MeshContact& a, const MeshContact& b) noexcept
{
    if (a.overlap != b.overlap) return a.overlap > b.overlap;
    if (a.feature != b.feature) return a.feature < b.feature;
    return a.triangle < b.triangle;
}

/// Whether contact c on an edge or a vertex is shadowed: a touching contact on a triangle of
/// that edge or vertex precedes it.
bool shadowed(const TriangleMesh& mesh, const std::vector<MeshContact>& touching, const MeshContact& c) noexcept
{
    const bool on_edge = c.feature == TriangleFeature::edge;
    for (const MeshContact& other : touching) {
        if (&other == &c || !precedes(other, c)) continue;
        if (on_edge ? mesh.edge_has_triangle(c.feature_id, other.triangle)
                    : mesh.vertex_has_triangle(c.feature_id, other.triangle))
            return true;
    }
    return false;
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
    for (const MeshContact& c : touching)
        if (c.feature == TriangleFeature::face || !shadowed(mesh, touching, c)) out.push_back(c);
}

}  // namespace wetdem::physics
