#include "drivers/mesh_walls.hpp"

#include "core/vec3.hpp"
#include "drivers/scenario.hpp"
#include "io/case_file.hpp"
#include "io/errors.hpp"
#include "io/stl_file.hpp"
#include "physics/segment_triangle.hpp"

#include <sstream>
#include <stdexcept>

namespace wetdem::drivers {

physics::MeshMotion mesh_motion(const io::MeshSpec& mesh)
{
    physics::MeshMotion m;
    m.start = mesh.start_time;
    if (mesh.motion == io::MeshMotionKind::Rotate) {
        m.axis = mesh.axis;
        m.centre = mesh.centre;
        m.omega = 2.0 * k_pi * mesh.rpm / 60.0;
    } else if (mesh.motion == io::MeshMotionKind::Translate) {
        m.velocity = mesh.velocity;
    }
    return m;
}

std::vector<physics::MeshWall> make_mesh_walls(const io::SimulationSpec& spec, double reach, double bridge_reach)
{
    std::vector<physics::MeshWall> out;
    for (std::size_t k = 0; k < spec.meshes.size(); ++k) {
        const io::MeshSpec& m = spec.meshes[k];
        const std::string self = "mesh[" + std::to_string(k) + "].file";
        physics::TriangleSoup soup;
        try {
            soup = io::read_stl(io::resolve_case_path(spec, m.file));
        } catch (const io::CaseError& e) {
            throw io::CaseError("'" + self + "': " + e.what());
        }
        for (auto& t : soup)
            for (Vec3& p : t) p = m.scale * p + m.offset;
        physics::TriangleMesh mesh;
        try {
            mesh = physics::build_triangle_mesh(soup, m.weld_tolerance);
        } catch (const std::invalid_argument& e) {
            throw io::CaseError("'" + self + "' = \"" + m.file + "\": " + e.what());
        }
        const double share = static_cast<double>(mesh.dropped_degenerate) / static_cast<double>(soup.size());
        if (share > k_max_degenerate_share) {
            std::ostringstream msg;
            msg.precision(3);
            msg << "'" << self << "' = \"" << m.file << "\": " << mesh.dropped_degenerate << " of " << soup.size()
                << " triangles (" << 100.0 * share << " %) are degenerate (zero area, or corners welded together by "
                << "weld_tolerance); at most " << 100.0 * k_max_degenerate_share << " % may be";
            throw io::CaseError(msg.str());
        }
        out.emplace_back(std::move(mesh), mesh_motion(m), reach, m.bridges ? bridge_reach : 0.0);
    }
    return out;
}

int touched_mesh(const std::vector<physics::MeshWall>& meshes, const Vec3& x, double r, double t)
{
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const physics::MeshWall& wall = meshes[m];
        const Vec3 p = physics::mesh_pose(wall.motion, t).to_body(x);
        const std::uint32_t *first, *last;
        wall.grid.near(p, first, last);
        for (const std::uint32_t* tri = first; tri != last; ++tri) {
            const physics::ClosestPoint q = physics::closest_point_on_triangle(
                p, wall.mesh.corner(*tri, 0), wall.mesh.corner(*tri, 1), wall.mesh.corner(*tri, 2));
            if ((p - q.point).squaredNorm() < r * r) return static_cast<int>(m);
        }
    }
    return -1;
}

bool hidden_by_mesh(const std::vector<physics::MeshWall>& meshes, const Vec3& a, const Vec3& b, double t)
{
    for (const physics::MeshWall& wall : meshes) {
        const physics::MeshPose pose = physics::mesh_pose(wall.motion, t);
        const Vec3 pa = pose.to_body(a), pb = pose.to_body(b);
        const Vec3 lo = pa.cwiseMin(pb), hi = pa.cwiseMax(pb);
        for (std::uint32_t tri = 0; tri < wall.mesh.size(); ++tri) {
            const Vec3 &p0 = wall.mesh.corner(tri, 0), &p1 = wall.mesh.corner(tri, 1), &p2 = wall.mesh.corner(tri, 2);
            // the segment's box and the triangle's box must meet
            if ((p0.cwiseMax(p1).cwiseMax(p2).array() < lo.array()).any() ||
                (p0.cwiseMin(p1).cwiseMin(p2).array() > hi.array()).any())
                continue;
            if (physics::segment_crosses_triangle(pa, pb, p0, p1, p2)) return true;
        }
    }
    return false;
}

void check_mesh_overlaps(const io::SimulationSpec& spec, const std::vector<physics::MeshWall>& meshes,
                         const std::vector<io::ParticleRecord>& particles)
{
    const io::ParticleRecord* worst = nullptr;
    int which = -1;
    for (const io::ParticleRecord& p : particles) {
        if (worst != nullptr && p.id > worst->id) continue;
        const int m = touched_mesh(meshes, p.x, (1.0 - k_max_initial_wall_overlap) * p.radius, 0.0);
        if (m >= 0) worst = &p, which = m;
    }
    if (worst == nullptr) return;
    std::ostringstream msg;
    msg.precision(6);
    msg << "particle " << worst->id << " at (" << worst->x.x() << ", " << worst->x.y() << ", " << worst->x.z()
        << ") m with radius " << worst->radius << " m starts overlapping the mesh wall mesh[" << which << "] (\""
        << spec.meshes[static_cast<std::size_t>(which)].file << "\") by more than " << 100.0 * k_max_initial_wall_overlap
        << " % of its radius";
    throw io::CaseError(msg.str());
}

}  // namespace wetdem::drivers
