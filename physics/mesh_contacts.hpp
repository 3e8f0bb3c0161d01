#pragma once
// The contacts of one sphere (centre x, radius r) with a triangle mesh: one contact per touched
// feature of the surface, however many triangles share that feature.
//
// Each candidate triangle t gives its closest point q_t to x and the feature q_t lies on
// (physics/closest_point_triangle.hpp); t touches when |x - q_t| < r. Of the touching ones:
//   - a face contact is kept;
//   - an edge contact is kept unless one of the edge's triangles has a face contact, and only
//     once per edge (a sphere on the ridge between two faces touches the ridge once);
//   - a vertex contact is kept unless one of the vertex's triangles has a face contact or one of
//     its edges has a kept edge contact, and only once per vertex (a sphere in the apex of a
//     fan of six triangles touches it once).
// A sphere sliding over the shared edge of two coplanar triangles so goes face -> edge -> face
// with the same normal and overlap throughout: no bump. Two faces meeting at a concave crease
// both keep their face contacts: the sphere does touch both.
// The kept contact of a feature is the one of its lowest-numbered touching triangle; contacts
// come out in triangle order. For each contact:
//   d = |x - q|,  overlap = r - d,  normal n = (x - q) / d (the triangle's normal, towards x, at
//   d = 0),  R* = r (a flat face; also used on edges and vertices).
// Units: m.
#include "physics/closest_point_triangle.hpp"
#include "physics/triangle_mesh.hpp"

#include <cstdint>
#include <vector>

namespace wetdem::physics {

struct MeshContact {
    std::uint32_t triangle = 0;   ///< the triangle whose closest point this is
    TriangleFeature feature = TriangleFeature::face;
    std::uint32_t feature_id = 0; ///< the triangle (face), edge or vertex id in the mesh
    Vec3 point = Vec3::Zero();    ///< contact point on the surface, m
    Vec3 normal = Vec3::Zero();   ///< unit, from the surface to the sphere centre
    double overlap = 0.0;         ///< r - |x - q| > 0, m
};

/// The contacts of the sphere (x, r) with the triangles `candidates` (ascending ids) of mesh,
/// replacing the contents of `out` (see the header). `scratch` is work space.
void sphere_mesh_contacts(const TriangleMesh& mesh, const Vec3& x, double r, const std::uint32_t* candidates,
                          std::size_t count, std::vector<MeshContact>& out, std::vector<MeshContact>& scratch);

}  // namespace wetdem::physics
