#pragma once
// The columns of series.csv and of the series table of series.h5, as one table: each entry
// gives the column's name, its unit and how its value is made from what a row measured. The
// header and every row are read from the table, so adding a column is adding one entry.
// Also the column names of bridge_volume_histogram.csv (and its table in series.h5).
#include "drivers/simulation.hpp"
#include "physics/liquid_migration.hpp"

#include <string>
#include <vector>

namespace wetdem::drivers {

/// What one series row is made from: the simulation at the row's step and the figures the run
/// loop measured for it (drivers/run_outputs.cpp).
struct RowContext {
    const Simulation& sim;
    const physics::LiquidTally& liquid;  ///< total_liquid(sim) at this step
    double total_particles;              ///< over all ranks
    double steps_per_second;             ///< since the previous row (0 at the first row)
    double imbalance;                    ///< max / mean owned particles over the ranks
    double liquid_drift;                 ///< sim.liquid_drift(liquid)
    double angle_of_repose_deg;          ///< Observer::angle_of_repose (NaN: none)
};

/// One column of the series: its name in the header, its unit ("1": a count or a ratio) and its
/// value in a row. A value may be collective (a global sum): every rank makes every column of a
/// row, in table order.
struct SeriesColumn {
    const char* name;
    const char* unit;
    double (*value)(const RowContext& row);
};

/// The columns in file order.
[[nodiscard]] const std::vector<SeriesColumn>& series_columns();

/// Their names, the header of series.csv and the columns of series.h5's "series" table.
[[nodiscard]] std::vector<std::string> series_column_names();

/// The values of one row, in column order. Collective.
[[nodiscard]] std::vector<double> series_row(const RowContext& row);

/// The columns of the bridge-volume histogram: "time", then one count per bin of V_b / V_max,
/// "vb_over_vmax_<lower>_<upper>" with three decimals.
[[nodiscard]] std::vector<std::string> histogram_column_names(int bins);

}  // namespace wetdem::drivers
