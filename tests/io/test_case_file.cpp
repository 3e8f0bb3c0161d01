#include "io/case_file.hpp"

#include "tests/io/case_text.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

using namespace wetdem;
using namespace wetdem::io;
using Catch::Matchers::Contains;
using test::case_error_of;
using test::k_minimal_case;
using test::load_case_text;
using test::number_text;

namespace {

/// Rayleigh time written out here once more, so that a wrong formula in the loader shows.
double rayleigh_time_of(double r, double rho, double e, double nu)
{
    const double g = e / (2.0 * (1.0 + nu));
    return k_pi * r * std::sqrt(rho / g) / (0.1631 * nu + 0.8766);
}

const char* const k_full_case = R"(
scenario = "box"
gravity = [0.0, -9.81, 0]

[contact]
model = "linear"

[particle]
radius = 2e-3
density = 2600
youngs_modulus = 1e7
poisson_ratio = 0.3
restitution = 0.8
friction = 0.5
rolling_friction = 0.02
stiffness = 2000
tangential_stiffness_ratio = 0.25

[wall]
friction = 0.1

[init]
source = "lattice"
count = 500
fill_fraction = 0.4
packing_fraction = 0.58
lattice_gap = 1e-4
jitter = 2e-5
speed = 0.01
seed = 7

[drum]
radius = 0.1
width = 0.03
rpm = 30
settle_time = 0.2

[box]
lo = [0, 0, 0]
hi = [0.02, 0.03, 0.04]
periodic = [true, false, false]
wall_velocity.zhi = [0.5, 0, 0]

[liquid]
enabled = true
surface_tension = 0.072
contact_angle = 10
beta = 0.5
v_max = 1e-12
v_min = 1e-16
distribution_coefficient = 0.25
initial_film_fraction = 0.01
wall_bridges = true
wall_beta = 0.4
wall_v_max = 2e-12
viscosity = 1e-3
viscous_min_separation = 2e-6

[time]
dt = 1e-6
end_time = 0.25
output_interval = 0.005

[neighbor]
skin = 2e-4

[parallel]
rebalance_threshold = 1.2
audit_interval = 50
force_rebalance_step = 10

[output]
progress_interval = 5
)";

}  // namespace

TEST_CASE("A full case file fills every member of the spec", "[io]")
{
    const test::TempDir dir;
    const SimulationSpec s = load_case_text(dir, k_full_case);
    CHECK(s.scenario == Scenario::Box);
    CHECK(s.contact_model == ContactModel::LinearSpringDashpot);
    CHECK(s.gravity == Vec3(0.0, -9.81, 0.0));
    CHECK(s.particle.radius == 2e-3);
    CHECK(s.particle.density == 2600.0);
    CHECK(s.particle.material.youngs_modulus == 1e7);
    CHECK(s.particle.material.poisson_ratio == 0.3);
    CHECK(s.particle.material.restitution == 0.8);
    CHECK(s.particle.material.friction == 0.5);
    CHECK(s.particle.material.rolling_friction == 0.02);
    CHECK(s.particle.material.stiffness == 2000.0);
    CHECK(s.particle.material.tangential_stiffness_ratio == 0.25);
    CHECK(s.init.source == ParticleSource::Lattice);
    CHECK(s.init.count == 500);
    CHECK(s.init.fill_fraction == 0.4);
    CHECK(s.init.packing_fraction == 0.58);
    CHECK(s.init.lattice_gap == 1e-4);
    CHECK(s.init.jitter == 2e-5);
    CHECK(s.init.speed == 0.01);
    CHECK(s.init.seed == 7u);
    CHECK(s.drum.radius == 0.1);
    CHECK(s.drum.width == 0.03);
    CHECK(s.drum.rpm == 30.0);
    CHECK(s.drum.settle_time == 0.2);
    CHECK(s.box.lo == Vec3(0, 0, 0));
    CHECK(s.box.hi == Vec3(0.02, 0.03, 0.04));
    CHECK(s.box.periodic == std::array<bool, 3>{{true, false, false}});
    CHECK(s.box.wall_velocity[5] == Vec3(0.5, 0, 0));
    CHECK(s.box.wall_velocity[4] == Vec3::Zero());
    CHECK(s.liquid.enabled);
    CHECK(s.liquid.surface_tension == 0.072);
    CHECK(s.liquid.contact_angle_deg == 10.0);
    CHECK(s.liquid.beta == 0.5);
    CHECK(s.liquid.v_max == 1e-12);
    CHECK(s.liquid.v_min == 1e-16);
    CHECK(s.liquid.distribution_coefficient == 0.25);
    CHECK(s.liquid.initial_film_fraction == 0.01);
    CHECK(s.liquid.wall_bridges);
    CHECK(s.liquid.wall_beta == 0.4);
    CHECK(s.liquid.wall_v_max == 2e-12);
    CHECK(s.liquid.viscosity == 1e-3);
    CHECK(s.liquid.viscous_min_separation == 2e-6);
    CHECK(s.time.dt == 1e-6);
    CHECK(s.time.end_time == 0.25);
    CHECK(s.time.output_interval == 0.005);
    CHECK(s.neighbor.skin == 2e-4);
    CHECK(s.parallel.rebalance_threshold == 1.2);
    CHECK(s.parallel.audit_interval == 50);
    CHECK(s.parallel.force_rebalance_step == 10);
    CHECK(s.output.progress_interval == 5.0);
    // [wall] takes the particle's values except where it says otherwise
    CHECK(s.wall.friction == 0.1);
    CHECK(s.wall.restitution == 0.8);
    CHECK(s.wall.youngs_modulus == 1e7);
    CHECK(s.wall.stiffness == 2000.0);
    // provenance
    CHECK_THAT(s.case_text, Contains("force_rebalance_step = 10"));
    CHECK(s.case_dir == std::filesystem::path(dir.path()).lexically_normal().string());
}

TEST_CASE("An empty case file is refused: it holds no keys", "[io]")
{
    CHECK_THAT(case_error_of(""), Contains("case.toml: the case file holds no keys"));
    CHECK_THAT(case_error_of("# comments only\n\n   # and blank lines\n"), Contains("holds no keys"));
    // --set lines do not make an empty file a case (a failed copy under a sweep's overrides)
    CHECK_THAT(case_error_of("", {"drum.rpm=45"}), Contains("holds no keys"));
}

TEST_CASE("A case file with only the scenario gives the documented defaults", "[io]")
{
    const test::TempDir dir;
    const SimulationSpec s = load_case_text(dir, k_minimal_case);
    const SimulationSpec d;
    CHECK(s.scenario == Scenario::Drum);
    CHECK(s.contact_model == ContactModel::HertzMindlin);
    CHECK(s.gravity == Vec3(0.0, 0.0, -9.81));
    CHECK(s.particle.radius == d.particle.radius);
    CHECK(s.particle.material.youngs_modulus == 63e6);
    CHECK(s.init.source == ParticleSource::Lattice);
    CHECK(s.init.seed == 12345u);
    CHECK(s.drum.rpm == 25.0);
    CHECK(s.time.dt == 2.5e-6);
    CHECK(s.time.end_time == 1.5);
    CHECK(s.neighbor.skin == 0.5e-3);
    CHECK(s.parallel.force_rebalance_step == -1);
    CHECK_FALSE(s.liquid.enabled);
    CHECK(s.liquid.contact_angle_deg == 20.0);
    CHECK(s.liquid.viscosity == 0.0);  // no viscous force: the runs of before the key existed
    CHECK(s.wall.friction == s.particle.material.friction);
    CHECK(s.wall.poisson_ratio == s.particle.material.poisson_ratio);
}

TEST_CASE("Integers are accepted where a number is expected", "[io]")
{
    const test::TempDir dir;
    const SimulationSpec s = load_case_text(dir, "[drum]\nrpm = 45\nradius = 1\n");
    CHECK(s.drum.rpm == 45.0);
    CHECK(s.drum.radius == 1.0);
}

TEST_CASE("The wall inherits material keys it does not give, and keeps its own", "[io]")
{
    const test::TempDir dir;
    const SimulationSpec s = load_case_text(dir, "[particle]\nfriction = 0.6\nrestitution = 0.7\n[wall]\nrestitution = 0.5\n");
    CHECK(s.wall.friction == 0.6);
    CHECK(s.wall.restitution == 0.5);
    CHECK(s.particle.material.restitution == 0.7);

    // a wall that sets its own stiffness does not also inherit the particle's collision time
    const SimulationSpec lin = load_case_text(
        dir, "[contact]\nmodel = \"linear\"\n[particle]\ncollision_time = 1e-4\n[wall]\nstiffness = 1e4\n");
    CHECK(lin.wall.stiffness == 1e4);
    CHECK(lin.wall.collision_time == 0.0);
    CHECK(lin.particle.material.collision_time == 1e-4);
}

TEST_CASE("rolling_model defaults to epsd2, parses both laws, and the wall takes the particle's", "[io][rolling]")
{
    const test::TempDir dir;
    const SimulationSpec none = load_case_text(dir, k_minimal_case);
    CHECK(none.particle.material.rolling_model == RollingModel::Epsd2);
    CHECK(none.wall.rolling_model == RollingModel::Epsd2);

    const SimulationSpec torque = load_case_text(dir, "[particle]\nrolling_model = \"constant_torque\"\n");
    CHECK(torque.particle.material.rolling_model == RollingModel::ConstantTorque);
    CHECK(torque.wall.rolling_model == RollingModel::ConstantTorque);  // inherited

    const SimulationSpec own = load_case_text(dir, "[particle]\nrolling_model = \"constant_torque\"\n[wall]\nrolling_model = \"epsd2\"\n");
    CHECK(own.particle.material.rolling_model == RollingModel::ConstantTorque);
    CHECK(own.wall.rolling_model == RollingModel::Epsd2);

    const SimulationSpec wall_only = load_case_text(dir, k_minimal_case, {"wall.rolling_model=constant_torque"});  // bare word
    CHECK(wall_only.particle.material.rolling_model == RollingModel::Epsd2);
    CHECK(wall_only.wall.rolling_model == RollingModel::ConstantTorque);

    CHECK(rolling_model_name(RollingModel::Epsd2) == "epsd2");
    CHECK(rolling_model_name(RollingModel::ConstantTorque) == "constant_torque");
}

TEST_CASE("A bad rolling_model is refused in one line that names the key", "[io][rolling]")
{
    const std::pair<const char*, const char*> refusals[] = {
        {"[particle]\nrolling_model = \"cdt\"\n",
         "case.toml:2: 'particle.rolling_model' must be one of \"epsd2\", \"constant_torque\" (got \"cdt\")"},
        {"[wall]\nrolling_model = 1\n", "case.toml:2: 'wall.rolling_model' must be one of \"epsd2\", \"constant_torque\" (got an integer)"},
        {"[particle]\nroling_model = \"epsd2\"\n", "unknown key 'particle.roling_model' (did you mean 'particle.rolling_model'?)"},
    };
    for (const auto& [text, expected] : refusals) {
        INFO("case text:\n" << text);
        const std::string message = case_error_of(text);
        CHECK_THAT(message, Contains(expected));
        CHECK(message.find('\n') == std::string::npos);
    }
    CHECK_THAT(case_error_of(k_minimal_case, {"particle.rolling_model=spring"}),
               Contains("--set particle.rolling_model=spring: 'particle.rolling_model' must be one of"));
}

TEST_CASE("Every refusal is one line that names the key", "[io]")
{
    struct Refusal {
        const char* text;
        const char* expected;
    };
    const Refusal refusals[] = {
        {"[drum]\nrmp = 30\n", "unknown key 'drum.rmp' (did you mean 'drum.rpm'?)"},
        {"[partcle]\nradius = 1e-3\n", "unknown key 'partcle'"},
        {"[time]\nend = 1\n", "unknown key 'time.end'"},
        {"drum = 3\n", "'drum' must be a table"},
        {"[drum]\nrpm = \"fast\"\n", "'drum.rpm' must be a number"},
        {"[drum]\nrpm = nan\n", "'drum.rpm' must be a finite number"},
        {"[init]\ncount = 10.5\n", "'init.count' must be an integer"},
        {"[init]\ncount = -1\n", "'init.count' must be >= 0"},
        {"[init]\nseed = -3\n", "'init.seed' must be >= 0"},
        {"gravity = [0, 0]\n", "'gravity' must be an array of 3 numbers"},
        {"gravity = [0, 0, \"down\"]\n", "'gravity' must be an array of 3 numbers"},
        {"[box]\nperiodic = [1, 0, 0]\n", "'box.periodic' must be an array of 3 booleans"},
        {"[particle]\nradius = 0\n", "'particle.radius' must be > 0 (got 0)"},
        {"[particle]\nradius = -1e-3\n", "'particle.radius' must be > 0"},
        {"[particle]\ndensity = 0\n", "'particle.density' must be > 0"},
        {"[particle]\nrestitution = 0\n", "'particle.restitution' must be in (0, 1]"},
        {"[particle]\nrestitution = 1.01\n", "'particle.restitution' must be in (0, 1]"},
        {"[wall]\nrestitution = 0\n", "'wall.restitution' must be in (0, 1]"},
        {"[particle]\npoisson_ratio = 0.5\n", "'particle.poisson_ratio' must be in (-1, 0.5)"},
        {"[particle]\npoisson_ratio = -1\n", "'particle.poisson_ratio' must be in (-1, 0.5)"},
        {"[particle]\nfriction = -0.1\n", "'particle.friction' must be >= 0"},
        {"[wall]\nfriction = -0.1\n", "'wall.friction' must be >= 0"},
        {"[particle]\nyoungs_modulus = 0\n", "'particle.youngs_modulus' must be > 0"},
        {"[time]\ndt = 0\n", "'time.dt' must be > 0"},
        {"[time]\nend_time = -1\n", "'time.end_time' must be >= 0"},
        {"[neighbor]\nskin = 0\n", "'neighbor.skin' must be > 0"},
        {"[box]\nlo = [0, 0, 0]\nhi = [1, 1, 0]\n", "'box.hi' must be greater than 'box.lo'"},
        {"[box]\nwall_velocity.xlo = [1, 0, 0]\n", "'box.wall_velocity.xlo' must lie in the wall's plane"},
        {"[box]\nperiodic = [true, false, false]\nwall_velocity.xhi = [0, 1, 0]\n", "'box.wall_velocity.xhi' is given, but the box is periodic in x"},
        {"[init]\nfill_fraction = 1\n", "'init.fill_fraction' must be in (0, 1)"},
        {"[init]\nfill_fraction = 0\n", "'init.fill_fraction' must be in (0, 1)"},
        {"[contact]\nmodel = \"hertz\"\n", "'contact.model' must be one of \"hertz_mindlin\", \"linear\" (got \"hertz\")"},
        {"scenario = \"silo\"\n", "'scenario' must be one of \"drum\", \"box\""},
        {"[init]\nsource = \"file\"\n", "'init.source' must be one of \"lattice\", \"csv\""},
        {"[init]\nsource = \"csv\"\n", "init.source = \"csv\" needs 'init.csv_file'"},
        {"[init]\nsource = \"csv\"\ncsv_file = \"nowhere.csv\"\n", "'init.csv_file': cannot open"},
        {"[contact]\nmodel = \"linear\"\n", "needs 'particle.stiffness' > 0 or 'particle.collision_time' > 0"},
        {"[contact]\nmodel = \"linear\"\n[particle]\nstiffness = 1e4\ncollision_time = 1e-4\n", "takes one of 'particle.stiffness' and 'particle.collision_time', not both"},
        {"[liquid]\nenabled = 1\n", "'liquid.enabled' must be true or false"},
        {"[drum]\nperiodic_axis = \"yes\"\n", "'drum.periodic_axis' must be true or false"},
        {"[drum]\nperiodic_axis = [true]\n", "'drum.periodic_axis' must be true or false"},
        {"[liquid]\ncontact_angle = 90\n", "'liquid.contact_angle' must be in [0, 90)"},
        {"[liquid]\ndistribution_coefficient = 1.5\n", "'liquid.distribution_coefficient' must be in [0, 1]"},
        {"[liquid]\nbeta = 0\n", "'liquid.beta' must be > 0"},
        {"[liquid]\nsurface_tension = -0.07\n", "'liquid.surface_tension' must be >= 0"},
        {"[liquid]\nviscosity = -1e-3\n", "'liquid.viscosity' must be >= 0 (got -0.001)"},
        {"[liquid]\nviscosity = \"water\"\n", "'liquid.viscosity' must be a number"},
        {"[liquid]\nviscosity = 1e-3\n", "'liquid.viscosity' = 0.001 Pa s needs 'liquid.viscous_min_separation' > 0"},
        {"[liquid]\nviscosity = 1e-3\nviscous_min_separation = 0\n", "'liquid.viscous_min_separation' must be > 0 (got 0)"},
        {"[liquid]\nviscous_min_separation = -1e-6\n", "'liquid.viscous_min_separation' must be > 0"},
        {"[liquid]\nviscous_min_separation = [1e-6]\n", "'liquid.viscous_min_separation' must be a number"},
        {"[parallel]\naudit_interval = 0\n", "'parallel.audit_interval' must be >= 1"},
        {"[time]\noutput_interval = 0\n", "'time.output_interval' must be > 0"},
    };
    for (const Refusal& r : refusals) {
        INFO("case text:\n" << r.text);
        const std::string message = case_error_of(r.text);
        CHECK_THAT(message, Contains(r.expected));
        CHECK(message.find('\n') == std::string::npos);
    }
}

TEST_CASE("An unknown key is reported with the file and its line", "[io]")
{
    const std::string message = case_error_of("[drum]\nrpm = 30\nrmp = 3\n");
    CHECK_THAT(message, Contains("case.toml:3: unknown key 'drum.rmp'"));
}

TEST_CASE("A TOML syntax error gives its line number", "[io]")
{
    const std::string message = case_error_of("scenario = \"drum\"\n[drum]\nrpm = 4x5\n");
    CHECK_THAT(message, Contains("case.toml:3: TOML syntax error"));
    CHECK(message.find('\n') == std::string::npos);
}

TEST_CASE("A missing case file is refused with its name", "[io]")
{
    const test::TempDir dir;
    const std::string path = dir.file("absent.toml");
    CHECK_THROWS_WITH(load_case(path, {}), Contains(path) && Contains("not found"));
    CHECK_THROWS_AS(load_case(path, {}), CaseError);
}

TEST_CASE("--set overrides values of the file and is validated like them", "[io]")
{
    const test::TempDir dir;
    const std::string path = dir.write("case.toml", "[drum]\nrpm = 30\n");
    const SimulationSpec s = load_case(path, {"drum.rpm=45", "box.periodic=[true,false,false]", "contact.model=\"linear\"",
                                              "particle.stiffness=1e4", "init.seed=99", "drum.periodic_axis=true"});
    CHECK(s.drum.rpm == 45.0);
    CHECK(s.drum.periodic_axis);
    CHECK_FALSE(load_case(path, {}).drum.periodic_axis);  // the default: end plates
    CHECK(s.box.periodic == std::array<bool, 3>{{true, false, false}});
    CHECK(s.contact_model == ContactModel::LinearSpringDashpot);
    CHECK(s.particle.material.stiffness == 1e4);
    CHECK(s.init.seed == 99u);
    CHECK_THAT(s.case_text, Contains("rpm = 30\n# --set drum.rpm=45\n"));
    CHECK_THAT(s.case_text, Contains("# --set init.seed=99\n"));

    // string keys take bare words, and tables that the file lacks are created
    const SimulationSpec bare = load_case(path, {"contact.model=linear", "particle.collision_time=1e-4", "scenario=box"});
    CHECK(bare.contact_model == ContactModel::LinearSpringDashpot);
    CHECK(bare.scenario == Scenario::Box);
    CHECK(bare.particle.material.collision_time == 1e-4);

    CHECK(load_case(path, {"liquid.enabled=true"}).liquid.enabled);
    CHECK_FALSE(load_case(path, {"liquid.enabled=false"}).liquid.enabled);

    // the last of two overrides of one key wins
    CHECK(load_case(path, {"drum.rpm=1", "drum.rpm=2"}).drum.rpm == 2.0);
}

TEST_CASE("--set refuses unknown keys, bad values and malformed text, naming the override", "[io]")
{
    CHECK_THAT(case_error_of(k_minimal_case, {"drum.rmp=3"}), Contains("--set drum.rmp=3: unknown key 'drum.rmp'"));
    CHECK_THAT(case_error_of(k_minimal_case, {"nosuch.key=3"}), Contains("unknown key 'nosuch'") && Contains("--set nosuch.key=3"));
    CHECK_THAT(case_error_of(k_minimal_case, {"drum.rpm=abc"}), Contains("--set drum.rpm=abc: 'drum.rpm' must be a number"));
    CHECK_THAT(case_error_of(k_minimal_case, {"particle.radius=-2"}), Contains("'particle.radius' must be > 0"));
    CHECK_THAT(case_error_of(k_minimal_case, {"contact.model=hertz"}), Contains("'contact.model' must be one of"));
    CHECK_THAT(case_error_of(k_minimal_case, {"drum.rpm"}), Contains("--set drum.rpm: expected key=value"));
    CHECK_THAT(case_error_of(k_minimal_case, {"=3"}), Contains("expected key=value"));
    CHECK_THAT(case_error_of(k_minimal_case, {"drum.rpm.x=3"}), Contains("'drum.rpm' is not a table"));
    CHECK_THAT(case_error_of(k_minimal_case, {"drum.rpm=1\n[x]"}), Contains("'drum.rpm' must be a number"));
}

TEST_CASE("The Hertz-Mindlin time step is limited by the Rayleigh time", "[io]")
{
    const test::TempDir dir;
    const SimulationSpec defaults = load_case_text(dir, k_minimal_case);
    const double t_r = rayleigh_time_of(1.25e-3, 2500.0, 63e6, 0.21);
    CHECK(rayleigh_time(defaults.particle) == Approx(t_r).epsilon(1e-14));

    const std::string too_big = "time.dt=" + number_text(0.5 * t_r);
    const std::string message = case_error_of(k_minimal_case, {too_big});
    CHECK_THAT(message, Contains("'time.dt'") && Contains("Rayleigh time") && Contains("0.2 x"));
    CHECK_THAT(message, Contains("4.22"));  // T_R = 4.22e-05 s is quoted

    const SimulationSpec ok = load_case_text(dir, k_minimal_case, {"time.dt=" + number_text(0.06 * t_r)});
    CHECK(ok.time.dt == Approx(0.06 * t_r).epsilon(1e-5));

    // a larger particle has a longer Rayleigh time, so the same step becomes acceptable
    CHECK_NOTHROW(load_case_text(dir, k_minimal_case, {too_big, "particle.radius=5e-3"}));
}

TEST_CASE("The linear law's time step is limited by the collision time", "[io]")
{
    const test::TempDir dir;
    const double k_n = 1e4;
    const double m = 2500.0 * 4.0 / 3.0 * k_pi * std::pow(1.25e-3, 3);
    const double t_c = k_pi * std::sqrt(0.5 * m / k_n);
    const std::vector<std::string> linear = {"contact.model=linear", "particle.stiffness=1e4"};

    const SimulationSpec s = load_case_text(dir, k_minimal_case, linear);
    CHECK(linear_collision_time(s.particle) == Approx(t_c).epsilon(1e-14));

    auto with_dt = [&](double dt) {
        auto o = linear;
        o.push_back("time.dt=" + number_text(dt));
        return o;
    };
    CHECK_THAT(case_error_of(k_minimal_case, with_dt(0.5 * t_c)), Contains("'time.dt'") && Contains("collision time"));
    CHECK_NOTHROW(load_case_text(dir, k_minimal_case, with_dt(0.06 * t_c)));

    // a given collision time is used as it is
    CHECK_THAT(case_error_of(k_minimal_case, {"contact.model=linear", "particle.collision_time=1e-5", "time.dt=4e-6"}),
               Contains("collision time 1e-05 s"));
    CHECK_NOTHROW(load_case_text(dir, k_minimal_case, {"contact.model=linear", "particle.collision_time=1e-5", "time.dt=1e-6"}));
}

TEST_CASE("Every key of the table is accepted by the loader", "[io]")
{
    const std::vector<std::string> keys = case_keys();
    CHECK(std::set<std::string>(keys.begin(), keys.end()).size() == keys.size());
    CHECK(keys.size() == 84);  // 62 + output.snapshot_interval, output.checkpoint_interval (#4) + 5 observables.* (#5)
                               // + particle.rolling_model, wall.rolling_model (#12) + 8 init radius keys (#16)
                               // + drum.periodic_axis (#16) + liquid.viscosity, liquid.viscous_min_separation (#16)
                               // + init.species_fraction_basis (#16; the keys of [[species]] and [[pair]]
                               // tables are in io/species_tables.cpp) + drum.analytic_walls (#17; the keys of
                               // [[mesh]] tables, 20, are in io/mesh_tables.cpp)
    for (const char* k : {"time.dt", "drum.rpm", "box.wall_velocity.zhi", "wall.collision_time", "init.csv_file", "liquid.wall_v_max",
                          "init.radius_distribution", "init.radii", "drum.periodic_axis", "liquid.viscosity",
                          "liquid.viscous_min_separation"})
        CHECK(std::find(keys.begin(), keys.end(), k) != keys.end());
}

TEST_CASE("A csv source resolves its file next to the case file", "[io]")
{
    const test::TempDir dir;
    dir.write("p.csv", "id,x,y,z,vx,vy,vz,wx,wy,wz,radius\n");
    const SimulationSpec s = load_case_text(dir, "[init]\nsource = \"csv\"\ncsv_file = \"p.csv\"\n");
    CHECK(s.init.source == ParticleSource::Csv);
    CHECK(resolve_case_path(s, s.init.csv_file) == (std::filesystem::path(dir.path()) / "p.csv").lexically_normal().string());
    CHECK(resolve_case_path(s, "/abs/q.csv") == "/abs/q.csv");
}
