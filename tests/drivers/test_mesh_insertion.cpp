// Lattice insertion with mesh walls (issue #17 item 5): in the lifter drum
// (drivers/cases/drum_lifters.toml, drum_lifters.stl: 6 radial bars 10 mm high and 4 mm thick,
// scripts/make_drum_stl) no bead starts inside a lifter's bar, whose inside is wider than a
// bead (4 mm against 2.5 mm), so that only the test "does the mesh hide the site from the drum's
// axis" leaves those sites out; and the segment-triangle test behind it.
#include "drivers/mesh_walls.hpp"
#include "drivers/scenario.hpp"
#include "io/case_file.hpp"
#include "physics/segment_triangle.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace wetdem;

TEST_CASE("A segment crosses a triangle only through its inside, between its ends", "[physics][mesh]")
{
    const Vec3 p0(0, 0, 0), p1(1, 0, 0), p2(0, 1, 0);
    CHECK(physics::segment_crosses_triangle(Vec3(0.2, 0.2, -1), Vec3(0.2, 0.2, 1), p0, p1, p2));
    CHECK(physics::segment_crosses_triangle(Vec3(0.2, 0.2, 1), Vec3(0.2, 0.2, -1), p0, p1, p2));  // either way
    CHECK_FALSE(physics::segment_crosses_triangle(Vec3(0.6, 0.6, -1), Vec3(0.6, 0.6, 1), p0, p1, p2));  // beside it
    CHECK_FALSE(physics::segment_crosses_triangle(Vec3(0.2, 0.2, 0.5), Vec3(0.2, 0.2, 1), p0, p1, p2));  // short of it
    CHECK_FALSE(physics::segment_crosses_triangle(Vec3(-1, 0.2, 0), Vec3(1, 0.2, 0), p0, p1, p2));  // in its plane
}

TEST_CASE("No bead of the lifter drum's lattice starts inside a lifter", "[drivers][mesh]")
{
    const io::SimulationSpec spec = io::load_case(WETDEM_SOURCE_DIR "/drivers/cases/drum_lifters.toml", {});
    const std::vector<io::ParticleRecord> beads = drivers::make_initial_particles(spec);
    REQUIRE(beads.size() > 6000);
    // the bars of scripts/make_drum_stl --lifters 6: bar k along the angle 2 pi k / 6 about y, from
    // R - 10 mm out through the shell, 4 mm thick
    const double R = spec.drum.radius, top = R - 0.010, half = 0.002;
    int inside = 0;
    for (const io::ParticleRecord& p : beads)
        for (int k = 0; k < 6; ++k) {
            const double a = 2.0 * k_pi * k / 6.0;
            const double radial = p.x.x() * std::cos(a) + p.x.z() * std::sin(a);
            const double across = -p.x.x() * std::sin(a) + p.x.z() * std::cos(a);
            if (radial > top && std::abs(across) < half) ++inside;
        }
    CHECK(inside == 0);
    // and the test that leaves them out: a point inside bar 0 is hidden from the axis, one beside it is not
    const std::vector<physics::MeshWall> meshes = drivers::make_mesh_walls(spec, 2e-3);
    CHECK(drivers::hidden_by_mesh(meshes, Vec3(0, 0.003, 0), Vec3(R - 0.004, 0.003, 0.0), 0.0));
    CHECK_FALSE(drivers::hidden_by_mesh(meshes, Vec3(0, 0.003, 0), Vec3(R - 0.004, 0.003, 0.004), 0.0));
}
