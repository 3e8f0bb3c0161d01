#include "physics/wall_forces.hpp"

namespace wetdem::physics {

void find_wall_candidates(const ParticleStore& s, const std::vector<Wall>& walls, double margin,
                          const std::unordered_map<GlobalId, std::uint32_t>& owned, WallContactStore& contacts)
{
    std::vector<WallCandidate> near;
    for (std::size_t i = 0; i < s.num_owned(); ++i)
        for (std::size_t w = 0; w < walls.size(); ++w)
            if (!clear_of_wall(walls[w], s.x[i], s.radius[i] + margin))
                near.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(w)});
    contacts.take_back(s, std::move(near), owned);
}

void refresh_wall_candidates(const ParticleStore& s, const std::vector<Wall>& walls, double margin, WallContactStore& contacts)
{
    contacts.save_engaged(s);
    std::unordered_map<GlobalId, std::uint32_t> owned;
    for (std::size_t i = 0; i < s.num_owned(); ++i) owned[s.gid[i]] = static_cast<std::uint32_t>(i);
    find_wall_candidates(s, walls, margin, owned, contacts);
}

}  // namespace wetdem::physics
