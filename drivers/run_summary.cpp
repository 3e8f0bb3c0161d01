#include "drivers/run_summary.hpp"

#include "core/build_info.hpp"
#include "drivers/measures.hpp"
#include "io/case_file.hpp"
#include "io/size_distribution.hpp"
#include "io/species_mixture.hpp"
#include "parallel/comm.hpp"
#include "physics/dimensionless.hpp"
#include "physics/liquid_bridge.hpp"

#include <cmath>
#include <string>
#include <utility>

namespace wetdem::drivers {

namespace {

/// With [[species]] tables, species_<k>_* for each species k: its name, its particles over all
/// ranks (`counts`), its mean radius, its material (the linear law's stiffness and collision time
/// with that law), its contact angle, initial film fraction and whether it takes part in bridges.
void add_species(const io::SimulationSpec& spec, const std::vector<std::int64_t>& counts,
                 std::vector<io::SummaryEntry>& entries)
{
    const std::vector<RadiusDistribution> radii = io::species_radii(spec);
    for (std::size_t k = 0; k < spec.species.size(); ++k) {
        const io::SpeciesSpec& sp = spec.species[k];
        const io::MaterialSpec& m = sp.particle.material;
        const std::string key = "species_" + std::to_string(k) + "_";
        const auto add = [&](const char* leaf, io::JsonScalar value) { entries.push_back({key + leaf, std::move(value)}); };
        add("name", sp.name);
        add("particles", counts[k]);
        add("mean_radius", radii[k].mean_radius());
        add("density", sp.particle.density);
        add("youngs_modulus", m.youngs_modulus);
        add("poisson_ratio", m.poisson_ratio);
        add("restitution", m.restitution);
        add("friction", m.friction);
        add("rolling_friction", m.rolling_friction);
        if (spec.contact_model == io::ContactModel::LinearSpringDashpot) {
            add("stiffness", m.stiffness);
            add("collision_time", m.collision_time);
        }
        add("contact_angle_deg", sp.contact_angle_deg);
        add("initial_film_fraction", sp.initial_film_fraction);
        add("bridges", sp.bridges);
    }
}

}  // namespace

std::vector<io::SummaryEntry> run_summary(const Simulation& sim, const Observer& observer, const RunFigures& f)
{
    const io::SimulationSpec& spec = sim.spec();
    const MPI_Comm comm = sim.comm();
    const double halo_bytes = parallel::allreduce(static_cast<double>(sim.halo_bytes_per_step()), parallel::Op::Sum, comm);
    const physics::LiquidTally liquid = total_liquid(sim);
    const RunCounts moved = sim.total_migrations();
    const parallel::ParticleCensus census_now = sim.current_census();
    const double audit_seconds = parallel::allreduce(sim.timer().seconds(Phase::Audit), parallel::Op::Max, comm);
    const double g = spec.gravity.norm();
    const double omega = 2.0 * k_pi * spec.drum.rpm / 60.0;
    const double sigma_cos_theta = spec.liquid.surface_tension * std::cos(spec.liquid.contact_angle_deg * k_pi / 180.0);
    const double r = io::reference_radius(spec);  // the number-mean radius (io/size_distribution.hpp)
    const bool wet = sim.wet();
    const bool drum = spec.scenario == io::Scenario::Drum;
    std::string commits;
    for (const std::string& c : f.run_commits) commits += (commits.empty() ? "" : " ") + c;
    std::vector<io::SummaryEntry> entries = {
        // provenance (core/build_info.hpp): the binary that wrote this file, and every binary that
        // advanced the run (restarts included)
        {"wetdem_version", build_info().version},
        {"git_commit", build_info().git_commit},
        {"git_tree_modified", build_info().tree_modified},
        {"run_commits", commits},
        {"scenario", drum ? "drum" : "box"},
        {"contact_model", spec.contact_model == io::ContactModel::HertzMindlin ? "hertz_mindlin" : "linear"},
        {"rolling_model", io::rolling_model_name(spec.particle.material.rolling_model)},
        {"wall_rolling_model", io::rolling_model_name(spec.wall.rolling_model)},
        {"ranks", parallel::size(comm)},
        {"particles", static_cast<std::int64_t>(f.total_particles)},
        {"steps", sim.step()},
        {"dt", spec.time.dt},
        {"simulated_time", sim.time()},
        {"wall_seconds", f.wall_seconds},
        {"particle_steps_per_second", f.particle_steps_per_second},
        {"kinetic_energy", total_kinetic_energy(sim)},
        {"contacts", total_contacts(sim)},
        {"rebuilds", sim.rebuilds()},
        {"rebalances", sim.rebalances()},
        // particles that changed owner rank (restarts included), and by re-balancing
        {"migrations", moved.migrations},
        {"rebalance_migrations", moved.rebalance_migrations},
        // evidence that no particle was lost or duplicated: audits passed (restarts included),
        // count and id checksum (parallel/audit.hpp) at the run's start and now
        {"audits_passed", sim.audits_passed()},
        {"particles_initial", sim.initial_census().count},
        {"particles_final", census_now.count},
        {"id_checksum_initial", sim.initial_census().id_checksum},
        {"id_checksum_final", census_now.id_checksum},
        // the audits' cost (wall seconds, the maximum over ranks; benchmarks/run reports its share)
        {"audit_interval", spec.parallel.audit_interval},
        {"audit_seconds", audit_seconds},
        {"imbalance", f.imbalance},
        {"halo_bytes_per_step", halo_bytes},
        {"wall_angle_deg", sim.wall_angle() * 180.0 / k_pi},
        // the case
        {"rpm", drum ? spec.drum.rpm : 0.0},
        {"drum_radius", drum ? spec.drum.radius : 0.0},
        {"drum_width", drum ? spec.drum.width : 0.0},
        {"drum_periodic_axis", drum && spec.drum.periodic_axis},
        {"particle_radius", r},
        {"froude", drum && g > 0.0 ? physics::froude_number(omega, spec.drum.radius, g) : 0.0},
        {"bond", wet && g > 0.0 ? physics::bond_number(sigma_cos_theta, r, spec.particle.density, g) : 0.0},
        {"capillary_force_N", wet ? physics::capillary_force_scale(sigma_cos_theta, r) : 0.0},
        {"surface_tension", spec.liquid.surface_tension},
        {"contact_angle_deg", spec.liquid.contact_angle_deg},
        {"beta", spec.liquid.beta},
        {"distribution_coefficient", spec.liquid.distribution_coefficient},
        // the viscous bridge force (physics/viscous_bridge.hpp): eta, Pa s (0 = none), and the cut-off s_min, m
        {"liquid_viscosity", spec.liquid.viscosity},
        {"viscous_min_separation", spec.liquid.viscous_min_separation},
        // V_max of a pair of beads of the reference radius
        {"bridge_max_volume", wet ? physics::bridge_max_volume(*sim.liquid_params(), physics::bridge_radius(r, r)) : 0.0},
        // liquid
        {"liquid", wet},
        {"liquid_initial", sim.initial_liquid()},
        {"liquid_final", liquid.total()},
        {"liquid_relative_drift", sim.liquid_drift(liquid)},
        {"film_volume", liquid.film},
        {"bridge_volume", liquid.bridges},
        {"bridges", liquid.bridge_count},
        {"mean_bridge_volume", liquid.bridge_count > 0 ? liquid.bridges / static_cast<double>(liquid.bridge_count) : 0.0},
        {"mean_bridge_force_N", mean_bridge_force(sim)},
        {"wall_bridges", liquid.wall_bridge_count},
        {"wall_bridge_volume", liquid.wall_bridges},
        // observables
        {"angle_of_repose_deg", f.angle.mean},
        {"angle_of_repose_std_deg", f.angle.std},
        {"angle_window_start", observer.angle_window_start()},
        {"angle_samples", f.angle.samples},
        {"map_window_start", observer.map_window_start()},
        {"map_samples", observer.maps() ? observer.maps()->samples() : std::int64_t{0}},
        {"species", static_cast<std::int64_t>(io::species_count(spec))},
    };
    add_species(spec, species_particle_counts(sim), entries);
    return entries;
}

}  // namespace wetdem::drivers
