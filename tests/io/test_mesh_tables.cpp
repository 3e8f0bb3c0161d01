// The [[mesh]] tables of a case file (issue #17, io/mesh_tables.hpp): material keys defaulting
// to [wall], motions, --set mesh.<k>.<key>, and the one-line refusals naming the key.
#include "io/case_file.hpp"
#include "tests/io/case_text.hpp"
#include "tests/io/temp_dir.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace wetdem;
using namespace wetdem::io;
using Catch::Matchers::Contains;
using test::case_error_of;
using test::load_case_text;

namespace {

const std::string k_two_meshes = R"(scenario = "drum"
[wall]
friction = 0.4
[drum]
analytic_walls = false
[[mesh]]
file = "drum.stl"
motion = "rotate"
axis = [0.0, 2.0, 0.0]
centre = [0.0, 0.0, 0.01]
rpm = 25.0
start_time = 0.125
restitution = 0.5
[[mesh]]
file = "belt.stl"
scale = 0.001
offset = [0.0, 0.0, -0.05]
motion = "translate"
velocity = [0.1, 0.0, 0.0]
)";

}  // namespace

TEST_CASE("[[mesh]] tables are read with the [wall] material as default", "[io][mesh]")
{
    const test::TempDir dir;
    const SimulationSpec s = load_case_text(dir, k_two_meshes);
    REQUIRE(s.meshes.size() == 2);
    CHECK_FALSE(s.drum.analytic_walls);
    const MeshSpec& drum = s.meshes[0];
    CHECK(drum.file == "drum.stl");
    CHECK(drum.motion == MeshMotionKind::Rotate);
    CHECK(drum.axis == Vec3(0.0, 1.0, 0.0));  // normalised
    CHECK(drum.centre == Vec3(0.0, 0.0, 0.01));
    CHECK(drum.rpm == 25.0);
    CHECK(drum.start_time == 0.125);
    CHECK(drum.material.restitution == 0.5);   // its own
    CHECK(drum.material.friction == 0.4);      // [wall]'s
    CHECK(drum.material.youngs_modulus == s.particle.material.youngs_modulus);  // [wall]'s, the particle's
    const MeshSpec& belt = s.meshes[1];
    CHECK(belt.scale == 0.001);
    CHECK(belt.offset == Vec3(0.0, 0.0, -0.05));
    CHECK(belt.motion == MeshMotionKind::Translate);
    CHECK(belt.velocity == Vec3(0.1, 0.0, 0.0));
    CHECK(belt.material.restitution == s.wall.restitution);
    CHECK_FALSE(belt.bridges);

    // --set reaches a table by its index, as pair.<k>.<key>
    const SimulationSpec o = load_case_text(dir, k_two_meshes, {"mesh.0.rpm=45", "mesh.1.file=other.stl", "mesh.1.friction=0.2"});
    CHECK(o.meshes[0].rpm == 45.0);
    CHECK(o.meshes[1].file == "other.stl");
    CHECK(o.meshes[1].material.friction == 0.2);
    CHECK_THAT(case_error_of(k_two_meshes, {"mesh.2.rpm=1"}), Contains("no [[mesh]] table '2'"));
    CHECK_THAT(case_error_of("scenario = \"drum\"\n", {"mesh.0.rpm=1"}), Contains("the case has no [[mesh]] tables"));
}

TEST_CASE("Bad [[mesh]] tables are refused with one line naming the key", "[io][mesh]")
{
    const std::string one = "scenario = \"drum\"\n[[mesh]]\nfile = \"m.stl\"\n";
    CHECK(case_error_of(one) == "(accepted)");
    CHECK_THAT(case_error_of("scenario = \"drum\"\n[[mesh]]\nscale = 2.0\n"), Contains("'mesh[0].file' is missing"));
    CHECK_THAT(case_error_of(one, {"mesh.0.motion=wobble"}),
               Contains("'mesh[0].motion' must be one of \"fixed\", \"rotate\", \"translate\" (got \"wobble\")"));
    CHECK_THAT(case_error_of(one, {"mesh.0.rpm=20"}), Contains("'mesh[0].rpm' is given, but mesh[0].motion = \"fixed\" does not use it"));
    CHECK_THAT(case_error_of(one, {"mesh.0.motion=translate", "mesh.0.axis=[0, 0, 1]"}), Contains("'mesh[0].axis' is given"));
    CHECK_THAT(case_error_of(one, {"mesh.0.motion=rotate", "mesh.0.axis=[0, 0, 0]"}), Contains("'mesh[0].axis' must not be the zero vector"));
    CHECK_THAT(case_error_of(one, {"mesh.0.scale=0"}), Contains("'mesh[0].scale' must be > 0"));
    CHECK_THAT(case_error_of(one, {"mesh.0.frictoin=0.3"}), Contains("unknown key 'mesh[0].frictoin'"));
    CHECK_THAT(case_error_of(one, {"mesh.0.friction=-1"}), Contains("'mesh[0].friction' must be >= 0"));
    CHECK_THAT(case_error_of(one, {"mesh.0.bridges=true"}), Contains("'mesh[0].bridges' = true needs liquid.enabled = true"));
    const test::TempDir dir;
    CHECK(load_case_text(dir, one, {"mesh.0.bridges=true", "liquid.enabled=true"}).meshes[0].bridges);
    CHECK_THAT(case_error_of("scenario = \"drum\"\nmesh = 3\n"), Contains("'mesh' must be an array of tables, written [[mesh]]"));
    // the time step against a mesh of the linear law
    CHECK_THAT(case_error_of(one, {"contact.model=linear", "particle.collision_time=1e-4", "mesh.0.collision_time=1e-6",
                                   "time.dt=1e-6"}),
               Contains("particle-wall collision time 1e-06 s") && Contains("from mesh[0]"));
}
