#include "drivers/run.hpp"

#include "core/build_info.hpp"
#include "drivers/observer.hpp"
#include "drivers/run_summary.hpp"
#include "drivers/simulation.hpp"
#include "drivers/step_count.hpp"
#include "io/case_file.hpp"
#include "io/checkpoint.hpp"
#include "io/command_line.hpp"
#include "io/errors.hpp"
#include "io/final_csv.hpp"
#include "io/hdf5_series.hpp"
#include "io/output_dir.hpp"
#include "io/progress.hpp"
#include "io/series.hpp"
#include "io/snapshot.hpp"
#include "io/summary_json.hpp"
#include "parallel/comm.hpp"
#include "parallel/partition.hpp"

#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <optional>

namespace wetdem::drivers {

namespace {

constexpr int k_histogram_bins = 40;  ///< bins of V_b / V_max in bridge_volume_histogram.csv

double wall_clock()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Time per phase, the maximum over ranks, printed by rank 0.
void print_profile(const Simulation& sim, double wall_seconds)
{
    std::vector<double> seconds;
    for (int p = 0; p < static_cast<int>(Phase::Count); ++p) seconds.push_back(sim.timer().seconds(static_cast<Phase>(p)));
    parallel::allreduce(seconds, parallel::Op::Max, sim.comm());
    if (parallel::rank(sim.comm()) != 0) return;
    std::printf("profile (wall seconds, max over ranks; run %.3f s):\n", wall_seconds);
    for (int p = 0; p < static_cast<int>(Phase::Count); ++p)
        std::printf("  %-42s %10.3f  %5.1f %%\n", k_phase_names[p], seconds[p], 100.0 * seconds[p] / wall_seconds);
}

/// Time and bytes spent on snapshots and checkpoints (for --profile).
struct OutputCost {
    int snapshots = 0, checkpoints = 0;
    double snapshot_seconds = 0.0, checkpoint_seconds = 0.0;
    std::uintmax_t snapshot_bytes = 0, checkpoint_bytes = 0;  // of the last one
};

/// x with `digits` significant digits: 9 for messages, 17 to read back as the same double.
std::string number_text(double x, int digits = 9)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    return text;
}

std::uintmax_t file_size(const std::string& path)
{
    std::error_code ec;
    const std::uintmax_t n = std::filesystem::file_size(path, ec);
    return ec ? 0 : n;
}

// ---- stop on SIGTERM / SIGINT / SIGUSR1: the handler only records the signal ----
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void record_stop_signal(int signo) { g_stop_signal = signo; }

constexpr int k_stop_signals[] = {SIGTERM, SIGINT, SIGUSR1};

/// Installs the handler for the life of a run and puts the previous ones back afterwards. A
/// second signal of the same kind takes its default action (SA_RESETHAND), so an impatient
/// Ctrl-C still ends the program.
class StopSignals {
public:
    StopSignals()
    {
        g_stop_signal = 0;
        struct sigaction action {};
        action.sa_handler = record_stop_signal;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESETHAND;
        for (std::size_t k = 0; k < std::size(k_stop_signals); ++k) sigaction(k_stop_signals[k], &action, &old_[k]);
    }
    ~StopSignals()
    {
        for (std::size_t k = 0; k < std::size(k_stop_signals); ++k) sigaction(k_stop_signals[k], &old_[k], nullptr);
    }
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

private:
    struct sigaction old_[std::size(k_stop_signals)] {};
};

const char* signal_name(int signo)
{
    switch (signo) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGUSR1: return "SIGUSR1";
    default: return "a signal";
    }
}

int simulate(const io::CommandLine& cl, MPI_Comm comm)
{
    const int rank = parallel::rank(comm);
    const bool restarting = !cl.restart.empty();
    io::SimulationSpec spec;
    std::optional<io::CheckpointState> checkpoint;
    std::vector<std::string> overrides = cl.overrides;  // every --set of the run, restarts included
    std::vector<std::string> run_commits;               // every binary that advanced the run
    if (restarting) {
        if (!cl.case_path.empty())
            throw io::CaseError("--restart takes the case from the checkpoint: give no case file '" + cl.case_path +
                                "' (change keys with --set key=value)");
        io::prepare_output_dir(cl.out_dir);  // before reading anything: an unusable directory stops at once
        checkpoint = io::read_checkpoint(cl.restart, comm);
        spec = io::case_from_checkpoint(*checkpoint, cl.restart, cl.overrides);
        overrides = checkpoint->overrides;
        overrides.insert(overrides.end(), cl.overrides.begin(), cl.overrides.end());
        run_commits = checkpoint->run_commits;
        if (spec.time.dt != checkpoint->dt)
            throw io::CaseError("--restart " + cl.restart + ": time.dt cannot change at a restart (the checkpoint's is " +
                                number_text(checkpoint->dt) + " s)");
    } else {
        spec = io::load_case(cl.case_path, cl.overrides);
    }
    if (run_commits.empty() || run_commits.back() != build_commit_label()) run_commits.push_back(build_commit_label());
    if (cl.end_time) {
        if (!(*cl.end_time >= 0.0)) throw io::CaseError("--end-time must be >= 0");
        spec.time.end_time = *cl.end_time;
        // kept with the --set lines of the checkpoints: a plain --restart heads for the same end
        overrides.push_back("time.end_time=" + number_text(*cl.end_time, 17));
    }
    const std::int64_t n_steps = steps_of(spec.time.end_time, spec.time.dt);
    if (n_steps >= k_max_steps)
        throw io::CaseError("the end time " + number_text(spec.time.end_time) + " s is " +
                            number_text(spec.time.end_time / spec.time.dt, 3) + " time steps of " + number_text(spec.time.dt) +
                            " s, more than a run can count (" + number_text(static_cast<double>(k_max_steps), 3) + ")");
    if (checkpoint && n_steps < checkpoint->step)
        throw io::CaseError("--restart " + cl.restart + ": the end time " + number_text(spec.time.end_time) +
                            " s lies before the checkpoint's time " + number_text(checkpoint->time) +
                            " s (give a later --end-time)");
    if (!restarting) io::prepare_output_dir(cl.out_dir);
    std::optional<Simulation> sim_holder;
    if (checkpoint) sim_holder.emplace(spec, *checkpoint, comm);
    else sim_holder.emplace(spec, comm);
    Simulation& sim = *sim_holder;
    Observer observer(sim);
    std::vector<double> angle_times, angles;  // the angle of repose of every series row
    if (checkpoint) {  // the maps sampled and the angles measured before the checkpoint
        if (observer.maps() && !checkpoint->map_sums.empty()) {
            if (checkpoint->map_sums.size() != observer.maps()->sums().size())
                throw io::CaseError("--restart " + cl.restart + ": the checkpoint's maps have other bins "
                                    "(observables.bin_size cannot change at a restart)");
            observer.maps()->restore(std::move(checkpoint->map_sums), checkpoint->map_samples);
        }
        parallel::broadcast(checkpoint->angle_series, 0, comm);  // read on rank 0; every rank keeps all rows
        for (std::size_t k = 0; k + 1 < checkpoint->angle_series.size(); k += 2) {
            angle_times.push_back(checkpoint->angle_series[k]);
            angles.push_back(checkpoint->angle_series[k + 1]);
        }
    }
    checkpoint.reset();  // its particles now live in the simulation
    const std::int64_t start_step = sim.step();

    const std::int64_t output_every = std::max<std::int64_t>(1, steps_of(spec.time.output_interval, spec.time.dt));
    const std::int64_t audit_every = std::max<std::int64_t>(1, spec.parallel.audit_interval);
    const double snapshot_interval = spec.output.snapshot_interval < 0.0 ? spec.time.output_interval : spec.output.snapshot_interval;
    const std::int64_t snapshot_every =
        snapshot_interval > 0.0 ? std::max<std::int64_t>(1, steps_of(snapshot_interval, spec.time.dt)) : 0;
    const std::int64_t checkpoint_every = spec.output.checkpoint_interval;
    const auto csv_mode = restarting ? io::SeriesWriter::Mode::Append : io::SeriesWriter::Mode::Truncate;
    const std::vector<std::string> series_columns{
        "time", "kinetic_energy", "particles", "contacts", "steps_per_second", "imbalance", "wall_angle_deg", "rebuilds",
        "total_liquid", "film_volume", "bridge_volume", "bridges", "mean_bridge_volume", "bridges_per_particle", "liquid_drift",
        "angle_of_repose_deg"};

    io::SeriesWriter series(comm, cl.out_dir + "/series.csv", series_columns, csv_mode);
    const std::string series_h5 = cl.out_dir + "/series.h5";
    const double resume_time = sim.time();
    io::Hdf5Table series_table(comm, series_h5, "series", series_columns,
                               restarting ? io::Hdf5Table::Mode::Resume : io::Hdf5Table::Mode::NewFile, resume_time);
    std::vector<std::string> histogram_columns{"time"};
    for (int b = 0; b < k_histogram_bins; ++b) {
        char name[48];
        std::snprintf(name, sizeof name, "vb_over_vmax_%.3f_%.3f", double(b) / k_histogram_bins, double(b + 1) / k_histogram_bins);
        histogram_columns.emplace_back(name);
    }
    std::optional<io::SeriesWriter> histogram;
    std::optional<io::Hdf5Table> histogram_table;
    if (sim.wet()) {
        histogram.emplace(comm, cl.out_dir + "/bridge_volume_histogram.csv", histogram_columns, csv_mode);
        histogram_table.emplace(comm, series_h5, "bridge_volume_histogram", histogram_columns,
                                restarting ? io::Hdf5Table::Mode::Resume : io::Hdf5Table::Mode::AddTable, resume_time);
    }
    io::SnapshotSeries snapshots(comm, cl.out_dir, restarting ? start_step : -1);
    io::CheckpointSeries checkpoints(comm, cl.out_dir, 2, restarting ? start_step : -1);
    io::ProgressLine progress(rank, spec.output.progress_interval, std::cout);
    const double n_particles = static_cast<double>(sim.particles().num_owned());
    const double total_particles = parallel::allreduce(n_particles, parallel::Op::Sum, comm);

    OutputCost cost;
    auto write_snapshot = [&](const ParticleFlow& flow) {
        const double t0 = wall_clock();
        io::SnapshotInfo info{sim.step(), sim.time(), spec.time.dt, sim.wall_angle(), spec.case_text};
        const std::int64_t index = sim.step() / snapshot_every;
        std::vector<io::SnapshotParticle> rows = sim.snapshot_particles();
        Observer::fill_snapshot(rows, flow);
        snapshots.write(index, rows, sim.snapshot_contacts(), info);
        cost.snapshot_seconds += wall_clock() - t0;
        ++cost.snapshots;
        if (rank == 0) cost.snapshot_bytes = file_size(cl.out_dir + "/" + io::SnapshotSeries::file_name(index));
    };
    std::int64_t last_checkpoint_step = -1;
    std::string last_checkpoint;
    auto write_checkpoint = [&]() {
        if (last_checkpoint_step == sim.step()) return;
        const double t0 = wall_clock();
        io::CheckpointState state = sim.checkpoint_state();
        state.overrides = overrides;
        state.run_commits = run_commits;
        if (const physics::MapAccumulator* maps = observer.maps()) {
            state.map_sums = maps->sums();
            parallel::allreduce(state.map_sums, parallel::Op::Sum, comm);
            state.map_samples = maps->samples();
        }
        for (std::size_t k = 0; k < angles.size(); ++k) {  // the same rows on every rank; rank 0's are written
            state.angle_series.push_back(angle_times[k]);
            state.angle_series.push_back(angles[k]);
        }
        last_checkpoint = checkpoints.write(state);
        last_checkpoint_step = sim.step();
        cost.checkpoint_seconds += wall_clock() - t0;
        ++cost.checkpoints;
        if (rank == 0) cost.checkpoint_bytes = file_size(last_checkpoint);
    };

    double drift = 0.0;
    auto write_row = [&](double steps_per_second) {
        const double imbalance = parallel::load_imbalance(sim.particles().num_owned(), comm);
        const physics::LiquidTally liquid = sim.total_liquid();
        drift = sim.liquid_drift(liquid);
        const double bridges = static_cast<double>(liquid.bridge_count);
        const double angle = observer.angle_of_repose(sim);
        angle_times.push_back(sim.time());
        angles.push_back(angle);
        const std::vector<double> row{sim.time(), sim.total_kinetic_energy(), total_particles,
                                      static_cast<double>(sim.total_contacts()), steps_per_second, imbalance,
                                      sim.wall_angle() * 180.0 / k_pi, static_cast<double>(sim.rebuilds()),
                                      liquid.total(), liquid.film, liquid.bridges, bridges,
                                      bridges > 0 ? liquid.bridges / bridges : 0.0, 2.0 * bridges / total_particles, drift,
                                      angle};
        series.write_row(row);
        series_table.write_row(row);
        if (histogram) {
            std::vector<double> hrow{sim.time()};
            for (const std::int64_t n : sim.bridge_volume_histogram(k_histogram_bins)) hrow.push_back(static_cast<double>(n));
            histogram->write_row(hrow);
            histogram_table->write_row(hrow);
        }
        return imbalance;
    };
    // the snapshots and the map samples share the per-particle observables of their step
    auto observe = [&]() {
        const bool snapshot_due = snapshot_every > 0 && sim.step() % snapshot_every == 0;
        const bool map_due = observer.map_sample_due(sim);
        if (!snapshot_due && !map_due) return;
        const ParticleFlow flow = observer.particle_flow(sim);
        if (map_due) observer.sample_maps(sim, flow);
        if (snapshot_due) write_snapshot(flow);
    };
    if (!restarting) {  // a restart's first row, snapshot and map sample were written by the run it resumes
        write_row(0.0);
        observe();
    }
    if (rank == 0) std::printf("%s: %s\n", build_description().c_str(), restarting ? ("resuming " + cl.restart).c_str() : cl.case_path.c_str());
    StopSignals stop_signals;
    sim.watch_stop_flag(&g_stop_signal);
    const double start = wall_clock();
    double last_row_wall = start;
    std::int64_t last_row_step = sim.step();
    double imbalance = 1.0;
    int stopped_by = 0;
    while (sim.step() < n_steps) {
        sim.advance();
        if (sim.step() % audit_every == 0 || sim.step() == n_steps) {
            if (const auto failure = sim.audit()) throw io::CaseError(*failure);
        }
        sim.timer().restart();
        if (sim.step() % output_every == 0 || sim.step() == n_steps) {
            const double now = wall_clock();
            const double rate = static_cast<double>(sim.step() - last_row_step) / std::max(now - last_row_wall, 1e-9);
            imbalance = write_row(rate);
            last_row_wall = now;
            last_row_step = sim.step();
        }
        observe();
        if (checkpoint_every > 0 && sim.step() % checkpoint_every == 0 && sim.step() != n_steps) write_checkpoint();
        progress.update({sim.time(), static_cast<double>(n_steps) * spec.time.dt, sim.step(), imbalance, drift});
        sim.timer().mark(Phase::Output);
        if (sim.stop_signal() != 0 && sim.step() < n_steps) {  // the same step on every rank (the rebuild test's collective)
            stopped_by = sim.stop_signal();
            break;
        }
    }
    const double wall_seconds = wall_clock() - start;
    sim.watch_stop_flag(nullptr);
    write_checkpoint();  // at the end, or where a signal stopped the run
    if (stopped_by != 0) {
        if (rank == 0)
            std::fprintf(stderr,
                         "wetdem: stopped by %s at step %lld (t = %.9g s); checkpoint %s; resume with: wetdem --restart %s\n",
                         signal_name(stopped_by), static_cast<long long>(sim.step()), sim.time(), last_checkpoint.c_str(),
                         last_checkpoint.c_str());
        return 128 + stopped_by;
    }

    io::write_final_csv(sim.particles(), sim.liquid_per_particle().own, comm, cl.out_dir + "/final.csv");
    const double steps_run = static_cast<double>(sim.step() - start_step);
    RunFigures figures;
    figures.total_particles = total_particles;
    figures.wall_seconds = wall_seconds;
    figures.particle_steps_per_second = total_particles * steps_run / std::max(wall_seconds, 1e-9);
    figures.imbalance = imbalance;
    figures.run_commits = run_commits;
    figures.angle = window_stats(angle_times, angles, observer.angle_window_start());
    observer.write_maps(sim, cl.out_dir + "/maps.h5");  // drum runs only
    const std::vector<io::SummaryEntry> summary = run_summary(sim, observer, figures);
    const double pss = figures.particle_steps_per_second;
    io::write_summary_json(comm, cl.out_dir + "/summary.json", summary);
    if (rank == 0)
        std::printf("wetdem: %lld steps of %lld particles on %d ranks in %.2f s: %.3e particle-steps/s; output in %s\n",
                    static_cast<long long>(sim.step() - start_step), static_cast<long long>(total_particles),
                    parallel::size(comm), wall_seconds, pss, cl.out_dir.c_str());
    if (cl.profile) {
        print_profile(sim, wall_seconds);
        const RunCounts moved = sim.total_migrations();
        if (rank == 0) {
            std::printf("  migrations:  %lld particles changed rank in the run, restarts included (%lld by re-balancing; "
                        "%lld re-balances this time)\n",
                        static_cast<long long>(moved.migrations), static_cast<long long>(moved.rebalance_migrations),
                        static_cast<long long>(sim.rebalances()));
            std::printf("  snapshots:   %d written, %.3f s in all, %.4f s and %.3f MB each (last)\n", cost.snapshots,
                        cost.snapshot_seconds, cost.snapshots ? cost.snapshot_seconds / cost.snapshots : 0.0,
                        static_cast<double>(cost.snapshot_bytes) / 1e6);
            std::printf("  checkpoints: %d written, %.3f s in all, %.3f MB (last)\n", cost.checkpoints, cost.checkpoint_seconds,
                        static_cast<double>(cost.checkpoint_bytes) / 1e6);
        }
    }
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
