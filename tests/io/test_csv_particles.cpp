#include "io/csv_particles.hpp"

#include "tests/io/temp_dir.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace wetdem;
using namespace wetdem::io;
using Catch::Matchers::Contains;

namespace {

/// The CaseError text of reading `text` as a particle file, or "(accepted)".
std::string csv_error(const std::string& text, std::string* path_out = nullptr)
{
    const test::TempDir dir;
    const std::string path = dir.write("p.csv", text);
    if (path_out != nullptr) *path_out = path;
    try {
        read_particle_csv(path);
    } catch (const CaseError& e) {
        return e.what();
    }
    return "(accepted)";
}

const std::string k_header = "id,x,y,z,vx,vy,vz,wx,wy,wz,radius\n";

}  // namespace

TEST_CASE("Particle CSV columns may come in any order, with extra columns and a film column", "[io]")
{
    const test::TempDir dir;
    const std::string path = dir.write("p.csv",
                                       "# written by hand\n"
                                       "radius, colour ,wz,wy,wx,vz,vy,vx,z,y,x,id,film\n"
                                       "1e-3,red,9,8,7,6,5,4,3,2,1,17,2.5e-12\n"
                                       "\n"
                                       "0.5e-3,blue,-0,0,0,0,0,0,0.1,0.2,0.3,3,0\r\n");
    const std::vector<ParticleRecord> p = read_particle_csv(path);
    REQUIRE(p.size() == 2);
    CHECK(p[0].id == 17u);
    CHECK(p[0].x == Vec3(1, 2, 3));
    CHECK(p[0].v == Vec3(4, 5, 6));
    CHECK(p[0].omega == Vec3(7, 8, 9));
    CHECK(p[0].radius == 1e-3);
    CHECK(p[0].has_film);
    CHECK(p[0].film == 2.5e-12);
    CHECK(p[1].id == 3u);
    CHECK(p[1].x == Vec3(0.3, 0.2, 0.1));
    CHECK(p[1].radius == 0.5e-3);
    CHECK(p[1].film == 0.0);
    CHECK(std::signbit(p[1].omega.z()));
}

TEST_CASE("A particle CSV without a film column reads with zero film", "[io]")
{
    const test::TempDir dir;
    const std::string path = dir.write("p.csv", k_header + "0,1,2,3,0,0,0,0,0,0,0.001\n18446744073709551615,0,0,0,0,0,0,0,0,0,1\n");
    const std::vector<ParticleRecord> p = read_particle_csv(path);
    REQUIRE(p.size() == 2);
    CHECK_FALSE(p[0].has_film);
    CHECK(p[0].film == 0.0);
    CHECK(p[0].id == 0u);
    CHECK(p[1].id == 18446744073709551615ull);  // the whole uint64 range
}

TEST_CASE("Particle CSV errors name the file, the line and the column", "[io]")
{
    std::string path;
    const std::string missing = csv_error("id,x,y,z,vy,vz,wx,wy,wz,radius\n", &path);
    CHECK_THAT(missing, Contains(path + ":1: missing column 'vx'"));

    CHECK_THAT(csv_error(k_header + "1,0,0,0,0,0,0,0,0,0,1e-3\n2,0,abc,0,0,0,0,0,0,0,1e-3\n"),
               Contains("p.csv:3: column 3 (y): 'abc' is not a number"));
    CHECK_THAT(csv_error(k_header + "1,0,0,0,0,0,0,0,0,0,0\n"), Contains("p.csv:2: column 11 (radius): radius must be > 0"));
    CHECK_THAT(csv_error(k_header + "1,0,0,0,0,0,0,0,0,0,-1e-3\n"), Contains("radius must be > 0 (got -1e-3)"));
    CHECK_THAT(csv_error(k_header + "5,0,0,0,0,0,0,0,0,0,1e-3\n6,0,0,0,0,0,0,0,0,0,1e-3\n5,1,0,0,0,0,0,0,0,0,1e-3\n"),
               Contains("p.csv:4: column 1 (id): duplicate id 5 (first on line 2)"));
    CHECK_THAT(csv_error(k_header + "-4,0,0,0,0,0,0,0,0,0,1e-3\n"), Contains("p.csv:2: column 1 (id): negative id -4"));
    CHECK_THAT(csv_error(k_header + "1.5,0,0,0,0,0,0,0,0,0,1e-3\n"), Contains("column 1 (id): '1.5' is not a non-negative integer id"));
    CHECK_THAT(csv_error(k_header + "1,0,0,0,0,0,0,0,0,1e-3\n"), Contains("p.csv:2: expected 11 fields as in the header, found 10"));
    CHECK_THAT(csv_error(k_header + "1,0,0,inf,0,0,0,0,0,0,1e-3\n"), Contains("column 4 (z): 'inf' is not a finite number"));
    CHECK_THAT(csv_error(k_header + "1,0,0,,0,0,0,0,0,0,1e-3\n"), Contains("column 4 (z): '' is not a number"));
    CHECK_THAT(csv_error("id,x,y,z,vx,vy,vz,wx,wy,wz,radius,film\n1,0,0,0,0,0,0,0,0,0,1e-3,-1\n"),
               Contains("column 12 (film): film must be >= 0"));
    CHECK_THAT(csv_error("id,x,x,y,z,vx,vy,vz,wx,wy,wz,radius\n"), Contains("p.csv:1: duplicate column 'x'"));
    CHECK_THAT(csv_error(""), Contains("no header line"));

    const test::TempDir dir;
    CHECK_THROWS_WITH(read_particle_csv(dir.file("none.csv")), Contains("none.csv: cannot open"));
}

TEST_CASE("A particle CSV with a liquid column starts each particle with that liquid as its film", "[io]")
{
    const test::TempDir dir;
    // final.csv's layout: film alone, then film + bridge shares
    const std::string path = dir.write("final.csv", "id,x,y,z,vx,vy,vz,wx,wy,wz,radius,film,liquid\n"
                                                    "1,0,0,0,0,0,0,0,0,0,1e-3,1e-12,3.5e-12\n"
                                                    "2,0,0,0,0,0,0,0,0,0,1e-3,0,2e-12\n");
    const std::vector<ParticleRecord> p = read_particle_csv(path);
    REQUIRE(p.size() == 2);
    CHECK(p[0].has_film);
    CHECK(p[0].film == 3.5e-12);
    CHECK(p[1].film == 2e-12);
    // a liquid column alone is enough; a negative one is refused naming it
    CHECK(csv_error(k_header.substr(0, k_header.size() - 1) + ",liquid\n1,0,0,0,0,0,0,0,0,0,1e-3,0\n") == "(accepted)");
    CHECK_THAT(csv_error("id,x,y,z,vx,vy,vz,wx,wy,wz,radius,film,liquid\n1,0,0,0,0,0,0,0,0,0,1e-3,0,-1e-12\n"),
               Contains("column 13 (liquid): liquid must be >= 0"));
}

TEST_CASE("A particle CSV with a header and no rows is refused: no particles", "[io]")
{
    CHECK_THAT(csv_error(k_header), Contains("p.csv: no particles"));
    CHECK_THAT(csv_error("# a comment\n" + k_header + "\n# only comments below\n\n"), Contains("no particles"));
}
