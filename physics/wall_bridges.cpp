#include "physics/wall_bridges.hpp"

namespace wetdem::physics {

namespace {

/// per_species[k]: the parameters of species k (one entry: of every particle).
void apply_wall_bridges_of(ParticleStore& s, const std::vector<Wall>& walls, WallContactStore& contacts,
                           const WallBridgeParams* per_species, bool one_species) noexcept
{
    const std::vector<WallCandidate>& candidates = contacts.candidates();
    for (std::size_t k = 0; k < candidates.size(); ++k) {
        const std::size_t i = candidates[k].particle;
        const WallBridgeParams& params = per_species[one_species ? 0 : s.species[i]];
        const WallContact c = wall_contact(walls[candidates[k].wall], s.x[i], s.radius[i]);
        step_wall_bridge(s, i, contacts.histories()[k], c.touching, params,
                         [&c] { return WallGap{-c.overlap, c.normal, c.r_eff}; });
    }
}

}  // namespace

void apply_wall_bridges(ParticleStore& s, const std::vector<Wall>& walls, WallContactStore& contacts,
                        const WallBridgeParams& params) noexcept
{
    apply_wall_bridges_of(s, walls, contacts, &params, true);
}

void apply_wall_bridges(ParticleStore& s, const std::vector<Wall>& walls, WallContactStore& contacts,
                        const std::vector<WallBridgeParams>& per_species) noexcept
{
    apply_wall_bridges_of(s, walls, contacts, per_species.data(), per_species.size() == 1);
}

}  // namespace wetdem::physics
