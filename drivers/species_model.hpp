#pragma once
// The species-pair parameter tables of a case with [[species]] tables (physics/species_pairs.hpp),
// built once at set-up. Mixing rules, for species a and b with materials M_a, M_b:
//
//   E*, G*     Johnson's formulas from both materials (physics/material.hpp)
//   e          the mean (e_a + e_b) / 2, the damping calibrated for it (as [particle] pairs today)
//   mu_s, mu_r the mean of the two
//   linear law k_n: the mean of the two stiffnesses, or from the mean collision time with the
//              reference mass m* = m_a m_b / (m_a + m_b) of the two species' mean-radius beads
//              (m_a / 2 for a = b, as a one-species case), k_t = ratio k_n
//   walls      species a against the [wall] material by the same laws (friction and rolling
//              friction the wall's, e the mean of e_a and e_wall), one set per species
//   liquid     contact angle per species; a pair of two angles by physics/mixed_wettability.hpp
//
// The means are the rule wetdem already applies to a particle and a wall; LIGGGHTS asks for
// every pair's value explicitly and MercuryDPM for explicit mixed species, and so does a [[pair]]
// table here: any of e, mu_s, mu_r, E*, G* (Hertz-Mindlin), k_n (linear) and the contact angle it
// gives replaces the rule's value for that pair (e and k_n through the materials, so the linear
// law's collision time and the damping follow).
#include "drivers/contact_model.hpp"
#include "io/case_spec.hpp"
#include "physics/bridge_batch.hpp"
#include "physics/liquid_bridge.hpp"
#include "physics/species_pairs.hpp"

namespace wetdem::drivers {

/// The contact model of a case with [[species]] tables. \pre !spec.species.empty()
[[nodiscard]] ContactModel make_species_contact_model(const io::SimulationSpec& spec);

/// The bridge parameters per species pair of a wet case, with their viscous flag; `base` the
/// case's (make_liquid_model). Without [[species]] tables, a table of one holding `base`.
[[nodiscard]] physics::BridgeParamsTable make_species_liquid_model(const io::SimulationSpec& spec,
                                                                   const physics::LiquidBridgeParams& base);

}  // namespace wetdem::drivers
