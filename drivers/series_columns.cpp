// The table of series columns (drivers/series_columns.hpp) and the rows made from it.
#include "drivers/series_columns.hpp"

#include "core/vec3.hpp"
#include "drivers/measures.hpp"

#include <cstdio>

namespace wetdem::drivers {

namespace {

double bridge_count(const RowContext& r) { return static_cast<double>(r.liquid.bridge_count); }

}  // namespace

const std::vector<SeriesColumn>& series_columns()
{
    static const std::vector<SeriesColumn> columns{
        {"time", "s", [](const RowContext& r) { return r.sim.time(); }},
        {"kinetic_energy", "J", [](const RowContext& r) { return total_kinetic_energy(r.sim); }},
        {"particles", "1", [](const RowContext& r) { return r.total_particles; }},
        {"contacts", "1", [](const RowContext& r) { return static_cast<double>(total_contacts(r.sim)); }},
        {"steps_per_second", "1/s", [](const RowContext& r) { return r.steps_per_second; }},
        {"imbalance", "1", [](const RowContext& r) { return r.imbalance; }},
        {"wall_angle_deg", "deg", [](const RowContext& r) { return r.sim.wall_angle() * 180.0 / k_pi; }},
        {"rebuilds", "1", [](const RowContext& r) { return static_cast<double>(r.sim.rebuilds()); }},
        {"total_liquid", "m^3", [](const RowContext& r) { return r.liquid.total(); }},
        {"film_volume", "m^3", [](const RowContext& r) { return r.liquid.film; }},
        {"bridge_volume", "m^3", [](const RowContext& r) { return r.liquid.bridges; }},
        {"bridges", "1", bridge_count},
        {"mean_bridge_volume", "m^3",
         [](const RowContext& r) { return bridge_count(r) > 0 ? r.liquid.bridges / bridge_count(r) : 0.0; }},
        {"bridges_per_particle", "1", [](const RowContext& r) { return 2.0 * bridge_count(r) / r.total_particles; }},
        {"liquid_drift", "1", [](const RowContext& r) { return r.liquid_drift; }},
        {"angle_of_repose_deg", "deg", [](const RowContext& r) { return r.angle_of_repose_deg; }},
    };
    return columns;
}

std::vector<std::string> series_column_names()
{
    std::vector<std::string> names;
    for (const SeriesColumn& column : series_columns()) names.emplace_back(column.name);
    return names;
}

std::vector<double> series_row(const RowContext& row)
{
    std::vector<double> values;
    for (const SeriesColumn& column : series_columns()) values.push_back(column.value(row));
    return values;
}

std::vector<std::string> histogram_column_names(int bins)
{
    std::vector<std::string> names{"time"};
    for (int b = 0; b < bins; ++b) {
        char name[48];
        std::snprintf(name, sizeof name, "vb_over_vmax_%.3f_%.3f", double(b) / bins, double(b + 1) / bins);
        names.emplace_back(name);
    }
    return names;
}

}  // namespace wetdem::drivers
