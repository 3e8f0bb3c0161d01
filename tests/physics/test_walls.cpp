// Wall geometry (planes, drum shell and end plates), the wall builders, and particles driven by
// add_wall_forces: history reset on separation, a sphere carried along by the rotating drum.
#include "physics/hertz_mindlin.hpp"
#include "physics_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <vector>

using namespace wetdem;
using namespace wetdem::physics;
using namespace wetdem::physics::testing;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double k_drum_radius = 0.0605, k_drum_width = 0.022;  // m
const double k_one_rpm = 2.0 * k_pi / 60.0;                      // rad/s
}  // namespace

TEST_CASE("A plane wall reports overlap, normal, contact point and its in-plane velocity", "[physics]")
{
    const Wall w = make_plane_wall(Vec3(0.0, 0.0, 0.1), Vec3(0.0, 0.0, 2.0), Vec3(0.3, 0.0, 0.0));
    const WallContact c = wall_contact(w, Vec3(0.01, 0.02, 0.1 + 1.2e-3), 1.25e-3);
    CHECK(c.touching);
    CHECK_THAT(c.overlap, WithinAbs(0.05e-3, 1e-15));
    CHECK(c.normal == Vec3::UnitZ());
    CHECK_THAT((c.point - Vec3(0.01, 0.02, 0.1)).norm(), WithinAbs(0.0, 1e-15));
    CHECK(c.surface_velocity == Vec3(0.3, 0.0, 0.0));
    CHECK(c.r_eff == 1.25e-3);
    CHECK_FALSE(wall_contact(w, Vec3(0.0, 0.0, 0.1 + 1.3e-3), 1.25e-3).touching);
    CHECK_THROWS_AS(make_plane_wall(Vec3::Zero(), Vec3::UnitZ(), Vec3(0.0, 0.0, 1.0)), std::invalid_argument);
    CHECK_THROWS_AS(make_plane_wall(Vec3::Zero(), Vec3::Zero()), std::invalid_argument);
}

TEST_CASE("The drum shell contact points inwards, uses R* = r R / (R - r) and moves at omega x q", "[physics]")
{
    std::vector<Wall> walls = make_drum_walls(k_drum_radius, k_drum_width);
    REQUIRE(walls.size() == 3);
    CHECK(walls[0].shape == WallShape::cylinder_inside);
    CHECK(walls[1].normal == Vec3::UnitY());
    CHECK(walls[1].point.y() == -0.5 * k_drum_width);
    CHECK(walls[2].normal == -Vec3::UnitY());
    CHECK(walls[2].point.y() == 0.5 * k_drum_width);
    // an axially periodic drum: the same shell, no end plates
    const std::vector<Wall> shell_only = make_drum_walls(k_drum_radius, k_drum_width, /*end_plates=*/false);
    REQUIRE(shell_only.size() == 1);
    CHECK(shell_only[0].shape == WallShape::cylinder_inside);
    CHECK(shell_only[0].radius == k_drum_radius);
    const Vec3 omega(0.0, 2.0, 0.0);
    set_rotation(walls, omega);

    // particle at 45 degrees in the x-z plane, 0.01 mm into the shell
    const double r = 1.25e-3, rho = k_drum_radius - r + 1e-5;
    const Vec3 dir = Vec3(1.0, 0.0, -1.0).normalized();
    const Vec3 x = rho * dir + Vec3(0.0, 0.004, 0.0);
    const WallContact c = wall_contact(walls[0], x, r);
    CHECK(c.touching);
    CHECK_THAT(c.overlap, WithinAbs(1e-5, 1e-14));
    CHECK_THAT((c.normal + dir).norm(), WithinAbs(0.0, 1e-15));
    const Vec3 q = k_drum_radius * dir + Vec3(0.0, 0.004, 0.0);
    CHECK_THAT((c.point - q).norm(), WithinAbs(0.0, 1e-15));
    CHECK_THAT((c.surface_velocity - omega.cross(q)).norm(), WithinAbs(0.0, 1e-15));
    CHECK_THAT(c.surface_velocity.norm(), WithinRel(2.0 * k_drum_radius, 1e-14));
    CHECK_THAT(c.surface_velocity.dot(c.normal), WithinAbs(0.0, 1e-15));
    CHECK_THAT(c.r_eff, WithinRel(r * k_drum_radius / (k_drum_radius - r), 1e-15));
    CHECK_THAT((x - (r - c.overlap) * c.normal - c.point).norm(), WithinAbs(0.0, 1e-15));  // q = x - b_i n

    // end plate y+: a particle 0.1 mm into it, moving with the rotation in its plane
    const WallContact plate = wall_contact(walls[2], Vec3(0.02, 0.5 * k_drum_width - r + 1e-4, 0.0), r);
    CHECK(plate.touching);
    CHECK_THAT(plate.overlap, WithinAbs(1e-4, 1e-15));
    CHECK(plate.normal == -Vec3::UnitY());
    CHECK_THAT((plate.surface_velocity - omega.cross(plate.point)).norm(), WithinAbs(0.0, 1e-15));
    CHECK_THAT(plate.surface_velocity.dot(plate.normal), WithinAbs(0.0, 1e-15));
    CHECK_FALSE(wall_contact(walls[1], Vec3(0.02, 0.0, 0.0), r).touching);
}

TEST_CASE("Box walls are built for non-periodic directions only, in xlo xhi ylo yhi zlo zhi order", "[physics]")
{
    std::array<Vec3, 6> velocities;
    velocities.fill(Vec3::Zero());
    velocities[5] = Vec3(0.1, 0.0, 0.0);  // zhi shears along x
    const std::vector<Wall> walls =
        make_box_walls(Vec3(0.0, 0.0, 0.0), Vec3(1.0, 2.0, 3.0), {true, false, false}, velocities);
    REQUIRE(walls.size() == 4);
    CHECK(walls[0].normal == Vec3::UnitY());
    CHECK(walls[1].normal == -Vec3::UnitY());
    CHECK(walls[1].point.y() == 2.0);
    CHECK(walls[2].normal == Vec3::UnitZ());
    CHECK(walls[3].normal == -Vec3::UnitZ());
    CHECK(walls[3].point.z() == 3.0);
    CHECK(walls[3].velocity == Vec3(0.1, 0.0, 0.0));
    CHECK(make_box_walls(Vec3::Zero(), Vec3::Ones(), {false, false, false}).size() == 6);
    velocities[5] = Vec3(0.0, 0.0, 0.1);  // into the face
    CHECK_THROWS_AS(make_box_walls(Vec3::Zero(), Vec3::Ones(), {false, false, false}, velocities), std::invalid_argument);
    std::vector<Wall> box = make_box_walls(Vec3::Zero(), Vec3::Ones(), {false, false, false});
    CHECK_THROWS_AS(set_rotation(box, Vec3(0.0, 1.0, 0.0)), std::invalid_argument);
}

TEST_CASE("Wall contact history builds up while touching and is reset when the particle leaves", "[physics]")
{
    MiniSim<HertzMindlin> sim;
    sim.wall_params = make_params(glass(0.9), glass(0.9), PairKind::particle_wall);
    sim.walls.push_back(make_plane_wall(Vec3::Zero(), Vec3::UnitZ()));
    sim.walls.push_back(make_plane_wall(Vec3(0.0, 0.0, 1.0), -Vec3::UnitZ()));
    // grazing impact: moving along x and down, spinning, so both springs load
    sim.add_sphere(Vec3(0.0, 0.0, k_radius + 1e-7), Vec3(0.05, 0.0, -0.1), Vec3(10.0, 0.0, 0.0));
    sim.compute_forces();
    bool loaded = false;
    for (int k = 0; k < 400; ++k) {
        sim.step();
        const WallHistory h = sim.wall_contacts.history_of(0, 0);
        if (h.touching && h.tangential_spring.norm() > 0.0) loaded = true;
        CHECK_FALSE(sim.wall_contacts.history_of(0, 1).touching);
    }
    CHECK(loaded);
    REQUIRE(sim.store.x[0].z() > k_radius);  // bounced off
    const WallHistory h = sim.wall_contacts.history_of(0, 0);
    CHECK_FALSE(h.touching);
    CHECK(h.tangential_spring == Vec3::Zero());
    CHECK(h.rolling_spring == Vec3::Zero());
}

TEST_CASE("A sphere resting on the shell of a drum turning at 1 RPM is carried at the wall's speed", "[physics]")
{
    const double mu = 0.3;
    const Vec3 omega(0.0, k_one_rpm, 0.0);
    MiniSim<HertzMindlin> sim;
    sim.walls = make_drum_walls(k_drum_radius, k_drum_width);
    set_rotation(sim.walls, omega);
    sim.gravity = Vec3(0.0, 0.0, -k_gravity);
    const double r_eff = k_radius * k_drum_radius / (k_drum_radius - k_radius);
    const double wall_speed = k_one_rpm * k_drum_radius;  // 6.3 mm/s at the contact point

    SECTION("without rolling resistance its contact point moves with the shell")
    {
        sim.wall_params = make_params(glass(0.9, mu), glass(0.9, mu), PairKind::particle_wall);
        const double delta = hertz_static_overlap(sphere_mass() * k_gravity, r_eff, sim.wall_params.e_eff);
        sim.add_sphere(Vec3(0.0, 0.0, -(k_drum_radius - k_radius + delta)), Vec3::Zero());
        sim.compute_forces();
        double worst = 0.0;
        bool always_touching = true;
        for (int k = 1; k <= 40000; ++k) {  // 0.1 s
            sim.step();
            if (k < 8000) continue;  // after 0.02 s
            const WallContact c = wall_contact(sim.walls[0], sim.store.x[0], k_radius);
            always_touching = always_touching && c.touching;
            const double b = k_radius - c.overlap;
            const Vec3 surface = sim.store.v[0] - b * sim.store.omega[0].cross(c.normal);
            const Vec3 t = (omega.cross(c.point)).normalized();  // direction of the wall's motion
            worst = std::max(worst, std::abs(surface.dot(t) - c.surface_velocity.norm()) / wall_speed);
        }
        INFO("worst relative mismatch of the tangential contact-point velocity: " << worst);
        CHECK(always_touching);
        CHECK(worst < 0.01);
    }
    SECTION("with rolling resistance its centre is carried round with the shell")
    {
        // mu_r holds it while the slope under it is below atan(0.2). The start (shell moving,
        // sphere at rest) excites a rocking of the rolling spring that EPSD2 does not damp
        // (only its coupling to the damped sliding spring does, over ~1 s): the velocity
        // oscillates by ~12 % about the carried one, so the carried motion is checked on
        // averages, which the rocking (amplitude < 1 um) does not affect.
        const double mu_r = 0.2;
        sim.wall_params = make_params(glass(0.9, mu, mu_r), glass(0.9, mu, mu_r), PairKind::particle_wall);
        const double delta = hertz_static_overlap(sphere_mass() * k_gravity, r_eff, sim.wall_params.e_eff);
        sim.add_sphere(Vec3(0.0, 0.0, -(k_drum_radius - k_radius + delta)), Vec3::Zero());
        sim.compute_forces();
        auto polar_angle = [&sim] { return std::atan2(sim.store.x[0].x(), -sim.store.x[0].z()); };
        Vec3 mean_deviation = Vec3::Zero();
        double angle_start = 0.0, carried_speed = 0.0;
        const int n_start = 8000, n_end = 40000;  // average over 0.02 s .. 0.1 s
        for (int k = 1; k <= n_end; ++k) {
            sim.step();
            if (k == n_start) angle_start = polar_angle();
            if (k <= n_start) continue;
            const Vec3 carried = omega.cross(sim.store.x[0]);
            mean_deviation += (sim.store.v[0] - carried) / (n_end - n_start);
            carried_speed = carried.norm();
        }
        const double turned = polar_angle() - angle_start, expected = -k_one_rpm * (n_end - n_start) * sim.dt;
        INFO("turned " << turned << " rad (drum " << expected << " rad); mean velocity deviation "
                       << mean_deviation.norm() / carried_speed << " of the carried speed " << carried_speed << " m/s");
        CHECK_THAT(turned, WithinRel(expected, 0.01));
        CHECK(mean_deviation.norm() < 0.01 * carried_speed);
        CHECK_THAT(carried_speed, WithinRel(k_one_rpm * (k_drum_radius - k_radius), 0.001));
    }
}

TEST_CASE("The wall candidates are the pairs within the margin of a wall and every bridge, however far its particle is",
          "[physics]")
{
    const double margin = 0.5e-3;
    const std::vector<Wall> walls{make_plane_wall(Vec3::Zero(), Vec3::UnitZ()), make_plane_wall(Vec3(0.0, 0.0, 0.01), -Vec3::UnitZ())};
    ParticleStore s;
    s.add_owned(7, Vec3(0.0, 0.0, k_radius + 0.3e-3), Vec3::Zero(), Vec3::Zero(), k_radius, sphere_mass(), sphere_inertia());
    s.add_owned(8, Vec3(0.01, 0.0, k_radius + 0.9e-3), Vec3::Zero(), Vec3::Zero(), k_radius, sphere_mass(), sphere_inertia());
    const std::unordered_map<GlobalId, std::uint32_t> owned{{7, 0}, {8, 1}};
    WallContactStore contacts;
    find_wall_candidates(s, walls, margin, owned, contacts);
    CHECK(contacts.candidates() == std::vector<WallCandidate>{{0, 0}});  // 8 is beyond the margin, both far from the ceiling
    // 8's bridge with the floor, from when it touched: it stays a candidate beyond the margin
    WallHistory bridge;
    bridge.wet = true;
    bridge.share_first = 1e-10;
    contacts.save_engaged(s);
    contacts.adopt({{8, 0, bridge}});
    find_wall_candidates(s, walls, margin, owned, contacts);
    CHECK(contacts.candidates() == std::vector<WallCandidate>{{0, 0}, {1, 0}});
    CHECK(contacts.history_of(1, 0).wet);
    // a touching contact that is beyond the margin at a rebuild is no candidate: it has opened
    contacts.histories()[1] = WallHistory{};
    contacts.histories()[1].touching = true;
    contacts.save_engaged(s);
    find_wall_candidates(s, walls, margin, owned, contacts);
    CHECK(contacts.candidates() == std::vector<WallCandidate>{{0, 0}});
}
