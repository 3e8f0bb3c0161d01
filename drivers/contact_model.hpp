#pragma once
// The contact law of a case, chosen once at start-up: a std::variant visited outside the pair
// loop, so the loops themselves are templates on the law (no virtual call per pair); and the
// liquid bridge model of a wet case.
#include "io/case_spec.hpp"
#include "physics/hertz_mindlin.hpp"
#include "physics/linear_spring_dashpot.hpp"
#include "physics/liquid_bridge.hpp"
#include "physics/species_pairs.hpp"
#include "physics/wall_bridges.hpp"

#include <optional>
#include <variant>
#include <vector>

namespace wetdem::drivers {

template <class L>
struct ContactModelOf {
    using Law = L;
    physics::SpeciesPairTable<typename L::Params> particle;  ///< particle-particle, per species pair
    std::vector<typename L::Params> wall;                     ///< particle-wall, per species
    std::vector<std::vector<typename L::Params>> mesh;        ///< particle-mesh wall, per mesh, per species
};

using ContactModel = std::variant<ContactModelOf<physics::HertzMindlin>, ContactModelOf<physics::LinearSpringDashpot>>;

/// Physics parameters of the case's law for particle pairs and particle-wall pairs: one species
/// (tables of one) without [[species]] tables, else drivers/species_model.hpp. A mesh wall takes
/// the wall parameters the case would have with its material as [wall].
[[nodiscard]] ContactModel make_contact_model(const io::SimulationSpec& spec);

/// The particle-particle bridge model of a wet case ([liquid] enabled), none for a dry one.
[[nodiscard]] std::optional<physics::LiquidBridgeParams> make_liquid_model(const io::SimulationSpec& spec);

/// The wall bridge model of a wet case whose analytic walls (liquid.wall_bridges) or meshes
/// ([[mesh]] bridges = true) take bridges, none otherwise.
[[nodiscard]] std::optional<physics::WallBridgeParams> make_wall_bridge_model(const io::SimulationSpec& spec,
                                                                            const std::optional<physics::LiquidBridgeParams>& liquid);

/// The case's material in physics terms.
[[nodiscard]] physics::Material to_material(const io::MaterialSpec& m);

}  // namespace wetdem::drivers
