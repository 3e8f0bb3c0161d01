#include "physics/mesh_wall_bridges.hpp"

#include <algorithm>
#include <limits>

namespace wetdem::physics {

double mesh_bridge_reach(const std::vector<WallBridgeParams>& per_species, double r_max) noexcept
{
    double reach = 0.0;
    for (const WallBridgeParams& p : per_species)
        reach = std::max(reach, rupture_distance(p.bridge, wall_bridge_max_volume(p, r_max)));
    return reach;
}

void apply_mesh_wall_bridges(ParticleStore& s, const std::vector<MeshWall>& meshes, MeshContacts& c,
                             const std::vector<WallBridgeParams>& per_species, double t)
{
    std::vector<MeshPose> poses;
    for (const MeshWall& m : meshes) poses.push_back(mesh_pose(m.motion, t));
    const bool one_species = per_species.size() == 1;
    for (std::size_t n = 0; n < c.num_near(); ++n) {
        const std::uint32_t i = c.near_particle(n);
        const WallBridgeParams& params = per_species[one_species ? 0 : s.species[i]];
        MeshSlots& slots = c.near_slots(n);
        for (MeshSlot& slot : slots) {
            const MeshWall& wall = meshes[slot.mesh];
            if (!(wall.bridge_reach > 0.0)) continue;
            const MeshPose& pose = poses[slot.mesh];
            step_wall_bridge(s, i, slot.history, slot.history.touching, params, [&] {
                if (slot.triangle == k_lost_triangle)  // out of reach: beyond any rupture distance
                    return WallGap{std::numeric_limits<double>::infinity(), Vec3::Zero(), s.radius[i]};
                const MeshContact q = sphere_triangle_contact(wall.mesh, pose.to_body(s.x[i]), s.radius[i], slot.triangle);
                return WallGap{-q.overlap, pose.direction_to_lab(q.normal), s.radius[i]};
            });
        }
        slots.erase(std::remove_if(slots.begin(), slots.end(), [](const MeshSlot& q) { return !q.history.engaged(); }),
                    slots.end());
    }
}

void add_mesh_bridge_liquid(const MeshContacts& c, std::vector<double>& per_owned)
{
    for (std::size_t n = 0; n < c.num_near(); ++n)
        for (const MeshSlot& slot : c.near_slots(n)) per_owned[c.near_particle(n)] += slot.history.share_first;
}

std::int64_t count_mesh_bridges(const MeshContacts& c) noexcept
{
    std::int64_t n = 0;
    for (std::size_t k = 0; k < c.num_near(); ++k)
        for (const MeshSlot& slot : c.near_slots(k)) n += slot.history.wet ? 1 : 0;
    return n;
}

}  // namespace wetdem::physics
