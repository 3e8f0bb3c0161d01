#include "drivers/observer.hpp"

#include "io/species_mixture.hpp"

#include "drivers/measures.hpp"
#include "drivers/step_count.hpp"

#include "io/maps_file.hpp"
#include "io/size_distribution.hpp"
#include "io/species_mixture.hpp"
#include "parallel/comm.hpp"
#include "parallel/nearby_copies.hpp"
#include "physics/granular_temperature.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wetdem::drivers {

namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

}  // namespace

Observer::Observer(const Simulation& sim)
{
    const io::SimulationSpec& spec = sim.spec();
    const io::ObservablesSpec& o = spec.observables;
    const double end = spec.time.end_time;
    angle_start_ = end * (1.0 - o.angle_window);
    map_start_ = std::max(0.0, end - o.map_window);
    const double interval = o.map_interval > 0.0 ? o.map_interval : spec.time.output_interval;
    map_every_ = std::max<std::int64_t>(1, steps_of(interval, spec.time.dt));
    if (spec.scenario != io::Scenario::Drum) return;
    const double bin = physics::angle_bin_size(o.bin_size, io::reference_radius(spec));  // 0: one mean diameter
    section_ = physics::CrossSection::for_drum(spec.drum.radius, spec.drum.width, bin);
    maps_.emplace(*section_, io::species_count(spec));
}

double Observer::angle_of_repose(const Simulation& sim) const
{
    if (!section_) return k_nan;
    std::vector<std::int64_t> volume = physics::bin_solid_volume(sim.particles(), *section_);
    parallel::allreduce(volume, parallel::Op::Sum, sim.comm());
    return physics::angle_of_repose_deg(volume, *section_);
}

ParticleFlow Observer::particle_flow(const Simulation& sim) const
{
    const ParticleStore& s = sim.particles();
    const std::size_t n = s.num_owned();
    const Vec3 omega = sim.drum_angular_velocity(sim.time());
    ParticleFlow flow;
    flow.phi.resize(n);
    std::vector<physics::FlowPoint> points(n);
    std::vector<Vec3> positions(n);
    std::vector<double> reach(n);
    double max_reach = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        flow.phi[i] = physics::flow_velocity(s.v[i], s.x[i], omega);
        points[i].gid = s.gid[i];
        for (int c = 0; c < 3; ++c) {
            points[i].x[c] = s.x[i][c];
            points[i].phi[c] = flow.phi[i][c];
        }
        positions[i] = s.x[i];
        reach[i] = sim.spec().observables.temperature_radius * s.radius[i];
        max_reach = std::max(max_reach, reach[i]);
    }
    max_reach = parallel::allreduce(max_reach, parallel::Op::Max, sim.comm());
    const std::vector<physics::FlowPoint> copies =
        parallel::exchange_nearby(points, positions, max_reach, sim.grid(), sim.cell_owner(), sim.comm());
    points.insert(points.end(), copies.begin(), copies.end());
    flow.temperature = physics::granular_temperature(points, n, reach, sim.grid());
    flow.liquid = liquid_per_particle(sim);
    return flow;
}

io::SnapshotDerived Observer::snapshot_derived(const ParticleFlow& flow)
{
    io::SnapshotDerived d;
    d.liquid = flow.liquid.liquid;
    d.flow_velocity = flow.phi;
    d.granular_temperature = flow.temperature;
    d.bridges.assign(flow.liquid.bridges.begin(), flow.liquid.bridges.end());
    return d;
}

bool Observer::map_sample_due(const Simulation& sim) const
{
    return maps_.has_value() && sim.step() % map_every_ == 0 && sim.time() >= map_start_ - 0.5 * sim.dt();
}

void Observer::sample_maps(const Simulation& sim, const ParticleFlow& flow)
{
    const ParticleStore& s = sim.particles();
    for (std::size_t i = 0; i < s.num_owned(); ++i) {
        physics::MapParticle p;
        p.x = s.x[i];
        p.volume = sphere_volume(s.radius[i]);
        p.phi = flow.phi[i];
        p.temperature = flow.temperature[i];
        p.liquid = flow.liquid.liquid[i];
        p.bridges = flow.liquid.bridges[i];
        p.species = s.species[i];
        maps_->add(p);
    }
    maps_->end_sample();
}

physics::CrossSectionMaps Observer::averaged_maps(MPI_Comm comm) const
{
    std::vector<std::int64_t> sums = maps_->sums();
    parallel::allreduce(sums, parallel::Op::Sum, comm);
    return physics::average_maps(sums, maps_->samples(), *section_, maps_->species());
}

void Observer::write_maps(const Simulation& sim, const std::string& path) const
{
    if (!maps_) return;
    const physics::CrossSectionMaps m = averaged_maps(sim.comm());
    const physics::CrossSection& c = *section_;
    io::MapsFile file;
    file.nx = c.nx;
    file.nz = c.nz;
    for (int ix = 0; ix < c.nx; ++ix) file.x.push_back(c.x_lo + (ix + 0.5) * c.bin);
    for (int iz = 0; iz < c.nz; ++iz) file.z.push_back(c.z_lo + (iz + 0.5) * c.bin);
    file.fields = {
        {"solid_fraction", "", m.solid_fraction},
        {"particle_count", "", m.particle_count},
        {"flow_speed", "m/s", m.flow_speed},
        {"flow_velocity_x", "m/s", m.flow_velocity_x},
        {"flow_velocity_z", "m/s", m.flow_velocity_z},
        {"granular_temperature", "m^2/s^2", m.granular_temperature},
        {"strain_rate", "1/s", m.strain_rate},
        {"liquid_per_particle", "m^3", m.liquid_per_particle},
        {"liquid_per_volume", "m^3/m^3", m.liquid_per_volume},
        {"bridges_per_particle", "", m.bridges_per_particle},
    };
    for (std::size_t k = 0; k < m.species_solid_fraction.size(); ++k) {
        file.fields.push_back({"solid_fraction_species_" + std::to_string(k), "", m.species_solid_fraction[k]});
        file.species_names.push_back(sim.spec().species[k].name);
    }
    const physics::SurfacePoints surface = physics::free_surface_points(m.solid_fraction, c);
    const physics::SurfaceFit fit = physics::fit_surface_points(surface);
    file.surface_x = surface.x;
    file.surface_z = surface.z;
    file.angle_of_repose_deg = fit.valid ? fit.angle_deg : k_nan;
    file.window_start = map_start_;
    file.window_end = sim.time();
    file.samples = m.samples;
    file.bin = c.bin;
    file.drum_radius = sim.spec().drum.radius;
    io::write_maps_file(sim.comm(), path, file);
}

WindowStats window_stats(const std::vector<double>& times, const std::vector<double>& values, double start)
{
    WindowStats w;
    double sum = 0.0;
    for (std::size_t k = 0; k < values.size(); ++k)
        if (times[k] >= start && std::isfinite(values[k])) {
            sum += values[k];
            ++w.samples;
        }
    if (w.samples == 0) {
        w.mean = w.std = k_nan;
        return w;
    }
    w.mean = sum / static_cast<double>(w.samples);
    double squares = 0.0;
    for (std::size_t k = 0; k < values.size(); ++k)
        if (times[k] >= start && std::isfinite(values[k])) squares += (values[k] - w.mean) * (values[k] - w.mean);
    w.std = std::sqrt(squares / static_cast<double>(w.samples));
    return w;
}

}  // namespace wetdem::drivers
