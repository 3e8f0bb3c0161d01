#pragma once
// The entries of summary.json at the end of a run (drivers/run_finish.cpp writes the file).
#include "drivers/observer.hpp"
#include "drivers/simulation.hpp"
#include "io/summary_json.hpp"

#include <vector>

namespace wetdem::drivers {

/// What the run loop measured, for the summary.
struct RunFigures {
    double total_particles = 0.0;
    double wall_seconds = 0.0;
    double particle_steps_per_second = 0.0;
    double imbalance = 1.0;
    WindowStats angle;  ///< angle of repose over its window
    std::vector<std::string> run_commits;  ///< commits of the binaries that made the run, oldest first
};

/// The summary entries: run, performance, liquid, the case's dimensionless groups and the
/// observables. Collective (global sums).
[[nodiscard]] std::vector<io::SummaryEntry> run_summary(const Simulation& sim, const Observer& observer,
                                                        const RunFigures& figures);

}  // namespace wetdem::drivers
