#include "drivers/run.hpp"

#include "drivers/simulation.hpp"
#include "io/case_file.hpp"
#include "io/command_line.hpp"
#include "io/errors.hpp"
#include "io/final_csv.hpp"
#include "io/output_dir.hpp"
#include "io/progress.hpp"
#include "io/series.hpp"
#include "io/summary_json.hpp"
#include "parallel/comm.hpp"
#include "parallel/partition.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

namespace wetdem::drivers {

namespace {

constexpr int k_histogram_bins = 40;  ///< bins of V_b / V_max in bridge_volume_histogram.csv

double wall_clock()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

const char* law_name(const io::SimulationSpec& spec)
{
    return spec.contact_model == io::ContactModel::HertzMindlin ? "hertz_mindlin" : "linear";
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

int simulate(const io::CommandLine& cl, MPI_Comm comm)
{
    const int rank = parallel::rank(comm);
    if (!cl.restart.empty())
        throw io::CaseError("--restart " + cl.restart + ": restarting from a checkpoint is not available yet");
    io::SimulationSpec spec = io::load_case(cl.case_path, cl.overrides);
    if (cl.end_time) {
        if (!(*cl.end_time >= 0.0)) throw io::CaseError("--end-time must be >= 0");
        spec.time.end_time = *cl.end_time;
    }
    io::prepare_output_dir(cl.out_dir);
    Simulation sim(spec, comm);

    const auto n_steps = static_cast<std::int64_t>(std::llround(spec.time.end_time / spec.time.dt));
    const auto output_every = std::max<std::int64_t>(1, std::llround(spec.time.output_interval / spec.time.dt));
    const std::int64_t audit_every = std::max<std::int64_t>(1, spec.parallel.audit_interval);
    io::SeriesWriter series(comm, cl.out_dir + "/series.csv",
                            {"time", "kinetic_energy", "particles", "contacts", "steps_per_second", "imbalance",
                             "wall_angle_deg", "rebuilds", "total_liquid", "film_volume", "bridge_volume", "bridges",
                             "mean_bridge_volume", "bridges_per_particle", "liquid_drift"});
    std::vector<std::string> histogram_columns{"time"};
    for (int b = 0; b < k_histogram_bins; ++b) {
        char name[48];
        std::snprintf(name, sizeof name, "vb_over_vmax_%.3f_%.3f", double(b) / k_histogram_bins, double(b + 1) / k_histogram_bins);
        histogram_columns.emplace_back(name);
    }
    std::optional<io::SeriesWriter> histogram;
    if (sim.wet()) histogram.emplace(comm, cl.out_dir + "/bridge_volume_histogram.csv", histogram_columns);
    io::ProgressLine progress(rank, spec.output.progress_interval, std::cout);
    const double n_particles = static_cast<double>(sim.particles().num_owned());
    const double total_particles = parallel::allreduce(n_particles, parallel::Op::Sum, comm);

    double drift = 0.0;
    auto write_row = [&](double steps_per_second) {
        const double imbalance = parallel::load_imbalance(sim.particles().num_owned(), comm);
        const physics::LiquidTally liquid = sim.total_liquid();
        drift = sim.liquid_drift();
        const double bridges = static_cast<double>(liquid.bridge_count);
        series.write_row({sim.time(), sim.total_kinetic_energy(), total_particles,
                          static_cast<double>(sim.total_contacts()), steps_per_second, imbalance,
                          sim.wall_angle() * 180.0 / 3.14159265358979323846, static_cast<double>(sim.rebuilds()),
                          liquid.total(), liquid.film, liquid.bridges, bridges,
                          bridges > 0 ? liquid.bridges / bridges : 0.0, 2.0 * bridges / total_particles, drift});
        if (histogram) {
            std::vector<double> row{sim.time()};
            for (const std::int64_t n : sim.bridge_volume_histogram(k_histogram_bins)) row.push_back(static_cast<double>(n));
            histogram->write_row(row);
        }
        return imbalance;
    };
    write_row(0.0);
    const double start = wall_clock();
    double last_row_wall = start;
    std::int64_t last_row_step = 0;
    double imbalance = 1.0;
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
        progress.update({sim.time(), static_cast<double>(n_steps) * spec.time.dt, sim.step(), imbalance, drift});
        sim.timer().mark(Phase::Output);
    }
    const double wall_seconds = wall_clock() - start;

    io::write_final_csv(sim.particles(), comm, cl.out_dir + "/final.csv");
    const double halo_bytes = parallel::allreduce(static_cast<double>(sim.halo_bytes_per_step()), parallel::Op::Sum, comm);
    const double pss = total_particles * static_cast<double>(sim.step()) / std::max(wall_seconds, 1e-9);
    const physics::LiquidTally liquid = sim.total_liquid();
    const std::vector<io::SummaryEntry> summary{
        {"scenario", spec.scenario == io::Scenario::Drum ? "drum" : "box"},
        {"contact_model", law_name(spec)},
        {"ranks", parallel::size(comm)},
        {"particles", static_cast<std::int64_t>(total_particles)},
        {"steps", sim.step()},
        {"dt", spec.time.dt},
        {"simulated_time", sim.time()},
        {"wall_seconds", wall_seconds},
        {"particle_steps_per_second", pss},
        {"kinetic_energy", sim.total_kinetic_energy()},
        {"contacts", sim.total_contacts()},
        {"rebuilds", sim.rebuilds()},
        {"rebalances", sim.rebalances()},
        {"imbalance", imbalance},
        {"halo_bytes_per_step", halo_bytes},
        {"wall_angle_deg", sim.wall_angle() * 180.0 / 3.14159265358979323846},
        {"liquid", sim.wet()},
        {"liquid_initial", sim.initial_liquid()},
        {"liquid_final", liquid.total()},
        {"liquid_relative_drift", sim.liquid_drift()},
        {"film_volume", liquid.film},
        {"bridge_volume", liquid.bridges},
        {"bridges", liquid.bridge_count},
        {"mean_bridge_volume", liquid.bridge_count > 0 ? liquid.bridges / static_cast<double>(liquid.bridge_count) : 0.0},
    };
    io::write_summary_json(comm, cl.out_dir + "/summary.json", summary);
    if (rank == 0)
        std::printf("wetdem: %lld steps of %lld particles on %d ranks in %.2f s: %.3e particle-steps/s; output in %s\n",
                    static_cast<long long>(sim.step()), static_cast<long long>(total_particles), parallel::size(comm),
                    wall_seconds, pss, cl.out_dir.c_str());
    if (cl.profile) print_profile(sim, wall_seconds);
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
