// Particle species (issue #16 item 2): the pair tables follow the stated mixing rules and the
// [[pair]] overrides; the insertion draws species by number or volume fraction, keyed by
// (seed, id); a species without bridges never holds liquid nor a bridge, and a two-species wet
// drum conserves its liquid and gives the same bits on any number of ranks.
#include "core/keyed_random.hpp"
#include "drivers/contact_model.hpp"
#include "drivers/measures.hpp"
#include "drivers/scenario.hpp"
#include "drivers/simulation.hpp"
#include "drivers/species_model.hpp"
#include "io/case_file.hpp"
#include "io/species_mixture.hpp"
#include "parallel/comm.hpp"
#include "core/solid_sphere.hpp"
#include "physics/damping_calibration.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <mpi.h>
#include <sstream>
#include <string>
#include <vector>

using namespace wetdem;

namespace {

const char* const k_species_case = WETDEM_SOURCE_DIR "/tests/cli/drum_species_wet.toml";

double degrees(double deg) { return deg * k_pi / 180.0; }

}  // namespace

TEST_CASE("Species pairs mix E*, G*, e and mu by the stated rules; a [[pair]] table replaces them", "[drivers]")
{
    const io::SimulationSpec spec = io::load_case(k_species_case, {});
    REQUIRE(spec.species.size() == 2);
    const auto model = std::get<drivers::ContactModelOf<physics::HertzMindlin>>(drivers::make_contact_model(spec));
    REQUIRE(model.particle.n == 2);
    const physics::Material glass = drivers::to_material(spec.species[0].particle.material);
    const physics::Material steel = drivers::to_material(spec.species[1].particle.material);
    const physics::Material wall = drivers::to_material(spec.wall);
    CHECK(steel.youngs_modulus == 200e6);

    const physics::HertzMindlin::Params& gs = model.particle.of(0, 1);
    CHECK(gs.e_eff == physics::effective_youngs_modulus(glass, steel));
    CHECK(gs.g_eff == physics::effective_shear_modulus(glass, steel));
    CHECK(gs.damping_factor == physics::hertz_damping_factor(0.5 * (0.9 + 0.8)));  // e: the mean
    CHECK(gs.friction == 0.25);                                                   // the [[pair]] table's
    CHECK(gs.rolling_friction == 0.01);                                           // the mean of 0.01 and 0.01
    CHECK(model.particle.of(1, 0).e_eff == gs.e_eff);                             // symmetric
    CHECK(model.particle.of(1, 0).friction == 0.25);
    // like pairs: exactly the one-material values
    CHECK(model.particle.of(0, 0).e_eff == physics::make_params(glass, glass).e_eff);
    CHECK(model.particle.of(1, 1).friction == 0.2);
    CHECK(model.particle.of(1, 1).damping_factor == physics::hertz_damping_factor(0.8));
    // walls: each species against the [wall] material
    REQUIRE(model.wall.size() == 2);
    CHECK(model.wall[1].e_eff == physics::effective_youngs_modulus(steel, wall));
    CHECK(model.wall[1].friction == 0.3);
    CHECK(model.wall[1].damping_factor == physics::hertz_damping_factor(0.5 * (0.8 + spec.wall.restitution)));

    // E*, G* and e given for the pair
    const io::SimulationSpec given = io::load_case(
        k_species_case, {"pair.0.effective_youngs_modulus=1e7", "pair.0.effective_shear_modulus=4e6", "pair.0.restitution=0.5"});
    const auto m2 = std::get<drivers::ContactModelOf<physics::HertzMindlin>>(drivers::make_contact_model(given));
    CHECK(m2.particle.of(1, 0).e_eff == 1e7);
    CHECK(m2.particle.of(0, 1).g_eff == 4e6);
    CHECK(m2.particle.of(0, 1).damping_factor == physics::hertz_damping_factor(0.5));
    CHECK(m2.particle.of(0, 0).e_eff == model.particle.of(0, 0).e_eff);  // other pairs keep the rule
}

TEST_CASE("The linear law's species pairs take k_n from the mean collision time and the pair's mass", "[drivers]")
{
    const io::SimulationSpec spec = io::load_case(
        k_species_case, {"contact.model=linear", "particle.collision_time=1e-4", "species.steel.collision_time=2e-4",
                         "time.dt=1e-6", "pair.0.friction=0.3"});
    const auto model = std::get<drivers::ContactModelOf<physics::LinearSpringDashpot>>(drivers::make_contact_model(spec));
    const double m_glass = solid_sphere_mass(2500.0, io::species_radii(spec)[0].mean_radius());
    const double m_steel = solid_sphere_mass(7800.0, 1e-3);
    const double e = 0.5 * (0.9 + 0.8), t_c = 0.5 * (1e-4 + 2e-4), tau = physics::linear_contact_duration(e) / t_c;
    CHECK_THAT(model.particle.of(0, 1).normal_stiffness,
               Catch::Matchers::WithinRel(m_glass * m_steel / (m_glass + m_steel) * tau * tau, 1e-14));
    const double tau_s = physics::linear_contact_duration(0.8) / 2e-4;
    CHECK(model.particle.of(1, 1).normal_stiffness == 0.5 * m_steel * tau_s * tau_s);
    // a [[pair]] stiffness replaces the collision time
    const io::SimulationSpec stiff = io::load_case(
        k_species_case, {"contact.model=linear", "particle.collision_time=1e-4", "time.dt=1e-6", "pair.0.friction=0.3",
                         "pair.0.stiffness=5e3"});
    const auto m2 = std::get<drivers::ContactModelOf<physics::LinearSpringDashpot>>(drivers::make_contact_model(stiff));
    CHECK(m2.particle.of(0, 1).normal_stiffness == 5e3);
}

TEST_CASE("A [[pair]] E*, G* or k_n too stiff for the time step is refused, naming its key", "[drivers]")
{
    // the pair's contact time: Hertz-Mindlin, the shorter Rayleigh time of the two species'
    // smallest beads (both 1 mm) x sqrt(rule / given); linear, pi sqrt(m*/k_n) of those beads.
    // dt = 2.5 us must stay within 0.2 of it: the largest values allowed follow.
    const io::SimulationSpec spec = io::load_case(k_species_case, {});
    const double dt = spec.time.dt, t_max = dt / io::k_max_dt_fraction;
    const double t_r = std::min(rayleigh_time(1e-3, 2500.0, 63e6, 0.21), rayleigh_time(1e-3, 7800.0, 200e6, 0.3));
    const physics::Material glass = drivers::to_material(spec.species[0].particle.material);
    const physics::Material steel = drivers::to_material(spec.species[1].particle.material);
    const double e_max = physics::effective_youngs_modulus(glass, steel) * (t_r / t_max) * (t_r / t_max);
    const double g_max = physics::effective_shear_modulus(glass, steel) * (t_r / t_max) * (t_r / t_max);
    const double m_glass = solid_sphere_mass(2500.0, 1e-3), m_steel = solid_sphere_mass(7800.0, 1e-3);
    const double k_max = m_glass * m_steel / (m_glass + m_steel) * (k_pi / t_max) * (k_pi / t_max);
    const auto model_with = [](std::vector<std::string> sets, const std::string& key, double value) {
        std::ostringstream line;
        line << std::setprecision(17) << key << "=" << value;
        sets.push_back(line.str());
        return drivers::make_contact_model(io::load_case(k_species_case, sets));
    };
    const std::vector<std::string> linear = {"contact.model=linear", "particle.stiffness=1e4"};
    using Catch::Matchers::Contains;
    CHECK_NOTHROW(model_with({}, "pair.0.effective_youngs_modulus", 0.99 * e_max));
    CHECK_THROWS_WITH(model_with({}, "pair.0.effective_youngs_modulus", 1.01 * e_max),
                      Contains("'pair[0].effective_youngs_modulus'") && Contains("'time.dt' = 2.5e-06 s"));
    CHECK_NOTHROW(model_with({}, "pair.0.effective_shear_modulus", 0.99 * g_max));
    CHECK_THROWS_WITH(model_with({}, "pair.0.effective_shear_modulus", 1.01 * g_max),
                      Contains("'pair[0].effective_shear_modulus'") && Contains("species 'glass' and 'steel'"));
    CHECK_NOTHROW(model_with(linear, "pair.0.stiffness", 0.99 * k_max));
    CHECK_THROWS_WITH(model_with(linear, "pair.0.stiffness", 1.01 * k_max), Contains("'pair[0].stiffness'"));
    // the like pair of the glass given its own rule's E* is held to the glass's own check, which passes
    const physics::HertzMindlin::Params like = physics::make_params(glass, glass);
    CHECK_NOTHROW(model_with({"pair.0.species=[\"glass\", \"glass\"]"}, "pair.0.effective_youngs_modulus", like.e_eff));
}

TEST_CASE("Bridges between species of two contact angles use the mean cosine and the mean angle", "[drivers]")
{
    const io::SimulationSpec spec = io::load_case(k_species_case, {"species.steel.contact_angle=60", "species.steel.bridges=true"});
    const physics::LiquidBridgeParams base = *drivers::make_liquid_model(spec);
    const auto table = drivers::make_species_liquid_model(spec, base);
    const double sigma = spec.liquid.surface_tension;
    CHECK(table.of(0, 0).sigma_cos_theta == sigma * std::cos(degrees(20.0)));
    CHECK(table.of(1, 1).sigma_cos_theta == sigma * std::cos(degrees(60.0)));
    CHECK_THAT(table.of(0, 1).sigma_cos_theta,
               Catch::Matchers::WithinRel(sigma * 0.5 * (std::cos(degrees(20.0)) + std::cos(degrees(60.0))), 1e-15));
    CHECK_THAT(table.of(1, 0).rupture_factor, Catch::Matchers::WithinRel(1.0 + 0.5 * degrees(40.0), 1e-15));
    CHECK(table.of(0, 1).beta == base.beta);
    // a [[pair]] contact angle is the pair's
    const auto given = drivers::make_species_liquid_model(
        io::load_case(k_species_case, {"species.steel.contact_angle=60", "pair.0.contact_angle=30"}), base);
    CHECK(given.of(0, 1).sigma_cos_theta == sigma * std::cos(degrees(30.0)));
}

TEST_CASE("With a viscosity the bridges of every species pair exert the viscous force", "[drivers]")
{
    // like pairs (equal angles) as well as mixed ones: one liquid, one viscosity and cut-off
    for (const char* steel_angle : {"20", "60"}) {
        INFO("steel contact angle " << steel_angle);
        const io::SimulationSpec spec = io::load_case(
            k_species_case, {"species.steel.bridges=true", std::string("species.steel.contact_angle=") + steel_angle,
                             "liquid.viscosity=0.01", "liquid.viscous_min_separation=1e-6"});
        const physics::LiquidBridgeParams base = *drivers::make_liquid_model(spec);
        const physics::BridgeParamsTable table = drivers::make_species_liquid_model(spec, base);
        CHECK(table.viscous);
        for (const physics::LiquidBridgeParams& pair : table.values) {
            CHECK(pair.viscous.viscosity == 0.01);
            CHECK(pair.viscous.min_separation == 1e-6);
        }
    }
    const io::SimulationSpec dry_liquid = io::load_case(k_species_case, {});
    CHECK_FALSE(drivers::make_species_liquid_model(dry_liquid, *drivers::make_liquid_model(dry_liquid)).viscous);
}

TEST_CASE("Species are drawn by number or volume fraction, keyed by (seed, id)", "[drivers]")
{
    for (const char* basis : {"number", "volume"}) {
        const io::SimulationSpec spec =
            io::load_case(k_species_case, {std::string("init.species_fraction_basis=") + basis, "init.fill_fraction=0.2"});
        const auto particles = drivers::make_initial_particles(spec);
        const std::vector<double> shares = io::species_number_shares(spec);
        const std::vector<RadiusDistribution> radii = io::species_radii(spec);
        double expected = 0.4;  // steel's share by number
        if (std::string(basis) == "volume") {
            const double a = 0.6 / radii[0].mean_volume(), b = 0.4 / radii[1].mean_volume();
            expected = b / (a + b);
        }
        CHECK_THAT(shares[1], Catch::Matchers::WithinRel(expected, 1e-14));
        std::size_t steel = 0, not_keyed = 0, wrong_radius = 0;
        double steel_volume = 0.0, all_volume = 0.0;
        for (const io::ParticleRecord& p : particles) {
            steel += p.species == 1;
            not_keyed += p.species != io::keyed_species(shares, spec.init.seed, p.id);
            wrong_radius += p.radius != keyed_radius(radii[p.species], spec.init.seed, p.id);
            all_volume += p.radius * p.radius * p.radius;
            if (p.species == 1) steel_volume += p.radius * p.radius * p.radius;
        }
        const double n = static_cast<double>(particles.size());
        const double sigma = std::sqrt(expected * (1.0 - expected) / n);
        INFO(basis << ": " << steel << " steel of " << n << ", expected share " << expected);
        CHECK(std::abs(steel / n - expected) < 4.0 * sigma);
        CHECK(not_keyed == 0);
        CHECK(wrong_radius == 0);
        if (std::string(basis) == "volume") CHECK(std::abs(steel_volume / all_volume - 0.4) < 0.05);
    }
    // the draw of an id does not depend on how many beads are inserted (any rank count, any count)
    const io::SimulationSpec spec = io::load_case(k_species_case, {});
    const auto fewer = drivers::make_initial_particles(io::load_case(k_species_case, {"init.count=300"}));
    const auto all = drivers::make_initial_particles(spec);
    REQUIRE(fewer.size() == 300);
    std::size_t same = 0;
    for (std::size_t k = 0; k < fewer.size(); ++k) same += fewer[k].species == all[k].species && fewer[k].radius == all[k].radius;
    CHECK(same == fewer.size());
}

TEST_CASE("Without species tables every particle is species 0 and the tables hold one entry", "[drivers]")
{
    const io::SimulationSpec spec = io::load_case(WETDEM_SOURCE_DIR "/tests/cli/drum_poly_wet.toml", {});
    CHECK(spec.species.empty());
    const auto model = std::get<drivers::ContactModelOf<physics::HertzMindlin>>(drivers::make_contact_model(spec));
    CHECK(model.particle.single());
    CHECK(model.wall.size() == 1);
    const auto particles = drivers::make_initial_particles(spec);
    CHECK(std::all_of(particles.begin(), particles.end(), [](const io::ParticleRecord& p) { return p.species == 0; }));
}

TEST_CASE("A two-species wet drum: the dry species holds no liquid, the liquid is conserved, the same bits on any rank count",
          "[drivers][mpi]")
{
    // random initial speeds up to 0.5 m/s: the beads collide (and glass beads bridge) within the
    // few thousand steps
    const io::SimulationSpec spec = io::load_case(k_species_case, {"init.speed=0.5"});
    const long steps = 4000;
    const testing::OneRankComparison cmp = testing::compare_with_one_rank(spec, steps);
    CHECK(cmp.particle == -1);
    CHECK(cmp.contact == -1);
    CHECK(cmp.contacts > 5);

    drivers::Simulation sim(spec, MPI_COMM_WORLD);
    for (long k = 0; k < steps; ++k) sim.advance();
    const auto audit = sim.audit();
    CHECK(!audit.has_value());
    CHECK(std::abs(sim.liquid_drift(drivers::total_liquid(sim))) < 1e-12);
    // the steel beads (species 1, bridges = false): no film, no bridge; the glass beads have bridges
    const ParticleStore& s = sim.particles();
    double dry_film = 0.0;
    for (std::size_t i = 0; i < s.num_owned(); ++i)
        if (s.species[i] == 1) dry_film += s.film[i];
    std::int64_t dry_bridges = 0, wet_bridges = 0, mixed_contacts = 0;
    const NeighborList& list = sim.neighbor_list();
    for (std::size_t p = 0; p < list.num_pairs(); ++p) {
        const ContactHistory& h = sim.contact_store().histories()[p];
        const bool has_dry = s.species[list.first[p]] == 1 || s.species[list.second[p]] == 1;
        if (s.is_ghost(list.first[p])) continue;
        dry_bridges += has_dry && h.wet;
        wet_bridges += !has_dry && h.wet;
        mixed_contacts += has_dry && h.touching;
    }
    std::vector<double> sums{dry_film, static_cast<double>(dry_bridges), static_cast<double>(wet_bridges),
                             static_cast<double>(mixed_contacts)};
    parallel::allreduce(sums, parallel::Op::Sum, MPI_COMM_WORLD);
    CHECK(sums[0] == 0.0);
    CHECK(sums[1] == 0.0);
    INFO("glass-glass bridges " << sums[2] << ", touching pairs with a steel bead " << sums[3]);
    CHECK(sums[2] > 50.0);
    CHECK(sums[3] >= 1.0);  // steel beads do touch: they just form no bridge
}
