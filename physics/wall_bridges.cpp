#include "physics/wall_bridges.hpp"

namespace wetdem::physics {

namespace {

/// per_species[k]: the parameters of species k (one entry: of every particle).
void apply_wall_bridges_of(ParticleStore& s, const std::vector<Wall>& walls, const WallBridgeParams* per_species,
                           bool one_species) noexcept
{
    for (std::size_t i = 0; i < s.num_owned(); ++i) {
        const WallBridgeParams& params = per_species[one_species ? 0 : s.species[i]];
        for (std::size_t w = 0; w < walls.size(); ++w) {
            const WallContact c = wall_contact(walls[w], s.x[i], s.radius[i]);
            step_wall_bridge(s, i, s.wall_history[i][w], c.touching, params,
                             [&c] { return WallGap{-c.overlap, c.normal, c.r_eff}; });
        }
    }
}

}  // namespace

void apply_wall_bridges(ParticleStore& s, const std::vector<Wall>& walls, const WallBridgeParams& params) noexcept
{
    apply_wall_bridges_of(s, walls, &params, true);
}

void apply_wall_bridges(ParticleStore& s, const std::vector<Wall>& walls,
                        const std::vector<WallBridgeParams>& per_species) noexcept
{
    apply_wall_bridges_of(s, walls, per_species.data(), per_species.size() == 1);
}

}  // namespace wetdem::physics
