#include "drivers/species_model.hpp"

#include "core/solid_sphere.hpp"
#include "io/errors.hpp"
#include "io/species_mixture.hpp"
#include "physics/mixed_wettability.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace wetdem::drivers {

namespace {

/// The [[pair]] table of species (a, b), or nullptr.
const io::PairSpec* pair_spec(const io::SimulationSpec& spec, std::size_t a, std::size_t b)
{
    for (const io::PairSpec& p : spec.pairs)
        if ((p.a == a && p.b == b) || (p.a == b && p.b == a)) return &p;
    return nullptr;
}

/// The two materials of a pair with the [[pair]] table's e, mu_s, mu_r and k_n put into both, so
/// that the mixing rule (a mean) returns them exactly.
std::pair<physics::Material, physics::Material> pair_materials(const io::SimulationSpec& spec, std::size_t a, std::size_t b)
{
    physics::Material ma = to_material(spec.species[a].particle.material), mb = to_material(spec.species[b].particle.material);
    if (const io::PairSpec* o = pair_spec(spec, a, b)) {
        for (physics::Material* m : {&ma, &mb}) {
            if (o->restitution >= 0.0) m->restitution = o->restitution;
            if (o->friction >= 0.0) m->friction = o->friction;
            if (o->rolling_friction >= 0.0) m->rolling_friction = o->rolling_friction;
            if (o->stiffness >= 0.0) {
                m->stiffness = o->stiffness;
                m->collision_time = 0.0;
            }
        }
    }
    return {ma, mb};
}

/// The mass of species k's bead of its mean radius, kg.
double reference_mass(const io::SimulationSpec& spec, std::size_t k)
{
    const io::SimulationSpec view = io::species_view(spec, k);
    return solid_sphere_mass(view.particle.density, io::species_radii(view).front().mean_radius());
}

std::string pair_name(const io::SimulationSpec& spec, std::size_t a, std::size_t b)
{
    return "species '" + spec.species[a].name + "' and '" + spec.species[b].name + "'";
}

template <class Law, class MakePair, class MakeWall>
ContactModelOf<Law> tables(const io::SimulationSpec& spec, MakePair make_pair, MakeWall make_wall)
{
    const std::size_t n = spec.species.size();
    ContactModelOf<Law> model;
    model.particle.n = n;
    model.particle.values.resize(n * n);
    const physics::Material wall = to_material(spec.wall);
    for (std::size_t a = 0; a < n; ++a) {
        for (std::size_t b = 0; b < n; ++b) {
            const auto [ma, mb] = pair_materials(spec, a, b);
            try {
                model.particle.values[a * n + b] = make_pair(ma, mb, a, b);
            } catch (const std::invalid_argument& e) {
                throw io::CaseError("contact of " + pair_name(spec, a, b) + ": " + e.what());
            }
        }
        try {
            model.wall.push_back(make_wall(to_material(spec.species[a].particle.material), wall, a));
        } catch (const std::invalid_argument& e) {
            throw io::CaseError("contact of species '" + spec.species[a].name + "' with the walls: " + e.what());
        }
    }
    return model;
}

}  // namespace

ContactModel make_species_contact_model(const io::SimulationSpec& spec)
{
    if (spec.contact_model == io::ContactModel::HertzMindlin) {
        return tables<physics::HertzMindlin>(
            spec,
            [&spec](const physics::Material& ma, const physics::Material& mb, std::size_t a, std::size_t b) {
                physics::HertzMindlin::Params p = physics::make_params(ma, mb);
                if (const io::PairSpec* o = pair_spec(spec, a, b)) {
                    if (o->effective_youngs_modulus > 0.0) p.e_eff = o->effective_youngs_modulus;
                    if (o->effective_shear_modulus > 0.0) p.g_eff = o->effective_shear_modulus;
                }
                return p;
            },
            [](const physics::Material& m, const physics::Material& wall, std::size_t) {
                return physics::make_params(m, wall, physics::PairKind::particle_wall);
            });
    }
    return tables<physics::LinearSpringDashpot>(
        spec,
        [&spec](const physics::Material& ma, const physics::Material& mb, std::size_t a, std::size_t b) {
            const double m_a = reference_mass(spec, a), m_b = reference_mass(spec, b);
            const double m_ref = a == b ? 0.5 * m_a : m_a * m_b / (m_a + m_b);
            return physics::make_params(ma, mb, m_ref);
        },
        [&spec](const physics::Material& m, const physics::Material& wall, std::size_t a) {
            return physics::make_params(m, wall, reference_mass(spec, a), physics::PairKind::particle_wall);
        });
}

physics::BridgeParamsTable make_species_liquid_model(const io::SimulationSpec& spec, const physics::LiquidBridgeParams& base)
{
    if (spec.species.empty()) return physics::bridge_params_table(physics::single_species(base));
    const std::size_t n = spec.species.size();
    physics::SpeciesPairTable<physics::LiquidBridgeParams> table{n, std::vector<physics::LiquidBridgeParams>(n * n)};
    const double sigma = spec.liquid.surface_tension;
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b) {
            double theta_a = spec.species[a].contact_angle_deg * k_pi / 180.0;
            double theta_b = spec.species[b].contact_angle_deg * k_pi / 180.0;
            if (const io::PairSpec* o = pair_spec(spec, a, b); o != nullptr && o->contact_angle_deg >= 0.0)
                theta_a = theta_b = o->contact_angle_deg * k_pi / 180.0;
            table.values[a * n + b] = physics::mixed_bridge_params(base, sigma, theta_a, theta_b);
        }
    return physics::bridge_params_table(std::move(table));
}

}  // namespace wetdem::drivers
