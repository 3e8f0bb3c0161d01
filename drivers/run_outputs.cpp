// The outputs of a running simulation and the steps they fall due at (drivers/run_outputs.hpp).
#include "drivers/run_outputs.hpp"

#include "drivers/measures.hpp"
#include "drivers/scenario.hpp"
#include "drivers/series_columns.hpp"
#include "drivers/step_count.hpp"
#include "drivers/wall_clock.hpp"
#include "parallel/comm.hpp"
#include "physics/wall_surface.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace wetdem::drivers {

namespace {

constexpr int k_histogram_bins = 40;  ///< bins of V_b / V_max in bridge_volume_histogram.csv

std::uintmax_t file_size(const std::string& path)
{
    std::error_code ec;
    const std::uintmax_t n = std::filesystem::file_size(path, ec);
    return ec ? 0 : n;
}

/// Steps between snapshots (0: none); output.snapshot_interval < 0 takes the series interval.
std::int64_t snapshot_steps(const io::SimulationSpec& spec)
{
    const double interval = spec.output.snapshot_interval < 0.0 ? spec.time.output_interval : spec.output.snapshot_interval;
    return interval > 0.0 ? std::max<std::int64_t>(1, steps_of(interval, spec.time.dt)) : 0;
}

}  // namespace

RunOutputs::SeriesFiles::SeriesFiles(MPI_Comm comm, const std::string& csv_path, const std::string& h5_path,
                                     const std::string& table, const std::vector<std::string>& columns, bool restarting,
                                     io::Hdf5Table::Mode new_table, double resume_time)
    : csv(comm, csv_path, columns, restarting ? io::SeriesWriter::Mode::Append : io::SeriesWriter::Mode::Truncate),
      h5(comm, h5_path, table, columns, restarting ? io::Hdf5Table::Mode::Resume : new_table, resume_time)
{
}

void RunOutputs::SeriesFiles::write_row(const std::vector<double>& row)
{
    csv.write_row(row);
    h5.write_row(row);
}

std::optional<RunOutputs::SeriesFiles> RunOutputs::histogram_files(const RunPlan& plan, const std::string& out_dir,
                                                                 const Simulation& sim)
{
    if (!sim.wet()) return std::nullopt;
    return std::optional<SeriesFiles>(std::in_place, sim.comm(), out_dir + "/bridge_volume_histogram.csv",
                                      out_dir + "/series.h5", "bridge_volume_histogram",
                                      histogram_column_names(k_histogram_bins), plan.restarting,
                                      io::Hdf5Table::Mode::AddTable, sim.time());
}

RunOutputs::RunOutputs(const RunPlan& plan, const std::string& out_dir, const Simulation& sim, Observer& observer,
                       const std::vector<double>& resumed_angle_rows)
    : plan_(plan),
      sim_(sim),
      observer_(observer),
      comm_(sim.comm()),
      rank_(parallel::rank(comm_)),
      out_dir_(out_dir),
      output_every_(std::max<std::int64_t>(1, steps_of(plan.spec.time.output_interval, plan.spec.time.dt))),
      snapshot_every_(snapshot_steps(plan.spec)),
      checkpoint_every_(plan.spec.output.checkpoint_interval),
      series_(comm_, out_dir + "/series.csv", out_dir + "/series.h5", "series", series_column_names(), plan.restarting,
              io::Hdf5Table::Mode::NewFile, sim.time()),
      histogram_(histogram_files(plan, out_dir, sim)),
      snapshots_(comm_, out_dir, plan.restarting ? sim.step() : -1),
      checkpoints_(comm_, out_dir, 2, plan.restarting ? sim.step() : -1),
      progress_(rank_, plan.spec.output.progress_interval, std::cout),
      total_particles_(parallel::allreduce(static_cast<double>(sim.particles().num_owned()), parallel::Op::Sum, comm_))
{
    for (std::size_t k = 0; k + 1 < resumed_angle_rows.size(); k += 2) {
        angle_times_.push_back(resumed_angle_rows[k]);
        angles_.push_back(resumed_angle_rows[k + 1]);
    }
}

void RunOutputs::write_start()
{
    write_row(0.0);
    observe();
}

void RunOutputs::start_loop(double wall_seconds)
{
    last_row_wall_ = wall_seconds;
    last_row_step_ = sim_.step();
}

void RunOutputs::write_step_outputs()
{
    const std::int64_t step = sim_.step();
    const std::int64_t end_step = plan_.end_step;
    if (step % output_every_ == 0 || step == end_step) {
        const double now = wall_clock();
        const double rate = static_cast<double>(step - last_row_step_) / std::max(now - last_row_wall_, 1e-9);
        loop_imbalance_ = write_row(rate);
        last_row_wall_ = now;
        last_row_step_ = step;
    }
    observe();
    if (checkpoint_every_ > 0 && step % checkpoint_every_ == 0 && step != end_step) write_checkpoint();
    progress_.update({sim_.time(), static_cast<double>(end_step) * plan_.spec.time.dt, step, loop_imbalance_, drift_});
}

double RunOutputs::write_row(double steps_per_second)
{
    const double imbalance = sim_.measure_imbalance();
    const physics::LiquidTally liquid = total_liquid(sim_);
    drift_ = sim_.liquid_drift(liquid);
    const double angle = observer_.angle_of_repose(sim_);
    angle_times_.push_back(sim_.time());
    angles_.push_back(angle);
    series_.write_row(series_row({sim_, liquid, total_particles_, steps_per_second, imbalance, drift_, angle}));
    if (histogram_) {
        std::vector<double> row{sim_.time()};
        for (const std::int64_t n : bridge_volume_histogram(sim_, k_histogram_bins)) row.push_back(static_cast<double>(n));
        histogram_->write_row(row);
    }
    return imbalance;
}

// the snapshots and the map samples share the per-particle observables of their step
void RunOutputs::observe()
{
    const bool snapshot_due = snapshot_every_ > 0 && sim_.step() % snapshot_every_ == 0;
    const bool map_due = observer_.map_sample_due(sim_);
    if (!snapshot_due && !map_due) return;
    const ParticleFlow flow = observer_.particle_flow(sim_);
    if (map_due) observer_.sample_maps(sim_, flow);
    if (snapshot_due) write_snapshot(flow);
}

namespace {

/// The walls drawn at the simulation's time (turned with the drum, the meshes moved), as the snapshot keeps them.
io::SnapshotWalls snapshot_walls(const Simulation& sim, const io::SimulationSpec& spec)
{
    const Domain box = make_domain(spec);
    physics::WallSurface surface = physics::triangulate_walls(sim.walls(), box.lo, box.hi, sim.wall_angle());
    for (std::size_t m = 0; m < sim.meshes().size(); ++m)  // the mesh walls at their pose, numbered after the analytic ones
        physics::append_mesh_surface(surface, sim.meshes()[m].mesh, physics::mesh_pose(sim.meshes()[m].motion, sim.time()),
                                     static_cast<std::uint32_t>(sim.walls().size() + m));
    io::SnapshotWalls out;
    out.vertices = surface.vertices;
    for (const auto& t : surface.triangles) out.triangles.push_back({t[0], t[1], t[2]});
    out.wall.assign(surface.wall.begin(), surface.wall.end());
    return out;
}

}  // namespace

void RunOutputs::write_snapshot(const ParticleFlow& flow)
{
    const double t0 = wall_clock();
    const io::SimulationSpec& spec = plan_.spec;
    const io::SnapshotInfo info{sim_.step(),      sim_.time(),          spec.time.dt,
                                sim_.wall_angle(), spec.case_text,       !spec.species.empty(),
                                snapshot_walls(sim_, spec)};
    const std::int64_t index = sim_.step() / snapshot_every_;
    snapshots_.write(index, sim_.particles(), Observer::snapshot_derived(flow), snapshot_contacts(sim_), info);
    cost_.snapshot_seconds += wall_clock() - t0;
    ++cost_.snapshots;
    if (rank_ == 0) cost_.snapshot_bytes = file_size(out_dir_ + "/" + io::SnapshotSeries::file_name(index));
}

void RunOutputs::write_checkpoint()
{
    if (last_checkpoint_step_ == sim_.step()) return;
    const double t0 = wall_clock();
    io::CheckpointState state = sim_.checkpoint_state();
    state.overrides = plan_.overrides;
    state.run_commits = plan_.run_commits;
    if (const physics::MapAccumulator* maps = observer_.maps()) {
        state.map_sums = maps->sums();
        parallel::allreduce(state.map_sums, parallel::Op::Sum, comm_);
        state.map_samples = maps->samples();
    }
    for (std::size_t k = 0; k < angles_.size(); ++k) {  // the same rows on every rank; rank 0's are written
        state.angle_series.push_back(angle_times_[k]);
        state.angle_series.push_back(angles_[k]);
    }
    last_checkpoint_ = checkpoints_.write(state);
    last_checkpoint_step_ = sim_.step();
    cost_.checkpoint_seconds += wall_clock() - t0;
    ++cost_.checkpoints;
    if (rank_ == 0) cost_.checkpoint_bytes = file_size(last_checkpoint_);
}

WindowStats RunOutputs::angle_stats() const
{
    return window_stats(angle_times_, angles_, observer_.angle_window_start());
}

}  // namespace wetdem::drivers
