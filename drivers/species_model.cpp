#include "drivers/species_model.hpp"

#include "core/solid_sphere.hpp"
#include "io/errors.hpp"
#include "io/size_distribution.hpp"
#include "io/species_mixture.hpp"
#include "physics/mixed_wettability.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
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

/// The smallest bead species k inserts (io/size_distribution.hpp): its radius (m) and mass (kg).
struct SmallestBead {
    double radius;
    double mass;
};

SmallestBead smallest_bead(const io::SimulationSpec& spec, std::size_t k)
{
    const io::SimulationSpec view = io::species_view(spec, k);
    const double r = io::radius_distribution(view).min_radius();
    return {r, solid_sphere_mass(view.particle.density, r)};
}

/// The refusal of [[pair]] table `o`'s `leaf` (given value `value` in `unit`): dt beyond
/// k_max_dt_fraction of the pair's contact time t (s), `why` how t follows.
[[noreturn]] void refuse_pair_time_step(const io::SimulationSpec& spec, const io::PairSpec& o, const char* leaf,
                                        double value, const char* unit, double t, const std::string& why)
{
    const std::size_t k = static_cast<std::size_t>(&o - spec.pairs.data());
    std::ostringstream m;
    m << "'pair[" << k << "]." << leaf << "' = " << value << " " << unit << " makes the contact time of "
      << pair_name(spec, o.a, o.b) << " " << std::setprecision(4) << t << " s (" << why << "), and 'time.dt' = "
      << std::setprecision(6) << spec.time.dt << " s is larger than " << io::k_max_dt_fraction << " x that";
    throw io::CaseError(m.str());
}

/// A [[pair]] table's E* or G* (`leaf`, `given`, Pa) in place of the mixing rule's `rule`, checked
/// as the species' materials are (io/case_file.cpp): the pair's time is the shorter Rayleigh time
/// of the two species' smallest beads, t_R ∝ 1/sqrt(modulus), scaled by sqrt(rule / given). A
/// pair given its rule's value is then held to its two species' own checks, which have passed.
void check_pair_modulus(const io::SimulationSpec& spec, const io::PairSpec& o, const char* leaf, double rule, double given)
{
    double t_r = std::numeric_limits<double>::infinity();
    for (const std::size_t k : {o.a, o.b}) {
        const io::SimulationSpec view = io::species_view(spec, k);
        const io::MaterialSpec& m = view.particle.material;
        const double t = rayleigh_time(smallest_bead(spec, k).radius, view.particle.density, m.youngs_modulus, m.poisson_ratio);
        t_r = std::min(t_r, t);
    }
    const double t = t_r * std::sqrt(rule / given);
    if (spec.time.dt > io::k_max_dt_fraction * t) {
        std::ostringstream why;
        why << std::setprecision(4) << "the Rayleigh time " << t_r << " s of their smallest beads x sqrt(" << rule
            << " Pa, the mixing rule's value, / the given " << given << " Pa)";
        refuse_pair_time_step(spec, o, leaf, given, "Pa", t, why.str());
    }
}

/// A [[pair]] table's linear stiffness k_n (N/m), checked as the species' are (io/case_file.cpp):
/// the collision time t_c = pi sqrt(m* / k_n) of the two species' smallest beads,
/// m* = m_a m_b / (m_a + m_b).
void check_pair_stiffness(const io::SimulationSpec& spec, const io::PairSpec& o, double k_n)
{
    const double m_a = smallest_bead(spec, o.a).mass, m_b = smallest_bead(spec, o.b).mass;
    const double m_eff = m_a * m_b / (m_a + m_b);
    const double t_c = k_pi * std::sqrt(m_eff / k_n);
    if (spec.time.dt > io::k_max_dt_fraction * t_c) {
        std::ostringstream why;
        why << std::setprecision(4) << "pi sqrt(m*/k_n) with m* = " << m_eff << " kg of their smallest beads";
        refuse_pair_time_step(spec, o, "stiffness", k_n, "N/m", t_c, why.str());
    }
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
                    if (o->effective_youngs_modulus > 0.0) {
                        check_pair_modulus(spec, *o, "effective_youngs_modulus", p.e_eff, o->effective_youngs_modulus);
                        p.e_eff = o->effective_youngs_modulus;
                    }
                    if (o->effective_shear_modulus > 0.0) {
                        check_pair_modulus(spec, *o, "effective_shear_modulus", p.g_eff, o->effective_shear_modulus);
                        p.g_eff = o->effective_shear_modulus;
                    }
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
            if (const io::PairSpec* o = pair_spec(spec, a, b); o != nullptr && o->stiffness > 0.0)
                check_pair_stiffness(spec, *o, o->stiffness);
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
