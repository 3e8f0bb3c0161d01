#pragma once
// The analytic walls drawn as triangles, for pictures (snapshots' wall grid in ParaView): the
// drum shell as a cylinder of n_around x 1 quads over its width, each end plate as a fan of
// n_around triangles, any other plane as the rectangle it cuts from the bounding box. A turning
// drum is drawn turned: every vertex rotated by `angle` about +y (the drum's axis; the right
// hand rule, as drivers::drum_angle counts it), so the picture turns with the walls although
// their surfaces look the same. Units: m.
#include "core/vec3.hpp"
#include "physics/mesh_motion.hpp"
#include "physics/triangle_mesh.hpp"
#include "physics/walls.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace wetdem::physics {

struct WallSurface {
    std::vector<Vec3> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;  ///< vertex ids, counter-clockwise seen from the domain
    std::vector<std::uint32_t> wall;                      ///< per triangle, the wall it draws (case order)
};

inline constexpr int k_wall_picture_segments = 96;  ///< quads around the shell, triangles per plate

/// The walls cut to the box [lo, hi], turned by `angle` about +y: the shell runs between the
/// planes across its axis (its end plates, drawn as discs of its radius) or, without them, over
/// the box in y; other planes are the rectangles the box cuts from them.
[[nodiscard]] WallSurface triangulate_walls(const std::vector<Wall>& walls, const Vec3& lo, const Vec3& hi,
                                            double angle);

/// Appends a mesh wall at `pose` (its vertices moved to the lab, its triangles as they are), each
/// triangle drawing wall `wall`.
void append_mesh_surface(WallSurface& surface, const TriangleMesh& mesh, const MeshPose& pose, std::uint32_t wall);

}  // namespace wetdem::physics
