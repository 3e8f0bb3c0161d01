// Mesh walls (issue #17 item 2): a flat mesh acts as the analytic plane (impacts, sliding and
// rolling across its edges, a moving belt), a sphere comes to rest in the vertex of a triangulated
// bowl, and the binning finds every triangle within reach.
#include "mesh_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace wetdem;
using namespace wetdem::physics;
using namespace wetdem::physics::testing;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

/// A cone opening upwards with its apex at the origin: n triangles, rim radius 1 cm at height
/// `rise`.
TriangleSoup cone(int n, double rise)
{
    TriangleSoup soup;
    for (int k = 0; k < n; ++k) {
        const double a0 = 2.0 * k_pi * k / n, a1 = 2.0 * k_pi * (k + 1) / n;
        soup.push_back({Vec3::Zero(), Vec3(0.01 * std::cos(a0), 0.01 * std::sin(a0), rise),
                        Vec3(0.01 * std::cos(a1), 0.01 * std::sin(a1), rise)});
    }
    return soup;
}

MeshWall fixed_mesh(const TriangleSoup& soup, const MeshMotion& motion = {})
{
    return MeshWall(build_triangle_mesh(soup, 0.0), motion, 2.0 * k_radius);
}

}  // namespace

TEST_CASE("A flat mesh wall rebounds a sphere as the analytic plane does", "[physics][mesh]")
{
    for (double e : {0.5, 0.9}) {
        const auto p = make_params(glass(e), glass(e), PairKind::particle_wall);
        MiniSim<HertzMindlin> plane;
        plane.wall_params = p;
        plane.walls.push_back(make_plane_wall(Vec3::Zero(), Vec3::UnitZ()));
        MeshSim mesh;
        mesh.params = p;
        mesh.meshes.push_back(fixed_mesh(flat_grid(0.01, 8)));
        // straight down onto a vertex shared by six triangles, then onto an edge, then inside a face
        for (const Vec3& where : {Vec3(0.0, 0.0, 0.0), Vec3(0.00125, 0.0, 0.0), Vec3(0.0031, 0.0017, 0.0)}) {
            plane.store = ParticleStore{};
            mesh.store = ParticleStore{};
            mesh.contacts = MeshContacts{};
            const Vec3 x0 = where + Vec3(0.0, 0.0, k_radius + 1e-5);
            plane.add_sphere(x0, Vec3(0.0, 0.0, -0.3));
            mesh.store.add_owned(0, x0, Vec3(0.0, 0.0, -0.3), Vec3::Zero(), k_radius, sphere_mass(), sphere_inertia());
            plane.compute_forces();
            mesh.compute_forces();
            double max_gap = 0.0, peak = 0.0;
            for (int k = 0; k < 4000; ++k) {
                plane.step();
                mesh.step();
                max_gap = std::max(max_gap, (plane.store.force[0] - mesh.store.force[0]).norm());
                peak = std::max(peak, plane.store.force[0].norm());
            }
            INFO("e = " << e << " at " << where.transpose());
            CHECK(mesh.store.v[0].z() > 0.0);
            CHECK_THAT(mesh.store.v[0].z() / 0.3, WithinRel(plane.store.v[0].z() / 0.3, 1e-9));
            CHECK(peak > 0.0);
            CHECK(max_gap < 1e-9 * peak);
        }
    }
}

TEST_CASE("A sphere sliding and rolling over the edges of a flat mesh feels the plane's forces: no bump, "
          "its springs carried across",
          "[physics][mesh]")
{
    // thrown along a diagonal with backspin: it slides, then rolls; it crosses dozens of edges
    // and vertices; the mesh's force stays within 1e-9 of the plane's at every step
    MiniSim<HertzMindlin> plane;
    plane.gravity = Vec3(0.0, 0.0, -k_gravity);
    plane.wall_params = make_params(glass(0.5), glass(0.5, 0.3, 0.01), PairKind::particle_wall);
    plane.walls.push_back(make_plane_wall(Vec3::Zero(), Vec3::UnitZ()));
    MeshSim mesh;
    mesh.gravity = plane.gravity;
    mesh.params = plane.wall_params;
    mesh.meshes.push_back(fixed_mesh(flat_grid(0.05, 40)));
    // started at its static overlap under its weight, so that it never leaves the surface
    const double sag = hertz_static_overlap(sphere_mass() * k_gravity, k_radius, plane.wall_params.e_eff);
    const Vec3 x0(-0.015, -0.011, k_radius - sag), v0(0.4, 0.3, 0.0), w0(30.0, -40.0, 0.0);
    plane.add_sphere(x0, v0, w0);
    mesh.store.add_owned(0, x0, v0, w0, k_radius, sphere_mass(), sphere_inertia());
    plane.compute_forces();
    mesh.compute_forces();
    const double weight = sphere_mass() * k_gravity;
    double worst = 0.0, worst_spring = 0.0;
    for (int k = 0; k < 30000; ++k) {
        plane.step();
        mesh.step();
        worst = std::max(worst, (plane.store.force[0] - mesh.store.force[0]).norm() / weight);
        const MeshSlots* slots = mesh.contacts.slots_of(0);
        REQUIRE(slots != nullptr);
        REQUIRE(slots->size() == 1);  // one contact throughout, however many triangles are near
        REQUIRE((*slots)[0].mesh == 0);
        worst_spring = std::max(worst_spring, ((*slots)[0].history.tangential_spring -
                                               plane.wall_contacts.history_of(0, 0).tangential_spring).norm());
    }
    INFO("travelled to " << mesh.store.x[0].transpose());
    CHECK(mesh.store.x[0].x() > 0.0);  // it did cross the middle of the mesh
    CHECK(worst < 1e-9);
    CHECK(worst_spring < 1e-13);  // springs of ~1e-6 m
    CHECK((mesh.store.v[0] - plane.store.v[0]).norm() < 1e-9);
}

TEST_CASE("A sphere on a moving flat mesh is carried as by the moving analytic plane", "[physics][mesh]")
{
    const Vec3 belt(0.2, 0.0, 0.0);
    MiniSim<HertzMindlin> plane;
    plane.gravity = Vec3(0.0, 0.0, -k_gravity);
    plane.wall_params = make_params(glass(0.5), glass(0.5), PairKind::particle_wall);
    plane.walls.push_back(make_plane_wall(Vec3::Zero(), Vec3::UnitZ(), belt));
    MeshSim mesh;
    mesh.gravity = plane.gravity;
    mesh.params = plane.wall_params;
    MeshMotion motion;
    motion.velocity = belt;
    mesh.meshes.push_back(fixed_mesh(flat_grid(0.05, 10), motion));
    const double sag = hertz_static_overlap(sphere_mass() * k_gravity, k_radius, plane.wall_params.e_eff);
    const Vec3 x0(0.0, 0.0, k_radius - sag);
    plane.add_sphere(x0, Vec3::Zero());
    mesh.store.add_owned(0, x0, Vec3::Zero(), Vec3::Zero(), k_radius, sphere_mass(), sphere_inertia());
    plane.compute_forces();
    mesh.compute_forces();
    for (int k = 0; k < 20000; ++k) {
        plane.step();
        mesh.step();
    }
    // rolling without slipping on the belt: v = (2/7) u (angular momentum about the contact point)
    CHECK_THAT(plane.store.v[0].x(), WithinRel(2.0 / 7.0 * belt.x(), 1e-3));
    CHECK_THAT(mesh.store.v[0].x(), WithinRel(plane.store.v[0].x(), 1e-9));
    CHECK((mesh.store.omega[0] - plane.store.omega[0]).norm() < 1e-6);
}

TEST_CASE("A sphere comes to rest in the vertex of a triangulated bowl", "[physics][mesh]")
{
    MeshSim bowl;
    bowl.gravity = Vec3(0.0, 0.0, -k_gravity);
    bowl.params = make_params(glass(0.5), glass(0.5, 0.3, 0.01), PairKind::particle_wall);
    bowl.meshes.push_back(fixed_mesh(cone(12, 0.004)));  // 12 faces, walls at 22 degrees
    // dropped from 15 um above its resting height r / cos(22 deg), 10 um off the axis
    const double rest_height = k_radius / std::cos(std::atan(0.4));
    bowl.store.add_owned(0, Vec3(1e-5, -5e-6, rest_height + 1.5e-5), Vec3::Zero(), Vec3::Zero(), k_radius,
                         sphere_mass(), sphere_inertia());
    bowl.compute_forces();
    for (int k = 0; k < 80000; ++k) bowl.step();  // 0.2 s
    const Vec3& x = bowl.store.x[0];
    INFO("at " << x.transpose() << ", v = " << bowl.store.v[0].transpose());
    // at rest, centred over the apex, held by the faces around it (their forces balance gravity)
    CHECK(bowl.store.v[0].norm() < 1e-6);
    CHECK(bowl.store.omega[0].norm() < 1e-3);
    CHECK(std::hypot(x.x(), x.y()) < 2e-5);
    CHECK_THAT(x.z(), WithinAbs(rest_height, 1e-5));
    REQUIRE(bowl.contacts.slots_of(0) != nullptr);
    CHECK(bowl.contacts.slots_of(0)->size() >= 3);  // resting on several faces at once
    CHECK_THAT(bowl.store.force[0].norm(), WithinAbs(0.0, 1e-6 * sphere_mass() * k_gravity));
}

TEST_CASE("Binning lists every triangle within reach and asks to be redone when the mesh has turned",
          "[physics][mesh]")
{
    MeshMotion turning;
    turning.axis = Vec3::UnitY();
    turning.omega = 2.0;
    turning.start = 0.1;
    std::vector<MeshWall> meshes;
    meshes.push_back(MeshWall(build_triangle_mesh(cone(24, 0.006), 0.0), turning, 2.0 * k_radius));
    ParticleStore s;
    for (int k = 0; k < 200; ++k) {
        const double a = 0.37 * k, rho = 0.0001 * (k % 97), z = 0.00003 * (k % 211);
        s.add_owned(k, Vec3(rho * std::cos(a), rho * std::sin(a), z), Vec3::Zero(), Vec3::Zero(), k_radius,
                    sphere_mass(), sphere_inertia());
    }
    MeshContacts c;
    c.bin(s, meshes, 0.5 * k_radius, 0.0);
    // the same as testing every triangle
    std::size_t near = 0;
    for (std::size_t i = 0; i < s.num_owned(); ++i) {
        bool any = false;
        for (std::uint32_t t = 0; t < meshes[0].mesh.size(); ++t) {
            const auto& m = meshes[0].mesh;
            const ClosestPoint q = closest_point_on_triangle(s.x[i], m.corner(t, 0), m.corner(t, 1), m.corner(t, 2));
            any = any || (s.x[i] - q.point).norm() < 1.5 * k_radius;
        }
        near += any;
        CHECK(any == (c.slots_of(i) != nullptr));
    }
    CHECK(near == c.num_near());
    CHECK(near > 20);
    CHECK(near < s.num_owned());
    CHECK_FALSE(c.needs_binning(meshes, 0.1 * k_radius, 0.1));        // at rest until 0.1 s
    CHECK(c.needs_binning(meshes, 0.5 * k_radius, 0.0));               // moved the margin
    CHECK(c.needs_binning(meshes, 0.0, 0.1 + 0.5 * k_radius / (2.0 * 0.01)));  // turned
}
