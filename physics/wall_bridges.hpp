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
// Applied by each particle's owner after the particle-particle events, walls in their fixed
// order. History: WallHistory::share_first (V_b), wet, formed_dry. Units: SI.
#include "core/particle_store.hpp"
#include "physics/liquid_bridge.hpp"
#include "physics/walls.hpp"

#include <vector>

namespace wetdem::physics {

struct WallBridgeParams {
    LiquidBridgeParams bridge;  ///< sigma cos(theta), rupture factor, v_min (beta / v_max unused)
    double beta = 0.0;          ///< V_max,w = beta r^3 when v_max_absolute == 0
    double v_max_absolute = 0.0;///< m^3
};

/// Adds the capillary forces of existing wall bridges, ruptures and forms wall bridges.
/// \pre contact forces of this step already summed (WallHistory::touching is current)
void apply_wall_bridges(ParticleStore& s, const std::vector<Wall>& walls, const WallBridgeParams& params) noexcept;

/// The same with the parameters of each particle's species (per_species[k]: species k's, its
/// contact angle; a species without bridges has no film, so it forms none).
void apply_wall_bridges(ParticleStore& s, const std::vector<Wall>& walls,
                        const std::vector<WallBridgeParams>& per_species) noexcept;

}  // namespace wetdem::physics
