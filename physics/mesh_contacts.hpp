#pragma once
// The contacts of one sphere (centre x, radius r) with a triangle mesh: one contact per touched
// feature of the surface, however many triangles share that feature.
//
// Each candidate triangle t gives its closest point q_t to x and the feature q_t lies on
// (physics/closest_point_triangle.hpp); t is near when |x - q_t| < r + s, s >= 0 the reach
// beyond contact (0 for contacts only; the rupture distance of the largest wall bridge when the
// mesh takes bridges, physics/mesh_wall_bridges.hpp). Of the near ones, a face contact is always
// kept; a contact on an edge or a vertex is kept unless a near contact on one of the triangles
// meeting at that edge or vertex precedes it: is deeper, or as deep and on a face, or as deep on
// the same kind of feature of a lower triangle. A contact never shadows a deeper one, so the
// touching contacts (overlap > 0) are the same for every s. So
//   - a sphere on the ridge between two faces touches the ridge once, and one in the apex of a
//     fan of six triangles touches the apex once (the group's first contact wins);
//   - on a flat or gently curved surface only the closest point of the triangles around it
//     counts: a sphere sliding over the shared edge of two coplanar triangles goes
//     face -> edge -> face with the same normal and overlap throughout (no bump);
//   - two faces meeting at a concave crease both keep their face contacts (the sphere does
//     touch both).
// Only neighbours of the feature are compared, so triangles should be larger than the disc of
// the surface within r of x (radius sqrt(2 r delta), about 0.2 mm for the paper's beads); on a
// finer mesh a sphere may get a second contact from a triangle two rings away.
// Contacts come out in the candidates' (ascending triangle) order. For each contact:
//   d = |x - q|,  overlap = r - d (> -s; <= 0: near, not touching),  normal n = (x - q) / d (the triangle's normal, towards x, at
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
    double overlap = 0.0;         ///< r - |x - q| > -s, m (> 0: touching)
};

/// The contacts of the sphere (x, r) with the triangles `candidates` (ascending ids) of mesh
/// within r + s of x, replacing the contents of `out` (see the header). `scratch` is work space.
void sphere_mesh_contacts(const TriangleMesh& mesh, const Vec3& x, double r, double s, const std::uint32_t* candidates,
                          std::size_t count, std::vector<MeshContact>& out, std::vector<MeshContact>& scratch);

/// The contact of the sphere (x, r) with triangle t alone: its closest point, normal and overlap
/// as sphere_mesh_contacts gives them (feature and feature_id included).
[[nodiscard]] MeshContact sphere_triangle_contact(const TriangleMesh& mesh, const Vec3& x, double r, std::uint32_t t) noexcept;

}  // namespace wetdem::physics
