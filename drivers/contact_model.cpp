#include "drivers/contact_model.hpp"

#include "core/solid_sphere.hpp"
#include "drivers/species_model.hpp"
#include "io/errors.hpp"
#include "io/size_distribution.hpp"
#include "io/species_mixture.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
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

namespace {

ContactModel make_analytic_contact_model(const io::SimulationSpec& spec)
{
    if (!spec.species.empty()) return make_species_contact_model(spec);
    const physics::Material particle = to_material(spec.particle.material), wall = to_material(spec.wall);
    try {
        if (spec.contact_model == io::ContactModel::HertzMindlin) {
            return ContactModelOf<physics::HertzMindlin>{
                physics::single_species(physics::make_params(particle, particle)),
                {physics::make_params(particle, wall, physics::PairKind::particle_wall)},
                {}};
        }
        // The linear law's collision time refers to two particles of the case's reference radius
        // (the number-mean radius, io/size_distribution.hpp; m* = m/2) and, for walls, to one
        // such particle against an immovable wall (m* = m).
        const double r = io::reference_radius(spec);
        const double m = solid_sphere_mass(spec.particle.density, r);
        return ContactModelOf<physics::LinearSpringDashpot>{
            physics::single_species(physics::make_params(particle, particle, 0.5 * m)),
            {physics::make_params(particle, wall, m, physics::PairKind::particle_wall)},
            {}};
    } catch (const std::invalid_argument& e) {
        throw io::CaseError(std::string("contact: ") + e.what());
    }
}

}  // namespace

ContactModel make_contact_model(const io::SimulationSpec& spec)
{
    ContactModel model = make_analytic_contact_model(spec);
    for (std::size_t k = 0; k < spec.meshes.size(); ++k) {
        io::SimulationSpec as_wall = spec;
        as_wall.wall = spec.meshes[k].material;
        as_wall.meshes.clear();
        ContactModel of_mesh;
        try {
            of_mesh = make_analytic_contact_model(as_wall);
        } catch (const io::CaseError& e) {
            throw io::CaseError("mesh[" + std::to_string(k) + "]: " + e.what());
        }
        std::visit([&of_mesh](auto& all) { all.mesh.push_back(std::get<std::decay_t<decltype(all)>>(of_mesh).wall); }, model);
    }
    return model;
}

namespace {

/// dt <= k_max_dt_fraction x m* / c_max for two of the smallest beads of each species that takes
/// part in bridges (the whole case without [[species]] tables): the explicit step must resolve
/// the viscous relaxation of a bridge at its cut-off (m* / c ∝ r).
void check_viscous_time_step(const io::SimulationSpec& spec, const physics::ViscousBridgeParams& viscous)
{
    for (std::size_t k = 0; k < io::species_count(spec); ++k) {
        if (!spec.species.empty() && !spec.species[k].bridges) continue;
        const io::SimulationSpec one = io::species_view(spec, k);
        const double r = io::radius_distribution(one).min_radius();
        const double m_eff = 0.5 * solid_sphere_mass(one.particle.density, r);
        const double t_v = m_eff / physics::viscous_damping_bound(viscous, physics::viscous_radius(r, r));
        if (spec.time.dt > io::k_max_dt_fraction * t_v) {
            std::ostringstream m;
            m << "'time.dt' = " << spec.time.dt << " s is larger than " << io::k_max_dt_fraction
              << " x the viscous time m*/c = " << std::setprecision(4) << t_v << " s of the bridges of particles of radius "
              << r << " m" << (spec.species.empty() ? "" : " (species[" + std::to_string(k) + "])")
              << " (c = 6 pi eta R*^2 / s_min with 'liquid.viscosity' = " << viscous.viscosity
              << " Pa s, 'liquid.viscous_min_separation' = " << viscous.min_separation << " m)";
            throw io::CaseError(m.str());
        }
    }
}

}  // namespace

std::optional<physics::LiquidBridgeParams> make_liquid_model(const io::SimulationSpec& spec)
{
    if (!spec.liquid.enabled) return std::nullopt;
    const physics::ViscousBridgeParams viscous{spec.liquid.viscosity, spec.liquid.viscous_min_separation};
    if (viscous.viscosity > 0.0) check_viscous_time_step(spec, viscous);
    return physics::make_liquid_bridge_params(spec.liquid.surface_tension, spec.liquid.contact_angle_deg * k_pi / 180.0,
                                              spec.liquid.beta, spec.liquid.v_max, spec.liquid.v_min,
                                              spec.liquid.distribution_coefficient, viscous);
}

std::optional<physics::WallBridgeParams> make_wall_bridge_model(const io::SimulationSpec& spec,
                                                                const std::optional<physics::LiquidBridgeParams>& liquid)
{
    const bool mesh_bridges = std::any_of(spec.meshes.begin(), spec.meshes.end(), [](const io::MeshSpec& m) { return m.bridges; });
    if (!liquid || !(spec.liquid.wall_bridges || mesh_bridges)) return std::nullopt;
    return physics::WallBridgeParams{*liquid, spec.liquid.wall_beta, spec.liquid.wall_v_max};
}

}  // namespace wetdem::drivers
