#pragma once
// The observables of the reference paper, measured from a running Simulation (issue #5):
//  - the dynamic angle of repose of the drum's bed at every series row (physics/angle_of_repose),
//    and its mean and standard deviation over the last observables.angle_window of the run;
//  - per particle: flow velocity phi = v - Omega x x, flow speed, granular temperature over the
//    particles within observables.temperature_radius radii (physics/granular_temperature; the
//    neighbours on other ranks come through parallel/nearby_copies), liquid and bridges;
//  - cross-section maps (physics/cross_section_maps) sampled every observables.map_interval over
//    the last observables.map_window seconds of the run, written to maps.h5 (io/maps_file).
// Everything is the same bit for bit on any number of ranks. The angle and the maps need the
// drum's cross-section: in a box run the angle is NaN and there are no maps.
#include "drivers/simulation.hpp"
#include "physics/cross_section_maps.hpp"

#include <optional>
#include <string>
#include <vector>

namespace wetdem::drivers {

/// Per-particle observables of the owned particles, in store order.
struct ParticleFlow {
    std::vector<Vec3> phi;             ///< flow velocity, m/s
    std::vector<double> temperature;   ///< granular temperature, m^2/s^2
    physics::ParticleLiquid liquid;    ///< liquid (m^3) and bridges
};

/// Mean and standard deviation of a series over a window.
struct WindowStats {
    double mean = 0.0, std = 0.0;
    std::int64_t samples = 0;
};

class Observer {
public:
    /// \pre collective over sim.comm() in its methods marked so
    explicit Observer(const Simulation& sim);

    /// Angle of repose of the bed now, degrees (NaN: a box, or no surface found). Collective.
    [[nodiscard]] double angle_of_repose(const Simulation& sim) const;

    /// Per-particle observables now. Collective.
    [[nodiscard]] ParticleFlow particle_flow(const Simulation& sim) const;

    /// The snapshot's per-particle values that are not store fields, from `flow` (store order).
    [[nodiscard]] static io::SnapshotDerived snapshot_derived(const ParticleFlow& flow);

    /// Whether the maps take a sample at this step (the same answer on every rank).
    [[nodiscard]] bool map_sample_due(const Simulation& sim) const;
    /// Adds the particles to the maps as one sample.
    void sample_maps(const Simulation& sim, const ParticleFlow& flow);
    /// Writes maps.h5 at `path` from the samples so far (rank 0 writes); nothing without maps
    /// (a box). Collective.
    void write_maps(const Simulation& sim, const std::string& path) const;
    /// The maps' sums (nullptr: no maps).
    [[nodiscard]] const physics::MapAccumulator* maps() const noexcept { return maps_ ? &*maps_ : nullptr; }
    [[nodiscard]] physics::MapAccumulator* maps() noexcept { return maps_ ? &*maps_ : nullptr; }
    /// The window-averaged maps from the samples so far. Collective.
    [[nodiscard]] physics::CrossSectionMaps averaged_maps(MPI_Comm comm) const;

    /// Start of the angle's averaging window and of the map window, s.
    [[nodiscard]] double angle_window_start() const noexcept { return angle_start_; }
    [[nodiscard]] double map_window_start() const noexcept { return map_start_; }

private:
    std::optional<physics::CrossSection> section_;
    std::optional<physics::MapAccumulator> maps_;
    double angle_start_ = 0.0, map_start_ = 0.0;
    std::int64_t map_every_ = 1;
};

/// Mean and (population) standard deviation of the finite values[k] with times[k] >= start.
[[nodiscard]] WindowStats window_stats(const std::vector<double>& times, const std::vector<double>& values, double start);

}  // namespace wetdem::drivers
