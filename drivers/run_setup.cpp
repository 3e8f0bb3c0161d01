// The case, checks and simulation of a run before its first step (drivers/run_setup.hpp).
#include "drivers/run_setup.hpp"

#include "core/build_info.hpp"
#include "drivers/step_count.hpp"
#include "io/case_file.hpp"
#include "io/errors.hpp"
#include "io/output_dir.hpp"
#include "parallel/comm.hpp"

#include <algorithm>
#include <cstdio>

namespace wetdem::drivers {

namespace {

/// x with `digits` significant digits: 9 for messages, 17 to read back as the same double.
std::string number_text(double x, int digits = 9)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    return text;
}

/// The case, --set lines and commits of a restart, from its checkpoint.
void plan_restart(const io::CommandLine& cl, MPI_Comm comm, RunPlan& plan)
{
    if (!cl.case_path.empty())
        throw io::CaseError("--restart takes the case from the checkpoint: give no case file '" + cl.case_path +
                            "' (change keys with --set key=value)");
    io::prepare_output_dir(cl.out_dir);  // before reading anything: an unusable directory stops at once
    plan.checkpoint = io::read_checkpoint(cl.restart, comm);
    const io::CheckpointState& checkpoint = *plan.checkpoint;
    plan.spec = io::case_from_checkpoint(checkpoint, cl.restart, cl.overrides);
    plan.overrides = checkpoint.overrides;
    plan.overrides.insert(plan.overrides.end(), cl.overrides.begin(), cl.overrides.end());
    plan.run_commits = checkpoint.run_commits;
    if (plan.spec.time.dt != checkpoint.dt)
        throw io::CaseError("--restart " + cl.restart + ": time.dt cannot change at a restart (the checkpoint's is " +
                            number_text(checkpoint.dt) + " s)");
}

/// The end of the run: --end-time, then the checks that it can be counted and lies ahead.
void plan_end(const io::CommandLine& cl, RunPlan& plan)
{
    io::TimeSpec& time = plan.spec.time;
    if (cl.end_time) {
        if (!(*cl.end_time >= 0.0)) throw io::CaseError("--end-time must be >= 0");
        time.end_time = *cl.end_time;
        // kept with the --set lines of the checkpoints: a plain --restart heads for the same end
        plan.overrides.push_back("time.end_time=" + number_text(*cl.end_time, 17));
    }
    plan.end_step = steps_of(time.end_time, time.dt);
    if (plan.end_step >= k_max_steps)
        throw io::CaseError("the end time " + number_text(time.end_time) + " s is " +
                            number_text(time.end_time / time.dt, 3) + " time steps of " + number_text(time.dt) +
                            " s, more than a run can count (" + number_text(static_cast<double>(k_max_steps), 3) + ")");
    if (plan.checkpoint && plan.end_step < plan.checkpoint->step)
        throw io::CaseError("--restart " + cl.restart + ": the end time " + number_text(time.end_time) +
                            " s lies before the checkpoint's time " + number_text(plan.checkpoint->time) +
                            " s (give a later --end-time)");
}

}  // namespace

RunPlan plan_run(const io::CommandLine& cl, MPI_Comm comm)
{
    RunPlan plan;
    plan.restarting = !cl.restart.empty();
    plan.restart_path = cl.restart;
    plan.overrides = cl.overrides;
    if (plan.restarting) plan_restart(cl, comm, plan);
    else plan.spec = io::load_case(cl.case_path, cl.overrides);
    if (plan.run_commits.empty() || plan.run_commits.back() != build_commit_label())
        plan.run_commits.push_back(build_commit_label());
    plan_end(cl, plan);
    if (!plan.restarting) io::prepare_output_dir(cl.out_dir);
    plan.audit_every = std::max<std::int64_t>(1, plan.spec.parallel.audit_interval);
    return plan;
}

std::unique_ptr<Simulation> start_simulation(const RunPlan& plan, MPI_Comm comm)
{
    if (plan.checkpoint) return std::make_unique<Simulation>(plan.spec, *plan.checkpoint, comm);
    return std::make_unique<Simulation>(plan.spec, comm);
}

std::vector<double> resume_observables(RunPlan& plan, Observer& observer, MPI_Comm comm)
{
    if (!plan.checkpoint) return {};
    io::CheckpointState& checkpoint = *plan.checkpoint;
    if (physics::MapAccumulator* maps = observer.maps(); maps && !checkpoint.map_sums.empty()) {
        if (checkpoint.map_sums.size() != maps->sums().size())
            throw io::CaseError("--restart " + plan.restart_path + ": the checkpoint's maps have other bins "
                                "(observables.bin_size cannot change at a restart)");
        maps->restore(std::move(checkpoint.map_sums), checkpoint.map_samples);
    }
    parallel::broadcast(checkpoint.angle_series, 0, comm);  // read on rank 0; every rank keeps all rows
    std::vector<double> angle_rows = std::move(checkpoint.angle_series);
    plan.checkpoint.reset();
    return angle_rows;
}

}  // namespace wetdem::drivers
