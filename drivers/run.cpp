// The wetdem application (drivers/run.hpp): the run is planned, stepped and finished here; the
// pieces live in run_setup (before the first step), run_outputs (while it goes on) and run_finish.
#include "drivers/run.hpp"

#include "core/build_info.hpp"
#include "drivers/observer.hpp"
#include "drivers/run_finish.hpp"
#include "drivers/run_outputs.hpp"
#include "drivers/run_setup.hpp"
#include "drivers/simulation.hpp"
#include "drivers/stop_signals.hpp"
#include "drivers/wall_clock.hpp"
#include "io/command_line.hpp"
#include "io/errors.hpp"
#include "parallel/comm.hpp"

#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

namespace wetdem::drivers {

namespace {

int simulate(const io::CommandLine& cl, MPI_Comm comm)
{
    RunPlan plan = plan_run(cl, comm);
    const std::unique_ptr<Simulation> sim_holder = start_simulation(plan, comm);
    Simulation& sim = *sim_holder;
    Observer observer(sim);
    const std::vector<double> resumed_angles = resume_observables(plan, observer, comm);
    RunOutputs outputs(plan, cl.out_dir, sim, observer, resumed_angles);
    if (!plan.restarting) outputs.write_start();  // a restart's were written by the run it resumes
    if (parallel::rank(comm) == 0) {
        const std::string source = plan.restarting ? "resuming " + cl.restart : cl.case_path;
        std::printf("%s: %s\n", build_description().c_str(), source.c_str());
    }

    StopSignals stop_signals;
    sim.watch_stop_flag(StopSignals::flag());
    LoopResult loop;
    loop.start_step = sim.step();
    const double start = wall_clock();
    outputs.start_loop(start);
    while (sim.step() < plan.end_step) {
        sim.advance();
        if (sim.step() % plan.audit_every == 0 || sim.step() == plan.end_step) {
            if (const auto failure = sim.audit()) throw io::CaseError(*failure);
        }
        sim.timer().restart();
        outputs.write_step_outputs();
        sim.timer().mark(Phase::Output);
        // a signal is seen at the same step on every rank (in the rebuild test's collective)
        if (sim.stop_signal() != 0 && sim.step() < plan.end_step) {
            loop.stop_signal = sim.stop_signal();
            break;
        }
    }
    loop.wall_seconds = wall_clock() - start;
    sim.watch_stop_flag(nullptr);

    outputs.write_checkpoint();  // at the end, or where a signal stopped the run
    if (loop.stop_signal != 0) return report_stop(sim, outputs, loop.stop_signal);
    finish_run(cl.out_dir, cl.profile, plan, sim, observer, outputs, loop);
    return 0;
}

}  // namespace

int run_wetdem(int argc, char** argv, MPI_Comm comm)
{
    const int rank = parallel::rank(comm);
    int exit_code = 0;
    const auto cl = io::parse_command_line(argc, argv, rank, exit_code);
    if (!cl) return exit_code;
    try {
        return simulate(*cl, comm);
    } catch (const io::CaseError& e) {  // thrown identically on every rank
        if (rank == 0) std::fprintf(stderr, "wetdem: error: %s\n", e.what());
        return 1;
    } catch (const io::OutputError& e) {  // broadcast to every rank by the writers
        if (rank == 0) std::fprintf(stderr, "wetdem: error: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {  // may be one rank only: stop them all
        std::fprintf(stderr, "wetdem: error on rank %d: %s\n", rank, e.what());
        MPI_Abort(comm, 2);
        return 2;
    }
}

}  // namespace wetdem::drivers
