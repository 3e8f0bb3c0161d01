#pragma once
// Liquid bridges between particles and walls (off by default: the reference drum's walls are
// hydrophobic). Walls hold no liquid, so a wall bridge is all the particle's:
//   formation on contact:  V_b = min(film, V_max,w), V_max,w = beta_w r^3 or an absolute value;
//                          film <= V_min forms none and the contact stays dry until it opens
//   force while it lasts:  the Willett force of physics/liquid_bridge.hpp with the bridge radius
//                          of a sphere against a plane, R = 2 R* (R* the wall contact's effective
//                          radius: r for a plane), i.e. f_max = 4 pi r sigma cos(theta) on a plane
//   rupture at S > S_c(V_b): all of V_b returns to the particle's film.
// Bridges with walls take no part in the C_D redistribution of particle-particle ruptures.
// Applied by each particle's owner after the particle-particle events, to the wall candidates
// (core/wall_contact_store.hpp: every pair that may touch or holds a bridge; any other pair has
// no bridge and cannot form one), by particle, then wall in the walls' fixed order. History:
// WallHistory::share_first (V_b), wet, formed_dry. Units: SI.
#include "core/particle_store.hpp"
#include "core/wall_contact_store.hpp"
#include "physics/liquid_bridge.hpp"
#include "physics/walls.hpp"

#include <algorithm>
#include <vector>

namespace wetdem::physics {

struct WallBridgeParams {
    LiquidBridgeParams bridge;  ///< sigma cos(theta), rupture factor, v_min (beta / v_max unused)
    double beta = 0.0;          ///< V_max,w = beta r^3 when v_max_absolute == 0
    double v_max_absolute = 0.0;///< m^3
};

/// Largest wall bridge of a particle of radius r, V_max,w, m^3.
[[nodiscard]] inline double wall_bridge_max_volume(const WallBridgeParams& p, double r) noexcept
{
    return p.v_max_absolute > 0.0 ? p.v_max_absolute : p.beta * r * r * r;
}

/// Where owned particle i is against a wall that may hold a bridge with it.
struct WallGap {
    double separation = 0.0;  ///< surface separation S = -overlap, m
    Vec3 normal = Vec3::Zero();  ///< unit, from the wall to i
    double r_eff = 0.0;       ///< the contact's effective radius R*, m
};

/// One step of the bridge between owned particle i and one wall, h its history with that wall,
/// `touching` whether they overlap now (see the header); gap_of() gives the WallGap, called only
/// while a bridge exists.
template <class GapOf>
inline void step_wall_bridge(ParticleStore& s, std::size_t i, WallHistory& h, bool touching, const WallBridgeParams& params,
                             GapOf&& gap_of) noexcept
{
    if (!touching) h.formed_dry = false;
    if (h.wet) {
        const WallGap g = gap_of();
        const double volume = h.share_first;
        if (bridge_ruptures(params.bridge, volume, g.separation)) {
            s.film[i] += volume;
            h.share_first = 0.0;
            h.wet = false;
        } else {
            s.force[i] -= capillary_force(params.bridge, 2.0 * g.r_eff, volume, g.separation) * g.normal;
        }
    } else if (touching && !h.formed_dry) {
        const double film = s.film[i];
        if (film <= params.bridge.v_min) {
            h.formed_dry = true;
            return;
        }
        h.share_first = std::min(film, wall_bridge_max_volume(params, s.radius[i]));
        s.film[i] = film - h.share_first;
        h.wet = true;
    }
}

/// Adds the capillary forces of existing wall bridges, ruptures and forms wall bridges, for the
/// candidates of `contacts`. \pre contact forces of this step already summed (WallHistory::touching is current)
void apply_wall_bridges(ParticleStore& s, const std::vector<Wall>& walls, WallContactStore& contacts,
                        const WallBridgeParams& params) noexcept;

/// The same with the parameters of each particle's species (per_species[k]: species k's, its
/// contact angle; a species without bridges has no film, so it forms none).
void apply_wall_bridges(ParticleStore& s, const std::vector<Wall>& walls, WallContactStore& contacts,
                        const std::vector<WallBridgeParams>& per_species) noexcept;

}  // namespace wetdem::physics
