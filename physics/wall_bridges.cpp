#include "physics/wall_bridges.hpp"

#include <algorithm>

namespace wetdem::physics {

namespace {

/// per_species[k]: the parameters of species k (one entry: of every particle).
void apply_wall_bridges_of(ParticleStore& s, const std::vector<Wall>& walls, const WallBridgeParams* per_species,
                           bool one_species) noexcept
{
    for (std::size_t i = 0; i < s.num_owned(); ++i) {
        const WallBridgeParams& params = per_species[one_species ? 0 : s.species[i]];
        for (std::size_t w = 0; w < walls.size(); ++w) {
            WallHistory& h = s.wall_history[i][w];
            const WallContact c = wall_contact(walls[w], s.x[i], s.radius[i]);
            if (!c.touching) h.formed_dry = false;
            if (h.wet) {
                const double volume = h.share_first, gap = -c.overlap;
                if (bridge_ruptures(params.bridge, volume, gap)) {
                    s.film[i] += volume;
                    h.share_first = 0.0;
                    h.wet = false;
                } else {
                    s.force[i] -= capillary_force(params.bridge, 2.0 * c.r_eff, volume, gap) * c.normal;
                }
            } else if (c.touching && !h.formed_dry) {
                const double film = s.film[i];
                if (film <= params.bridge.v_min) {
                    h.formed_dry = true;
                    continue;
                }
                const double r = s.radius[i];
                const double v_max = params.v_max_absolute > 0.0 ? params.v_max_absolute : params.beta * r * r * r;
                h.share_first = std::min(film, v_max);
                s.film[i] = film - h.share_first;
                h.wet = true;
            }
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
