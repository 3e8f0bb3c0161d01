// What a run writes and prints when its loop ends (drivers/run_finish.hpp).
#include "drivers/run_finish.hpp"

#include "drivers/measures.hpp"
#include "drivers/run_summary.hpp"
#include "drivers/stop_signals.hpp"
#include "io/final_csv.hpp"
#include "io/summary_json.hpp"
#include "parallel/comm.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>
#include <vector>

namespace wetdem::drivers {

namespace {

/// The least and the most of each of `values` over the ranks (collective).
std::pair<std::vector<double>, std::vector<double>> least_and_most(const std::vector<double>& values, MPI_Comm comm)
{
    std::vector<double> least = values, most = values;
    parallel::allreduce(least, parallel::Op::Min, comm);
    parallel::allreduce(most, parallel::Op::Max, comm);
    return {least, most};
}

/// Time per phase, the maximum over ranks, printed by rank 0; on several ranks also the least
/// time a rank spent in each phase, so that an imbalance of the work (one rank's pairs take
/// longer, the other waits in the next exchange) shows.
void print_profile(const Simulation& sim, double wall_seconds)
{
    std::vector<double> seconds;
    for (int p = 0; p < static_cast<int>(Phase::Count); ++p) seconds.push_back(sim.timer().seconds(static_cast<Phase>(p)));
    const auto [least, most] = least_and_most(seconds, sim.comm());
    if (parallel::rank(sim.comm()) != 0) return;
    std::printf("profile (wall seconds, max over ranks; run %.3f s):\n", wall_seconds);
    for (int p = 0; p < static_cast<int>(Phase::Count); ++p)
        std::printf("  %-42s %10.3f  %5.1f %%\n", k_phase_names[p], most[p], 100.0 * most[p] / wall_seconds);
    if (parallel::size(sim.comm()) == 1) return;
    const std::pair<Phase, const char*> shown[] = {{Phase::Pairs, "pairs"}, {Phase::Gather, "gather"}, {Phase::Walls, "walls"},
                                                   {Phase::Halo, "halo"},   {Phase::Liquid, "liquid"}, {Phase::Rebuild, "rebuild"}};
    std::printf("  least / most a rank spent (s):");
    for (const auto& [phase, label] : shown)
        std::printf("%s %s %.3f / %.3f", phase == Phase::Pairs ? "" : ",", label, least[static_cast<int>(phase)],
                    most[static_cast<int>(phase)]);
    std::printf("\n");
}

/// On several ranks: each rank's share of the work at the end of the run, the least and the most
/// over the ranks (collective; rank 0 prints): owned particles, pairs in its neighbour list,
/// touching ones among them, and bridged ones that are apart (a pair with a ghost is evaluated on
/// both of its ranks).
void print_work_spread(const Simulation& sim)
{
    if (parallel::size(sim.comm()) == 1) return;
    const NeighborList& list = sim.neighbor_list();
    const PairHistories& history = sim.contact_store().histories();
    double touching = 0.0, bridged_apart = 0.0;
    for (std::size_t p = 0; p < list.num_pairs(); ++p) {
        touching += history[p].touching ? 1.0 : 0.0;
        bridged_apart += history[p].wet && !history[p].touching ? 1.0 : 0.0;
    }
    const auto [least, most] = least_and_most(
        {static_cast<double>(sim.particles().num_owned()), static_cast<double>(list.num_pairs()), touching, bridged_apart},
        sim.comm());
    if (parallel::rank(sim.comm()) != 0) return;
    std::printf("  work at the end, least / most a rank has: owned particles %.0f / %.0f, listed pairs %.0f / %.0f, "
                "touching pairs %.0f / %.0f, bridged pairs apart %.0f / %.0f\n",
                least[0], most[0], least[1], most[1], least[2], most[2], least[3], most[3]);
}

/// Particles that changed rank, and the time and size of the snapshots and checkpoints (rank 0 prints).
void print_moves_and_output_cost(const Simulation& sim, const OutputCost& cost)
{
    const RunCounts moved = sim.total_migrations();
    if (parallel::rank(sim.comm()) != 0) return;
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

}  // namespace

void finish_run(const std::string& out_dir, bool profile, const RunPlan& plan, const Simulation& sim,
                const Observer& observer, const RunOutputs& outputs, const LoopResult& loop)
{
    const MPI_Comm comm = sim.comm();
    io::write_final_csv(sim.particles(), liquid_per_particle(sim).own, comm, out_dir + "/final.csv", !sim.spec().species.empty());
    const std::int64_t steps_run = sim.step() - loop.start_step;
    RunFigures figures;
    figures.total_particles = outputs.total_particles();
    figures.wall_seconds = loop.wall_seconds;
    figures.particle_steps_per_second =
        figures.total_particles * static_cast<double>(steps_run) / std::max(loop.wall_seconds, 1e-9);
    figures.imbalance = outputs.imbalance();
    figures.run_commits = plan.run_commits;
    figures.angle = outputs.angle_stats();
    observer.write_maps(sim, out_dir + "/maps.h5");  // drum runs only
    io::write_summary_json(comm, out_dir + "/summary.json", run_summary(sim, observer, figures));
    if (parallel::rank(comm) == 0)
        std::printf("wetdem: %lld steps of %lld particles on %d ranks in %.2f s: %.3e particle-steps/s; output in %s\n",
                    static_cast<long long>(steps_run), static_cast<long long>(figures.total_particles),
                    parallel::size(comm), loop.wall_seconds, figures.particle_steps_per_second, out_dir.c_str());
    if (profile) {
        print_profile(sim, loop.wall_seconds);
        print_work_spread(sim);
        print_moves_and_output_cost(sim, outputs.cost());
    }
}

int report_stop(const Simulation& sim, const RunOutputs& outputs, int stop_signal)
{
    const std::string& checkpoint = outputs.last_checkpoint();
    if (parallel::rank(sim.comm()) == 0)
        std::fprintf(stderr, "wetdem: stopped by %s at step %lld (t = %.9g s); checkpoint %s; resume with: wetdem --restart %s\n",
                     signal_name(stop_signal), static_cast<long long>(sim.step()), sim.time(), checkpoint.c_str(),
                     checkpoint.c_str());
    return 128 + stop_signal;
}

}  // namespace wetdem::drivers
