#include "physics/wall_forces.hpp"

namespace wetdem::physics {

void find_wall_candidates(ParticleStore& s, const std::vector<Wall>& walls, double margin,
                          std::vector<WallCandidate>& out)
{
    if (walls.size() > static_cast<std::size_t>(k_max_walls))
        throw std::length_error("find_wall_candidates: more walls than k_max_walls");
    out.clear();
    for (std::size_t i = 0; i < s.num_owned(); ++i)
        for (std::size_t w = 0; w < walls.size(); ++w) {
            if (clear_of_wall(walls[w], s.x[i], s.radius[i] + margin)) open_wall_contact(s.wall_history[i][w]);
            else out.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(w)});
        }
}

}  // namespace wetdem::physics
