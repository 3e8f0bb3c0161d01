#include "drivers/contact_model.hpp"

#include "core/solid_sphere.hpp"
#include "io/errors.hpp"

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
    const physics::Material particle = to_material(spec.particle.material), wall = to_material(spec.wall);
    try {
        if (spec.contact_model == io::ContactModel::HertzMindlin) {
            return ContactModelOf<physics::HertzMindlin>{
                physics::make_params(particle, particle),
                physics::make_params(particle, wall, physics::PairKind::particle_wall)};
        }
        // The linear law's collision time refers to two particles of the case radius (m* = m/2)
        // and, for walls, to one particle against an immovable wall (m* = m).
        const double r = spec.particle.radius;
        const double m = solid_sphere_mass(spec.particle.density, r);
        return ContactModelOf<physics::LinearSpringDashpot>{
            physics::make_params(particle, particle, 0.5 * m),
            physics::make_params(particle, wall, m, physics::PairKind::particle_wall)};
    } catch (const std::invalid_argument& e) {
        throw io::CaseError(std::string("contact: ") + e.what());
    }
}

}  // namespace wetdem::drivers
