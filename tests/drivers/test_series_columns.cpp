// The series columns as one table (drivers/series_columns.hpp): unique names, a unit and a value
// for each, and the columns the scripts read by name.
#include "drivers/series_columns.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace wetdem;

TEST_CASE("Every series column has a unique name, a unit and a value; the header is the table's", "[drivers]")
{
    const auto& columns = drivers::series_columns();
    std::set<std::string> names;
    for (const drivers::SeriesColumn& c : columns) {
        INFO(c.name);
        CHECK(names.insert(c.name).second);
        CHECK(std::string(c.unit).size() > 0);
        CHECK(c.value != nullptr);
    }
    const std::vector<std::string> header = drivers::series_column_names();
    REQUIRE(header.size() == columns.size());
    // the columns scripts/plot, scripts/sweep and validation/ read by name
    for (const char* needed : {"time", "kinetic_energy", "total_liquid", "bridges", "liquid_drift", "angle_of_repose_deg"})
        CHECK(names.count(needed) == 1);
    CHECK(header.front() == "time");
}

TEST_CASE("The histogram columns name each bin of V_b / V_max", "[drivers]")
{
    const std::vector<std::string> names = drivers::histogram_column_names(4);
    REQUIRE(names.size() == 5);
    CHECK(names[0] == "time");
    CHECK(names[1] == "vb_over_vmax_0.000_0.250");
    CHECK(names[4] == "vb_over_vmax_0.750_1.000");
}
