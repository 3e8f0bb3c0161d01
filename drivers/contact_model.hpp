#pragma once
// The contact law of a case, chosen once at start-up: a std::variant visited outside the pair
// loop, so the loops themselves are templates on the law (no virtual call per pair).
#include "io/case_spec.hpp"
#include "physics/hertz_mindlin.hpp"
#include "physics/linear_spring_dashpot.hpp"

#include <variant>

namespace wetdem::drivers {

template <class L>
struct ContactModelOf {
    using Law = L;
    typename L::Params particle;  ///< particle-particle
    typename L::Params wall;      ///< particle-wall
};

using ContactModel = std::variant<ContactModelOf<physics::HertzMindlin>, ContactModelOf<physics::LinearSpringDashpot>>;

/// Physics parameters of the case's law for particle pairs and particle-wall pairs.
[[nodiscard]] ContactModel make_contact_model(const io::SimulationSpec& spec);

/// The case's material in physics terms.
[[nodiscard]] physics::Material to_material(const io::MaterialSpec& m);

}  // namespace wetdem::drivers
