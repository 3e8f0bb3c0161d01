#pragma once
// Everything a run writes while it goes on, in one object: the series (series.csv and the
// "series" table of series.h5, columns from drivers/series_columns), the bridge-volume histogram
// of a wet run (bridge_volume_histogram.csv and its table), the snapshots with their map samples,
// the checkpoints, the progress line, and the angle of repose of every row (kept for the summary
// and carried across restarts). Each output is written at the steps its interval names.
#include "drivers/observer.hpp"
#include "drivers/run_setup.hpp"
#include "drivers/simulation.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_series.hpp"
#include "io/progress.hpp"
#include "io/series.hpp"
#include "io/snapshot.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wetdem::drivers {

/// Time and bytes spent on snapshots and checkpoints (for --profile).
struct OutputCost {
    int snapshots = 0, checkpoints = 0;
    double snapshot_seconds = 0.0, checkpoint_seconds = 0.0;
    std::uintmax_t snapshot_bytes = 0, checkpoint_bytes = 0;  // of the last one
};

class RunOutputs {
public:
    /// Opens the files of the run in `out_dir`: new ones, or at a restart those of the run it
    /// resumes (rows after the checkpoint's time dropped from series.h5). `resumed_angle_rows`:
    /// the (time, angle) pairs from before the checkpoint (drivers/run_setup.hpp). Collective.
    /// \throws io::OutputError on every rank.
    RunOutputs(const RunPlan& plan, const std::string& out_dir, const Simulation& sim, Observer& observer,
               const std::vector<double>& resumed_angle_rows);

    /// The first row, snapshot and map sample of a new run (a restart's were written by the run
    /// it resumes). Collective.
    void write_start();
    /// The next row's steps per second count from `wall_seconds` (wall_clock()).
    void start_loop(double wall_seconds);
    /// What falls due after the step just done: the series row (and the last step's), the
    /// snapshot and map sample, the checkpoint (but not the last step's: see write_checkpoint),
    /// the progress line. Collective.
    void write_step_outputs();
    /// The checkpoint of the current step, unless written already. Collective.
    void write_checkpoint();

    [[nodiscard]] const std::string& last_checkpoint() const noexcept { return last_checkpoint_; }
    [[nodiscard]] double total_particles() const noexcept { return total_particles_; }
    /// Load imbalance at the loop's last row (1 before it).
    [[nodiscard]] double imbalance() const noexcept { return loop_imbalance_; }
    /// Mean and standard deviation of the angle of repose over the observer's window.
    [[nodiscard]] WindowStats angle_stats() const;
    [[nodiscard]] const OutputCost& cost() const noexcept { return cost_; }

private:
    /// One time series written twice: as CSV (rank 0) and as a table of series.h5.
    struct SeriesFiles {
        SeriesFiles(MPI_Comm comm, const std::string& csv_path, const std::string& h5_path, const std::string& table,
                    const std::vector<std::string>& columns, bool restarting, io::Hdf5Table::Mode new_table,
                    double resume_time);
        void write_row(const std::vector<double>& row);
        io::SeriesWriter csv;
        io::Hdf5Table h5;
    };

    /// The histogram's files of a wet run (none when dry).
    [[nodiscard]] static std::optional<SeriesFiles> histogram_files(const RunPlan& plan, const std::string& out_dir,
                                                                    const Simulation& sim);
    /// Writes the series row (and histogram row) of this step; returns the row's imbalance.
    double write_row(double steps_per_second);
    /// Samples the maps and writes the snapshot when either is due at this step.
    void observe();
    void write_snapshot(const ParticleFlow& flow);

    const RunPlan& plan_;
    const Simulation& sim_;
    Observer& observer_;
    MPI_Comm comm_;
    int rank_;
    std::string out_dir_;
    std::int64_t output_every_, snapshot_every_, checkpoint_every_;  // steps; snapshot 0: none
    std::vector<double> angle_times_, angles_;                       // of every series row
    SeriesFiles series_;
    std::optional<SeriesFiles> histogram_;  // wet runs
    io::SnapshotSeries snapshots_;
    io::CheckpointSeries checkpoints_;
    io::ProgressLine progress_;
    double total_particles_;
    OutputCost cost_;
    std::int64_t last_checkpoint_step_ = -1;
    std::string last_checkpoint_;
    double drift_ = 0.0;           // liquid drift at the last row
    double loop_imbalance_ = 1.0;  // imbalance at the loop's last row
    double last_row_wall_ = 0.0;
    std::int64_t last_row_step_ = 0;
};

}  // namespace wetdem::drivers
