#pragma once
// Before a run starts: the case of a new run or of a restart (its checkpoint, the --set lines and
// commits carried across restarts, the --end-time), every check that refuses it, the output
// directory, and the simulation (and observer state) made from it.
#include "drivers/observer.hpp"
#include "drivers/simulation.hpp"
#include "io/case_spec.hpp"
#include "io/checkpoint.hpp"
#include "io/command_line.hpp"

#include <mpi.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wetdem::drivers {

/// The run as the command line and the checkpoint (if any) define it.
struct RunPlan {
    io::SimulationSpec spec;
    bool restarting = false;
    std::string restart_path;                       ///< the checkpoint given to --restart
    std::optional<io::CheckpointState> checkpoint;  ///< a restart's, until the run has taken its state
    std::vector<std::string> overrides;    ///< every --set of the run, restarts included (kept in checkpoints)
    std::vector<std::string> run_commits;  ///< every binary that advanced the run, oldest first
    std::int64_t end_step = 0;             ///< the run ends after this step
    std::int64_t audit_every = 1;          ///< steps between audits (and the last step)
};

/// Reads the case (or the checkpoint), applies --set and --end-time, refuses what cannot run and
/// prepares the output directory. Collective. \throws io::CaseError, io::OutputError on every rank.
[[nodiscard]] RunPlan plan_run(const io::CommandLine& cl, MPI_Comm comm);

/// The simulation of a new run, or of a restart resumed from plan.checkpoint. Collective.
[[nodiscard]] std::unique_ptr<Simulation> start_simulation(const RunPlan& plan, MPI_Comm comm);

/// At a restart, gives the observer the maps sampled before the checkpoint and returns the
/// (time, angle of repose) pairs of the series rows before it, flattened, on every rank; then
/// drops the checkpoint, whose particles now live in the simulation. A new run: {}. Collective.
/// \throws io::CaseError when the checkpoint's maps have other bins.
[[nodiscard]] std::vector<double> resume_observables(RunPlan& plan, Observer& observer, MPI_Comm comm);

}  // namespace wetdem::drivers
