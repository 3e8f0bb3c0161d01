// Initial particles that overlap more than drivers::k_max_initial_overlap of the smaller radius
// are refused at load, naming both ids and the overlap (issue #13); real beds load.
#include "drivers/scenario.hpp"
#include "io/case_file.hpp"

#include "tests/io/temp_dir.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <string>

using namespace wetdem;
using Catch::Matchers::Contains;

namespace {

const char* const k_case = WETDEM_SOURCE_DIR "/tests/cli/drum_spun.toml";

/// Two beads of radius r on the x axis, overlapping by `fraction` of r, with ids 12 and 3.
std::string pair_csv(double fraction)
{
    const double r = 1.25e-3;
    char text[256];
    std::snprintf(text, sizeof text,
                  "id,x,y,z,vx,vy,vz,wx,wy,wz,radius\n12,0,0,-0.05,0,0,0,0,0,0,%.17g\n3,%.17g,0,-0.05,0,0,0,0,0,0,%.17g\n", r,
                  (2.0 - fraction) * r, r);
    return text;
}

std::string load_error(const std::string& csv_path)
{
    try {
        (void)drivers::make_initial_particles(io::load_case(k_case, {"init.csv_file=" + csv_path}));
    } catch (const io::CaseError& e) {
        return e.what();
    }
    return "(accepted)";
}

}  // namespace

TEST_CASE("The spun-up drum bed loads: its overlaps lie below the refusal threshold", "[drivers]")
{
    const auto particles = drivers::make_initial_particles(io::load_case(k_case, {}));
    CHECK(particles.size() == 6494);
}

TEST_CASE("Two beads overlapping above the threshold are refused naming both ids and the overlap", "[drivers]")
{
    const test::TempDir dir;
    REQUIRE(drivers::k_max_initial_overlap == 0.05);
    CHECK(load_error(dir.write("below.csv", pair_csv(0.045))) == "(accepted)");
    const std::string above = load_error(dir.write("above.csv", pair_csv(0.06)));
    CHECK_THAT(above, Contains("particles 3 and 12 overlap by 7.5e-05 m = 6 % of the smaller radius") &&
                          Contains("above 5 % are refused"));
    // unequal radii: the fraction is of the smaller one (0.5 mm overlap of a 1 mm and a 5 mm bead: 50 %)
    const std::string unequal = load_error(dir.write(
        "unequal.csv", "id,x,y,z,vx,vy,vz,wx,wy,wz,radius\n1,0,0,-0.04,0,0,0,0,0,0,5e-3\n2,0.0055,0,-0.04,0,0,0,0,0,0,1e-3\n"));
    CHECK_THAT(unequal, Contains("particles 1 and 2 overlap by 0.0005 m = 50 %"));
}
