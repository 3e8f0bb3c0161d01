#include "io/output_dir.hpp"
#include "io/progress.hpp"
#include "io/series.hpp"
#include "io/summary_json.hpp"

#include "tests/io/temp_dir.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <limits>
#include <sstream>

using namespace wetdem;
using namespace wetdem::io;
using Catch::Matchers::Contains;

TEST_CASE("summary.json keeps the entry order, escapes strings and writes non-finite numbers as null", "[io]")
{
    const std::vector<SummaryEntry> entries = {
        {"case", "drum \"wet\"\\\n\t\x01"},
        {"steps", 204800},
        {"particles", std::size_t{5000}},
        {"end_time", 1.5},
        {"liquid_drift", 1.2e-15},
        {"bad", std::numeric_limits<double>::quiet_NaN()},
        {"worse", -std::numeric_limits<double>::infinity()},
        {"completed", true},
        {"tenth", 0.1},
    };
    const std::string expected = "{\n"
                                 "  \"case\": \"drum \\\"wet\\\"\\\\\\n\\t\\u0001\",\n"
                                 "  \"steps\": 204800,\n"
                                 "  \"particles\": 5000,\n"
                                 "  \"end_time\": 1.5,\n"
                                 "  \"liquid_drift\": 1.2e-15,\n"
                                 "  \"bad\": null,\n"
                                 "  \"worse\": null,\n"
                                 "  \"completed\": true,\n"
                                 "  \"tenth\": 0.1\n"
                                 "}\n";
    CHECK(format_summary_json(entries) == expected);
    CHECK(format_summary_json({}) == "{}\n");
    CHECK_THROWS_AS(format_summary_json({{"a", 1}, {"a", 2}}), std::invalid_argument);

    const test::TempDir dir;
    write_summary_json(MPI_COMM_SELF, dir.file("summary.json"), entries);
    CHECK(test::read_text_file(dir.file("summary.json")) == expected);
    CHECK_FALSE(std::filesystem::exists(dir.file("summary.json.tmp")));
    CHECK_THROWS_AS(write_summary_json(MPI_COMM_SELF, dir.file("missing/summary.json"), entries), OutputError);
}

TEST_CASE("series.csv has the header and one 17-digit row per call, on disk at once", "[io]")
{
    const test::TempDir dir;
    const std::string path = dir.file("series.csv");
    {
        SeriesWriter series(MPI_COMM_SELF, path, {"time", "kinetic_energy", "bridges"});
        series.write_row({0.0, 0.1, 3});
        // flushed: the row is in the file while the writer is still open
        CHECK(test::read_text_file(path) == "time,kinetic_energy,bridges\n0,0.10000000000000001,3\n");
        series.write_row({0.01, 1.0 / 3.0, 4});
        CHECK_THROWS_AS(series.write_row({1.0}), std::invalid_argument);
    }
    CHECK(test::read_text_file(path) ==
          "time,kinetic_energy,bridges\n0,0.10000000000000001,3\n0.01,0.33333333333333331,4\n");

    {  // append keeps the rows when the header matches
        SeriesWriter again(MPI_COMM_SELF, path, {"time", "kinetic_energy", "bridges"}, SeriesWriter::Mode::Append);
        again.write_row({0.02, 2.0, 5});
    }
    CHECK_THAT(test::read_text_file(path), Contains("0.01,0.33333333333333331,4\n0.02,2,5\n"));
    CHECK_THROWS_AS(SeriesWriter(MPI_COMM_SELF, path, {"time", "other"}, SeriesWriter::Mode::Append), OutputError);
    CHECK_THROWS_AS(SeriesWriter(MPI_COMM_SELF, dir.file("no/dir/series.csv"), {"t"}), OutputError);
}

TEST_CASE("format_duration writes seconds, minutes, hours and days", "[io]")
{
    CHECK(format_duration(0.0) == "0s");
    CHECK(format_duration(45.2) == "45s");
    CHECK(format_duration(192.0) == "3m12s");
    CHECK(format_duration(59.7) == "1m00s");
    CHECK(format_duration(7500.0) == "2h05m");
    CHECK(format_duration(90000.0) == "1d01h");
    CHECK(format_duration(-1.0) == "--");
    CHECK(format_duration(std::numeric_limits<double>::infinity()) == "--");
}

TEST_CASE("The progress line prints at most once per interval, with the rate of the last interval", "[io]")
{
    double wall = 100.0;
    std::ostringstream out;
    ProgressLine progress(0, 2.0, out, [&] { return wall; });

    ProgressSample s;
    s.end_time = 1.5;
    s.time = 0.1;
    s.step = 1000;
    s.imbalance = 1.03;
    s.liquid_drift = 1.2e-15;
    CHECK_FALSE(progress.update(s));  // starts the clock
    wall = 101.0;
    s.step = 1500;
    CHECK_FALSE(progress.update(s));  // too early
    wall = 102.0;
    s.time = 0.3;
    s.step = 3000;
    CHECK(progress.update(s));  // 2000 steps and 0.2 s simulated in 2 s: 1.2 s left -> 12 s
    CHECK(out.str() == "t = 0.300 / 1.500 s  step 3000  1000 steps/s  ETA 12s  imbalance 1.03  liquid drift 1.2e-15\n");

    wall = 103.0;
    CHECK_FALSE(progress.update(s));
    wall = 106.0;
    s.time = 0.5;
    s.step = 15000;
    CHECK(progress.update(s));  // 12000 steps in 4 s
    CHECK_THAT(out.str(), Contains("step 15000  3000 steps/s  ETA 20s"));

    // other ranks stay silent
    std::ostringstream quiet;
    ProgressLine other(1, 0.0, quiet, [&] { return wall; });
    CHECK_FALSE(other.update(s));
    CHECK(quiet.str().empty());
}

TEST_CASE("A short end time gets more decimals in the progress line", "[io]")
{
    ProgressSample s;
    s.time = 0.00512;
    s.end_time = 0.01;
    CHECK_THAT(ProgressLine::format(s, 10.0, 0.001), Contains("t = 0.00512 / 0.01000 s"));
}

TEST_CASE("The output directory is created with its parents and refused when it cannot be", "[io]")
{
    const test::TempDir dir;
    const std::string nested = dir.file("a/b/c");
    prepare_output_dir(nested);
    CHECK(std::filesystem::is_directory(nested));
    CHECK(std::filesystem::is_empty(nested));  // the probe file is gone
    CHECK_NOTHROW(prepare_output_dir(nested));  // existing is fine

    const std::string file = dir.write("plain", "x");
    CHECK_THROWS_WITH(prepare_output_dir(file), Contains("'" + file + "'") && Contains("not a directory"));
    CHECK_THROWS_WITH(prepare_output_dir(file + "/sub"), Contains("'" + file + "/sub'") && Contains("cannot create"));
    CHECK_THROWS_AS(prepare_output_dir(""), CaseError);
}
