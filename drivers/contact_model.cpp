#include "drivers/contact_model.hpp"

#include "core/solid_sphere.hpp"
#include "drivers/species_model.hpp"
#include "io/errors.hpp"
#include "io/size_distribution.hpp"

#include <stdexcept>

namespace wetdem::drivers {

physics::Material to_material(const io::MaterialSpec& m)
{
    physics::Material out;
    out.youngs_modulus = m.youngs_modulus;
    out.poisson_ratio = m.poisson_ratio;
    out.restitution = m.restitution;
    out.friction = m.friction;
    out.rolling_friction = m.rolling_friction;
    out.rolling_model = m.rolling_model == io::RollingModel::ConstantTorque ? physics::RollingModel::constant_torque
                                                                            : physics::RollingModel::epsd2;
    out.stiffness = m.stiffness;
    out.collision_time = m.collision_time;
    out.tangential_stiffness_ratio = m.tangential_stiffness_ratio;
    return out;
}

ContactModel make_contact_model(const io::SimulationSpec& spec)
{
    if (!spec.species.empty()) return make_species_contact_model(spec);
    const physics::Material particle = to_material(spec.particle.material), wall = to_material(spec.wall);
    try {
        if (spec.contact_model == io::ContactModel::HertzMindlin) {
            return ContactModelOf<physics::HertzMindlin>{
                physics::single_species(physics::make_params(particle, particle)),
                {physics::make_params(particle, wall, physics::PairKind::particle_wall)}};
        }
        // The linear law's collision time refers to two particles of the case's reference radius
        // (the number-mean radius, io/size_distribution.hpp; m* = m/2) and, for walls, to one
        // such particle against an immovable wall (m* = m).
        const double r = io::reference_radius(spec);
        const double m = solid_sphere_mass(spec.particle.density, r);
        return ContactModelOf<physics::LinearSpringDashpot>{
            physics::single_species(physics::make_params(particle, particle, 0.5 * m)),
            {physics::make_params(particle, wall, m, physics::PairKind::particle_wall)}};
    } catch (const std::invalid_argument& e) {
        throw io::CaseError(std::string("contact: ") + e.what());
    }
}

std::optional<physics::LiquidBridgeParams> make_liquid_model(const io::SimulationSpec& spec)
{
    if (!spec.liquid.enabled) return std::nullopt;
    return physics::make_liquid_bridge_params(spec.liquid.surface_tension, spec.liquid.contact_angle_deg * k_pi / 180.0,
                                              spec.liquid.beta, spec.liquid.v_max, spec.liquid.v_min,
                                              spec.liquid.distribution_coefficient);
}

std::optional<physics::WallBridgeParams> make_wall_bridge_model(const io::SimulationSpec& spec,
                                                                const std::optional<physics::LiquidBridgeParams>& liquid)
{
    if (!liquid || !spec.liquid.wall_bridges) return std::nullopt;
    return physics::WallBridgeParams{*liquid, spec.liquid.wall_beta, spec.liquid.wall_v_max};
}

}  // namespace wetdem::drivers
