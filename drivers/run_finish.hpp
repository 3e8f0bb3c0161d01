#pragma once
// The end of a run: final.csv, maps.h5, summary.json, the closing line and the --profile
// breakdown of a run that reached its end; the message of one stopped by a signal.
#include "drivers/observer.hpp"
#include "drivers/run_outputs.hpp"
#include "drivers/run_setup.hpp"
#include "drivers/simulation.hpp"

#include <cstdint>
#include <string>

namespace wetdem::drivers {

/// How the run loop went.
struct LoopResult {
    std::int64_t start_step = 0;  ///< the step it started from (a restart's checkpoint step)
    double wall_seconds = 0.0;    ///< its wall-clock time
    int stop_signal = 0;          ///< the signal that stopped it (0: it reached the end)
};

/// Writes final.csv, maps.h5 (drum) and summary.json in `out_dir` and prints the closing line,
/// and with `profile` the time per phase and the output cost (rank 0 prints). Collective.
void finish_run(const std::string& out_dir, bool profile, const RunPlan& plan, const Simulation& sim,
                const Observer& observer, const RunOutputs& outputs, const LoopResult& loop);

/// Tells on stderr (rank 0) where a signal stopped the run and how to resume it from its last
/// checkpoint; returns the exit code, 128 + the signal.
[[nodiscard]] int report_stop(const Simulation& sim, const RunOutputs& outputs, int stop_signal);

}  // namespace wetdem::drivers
