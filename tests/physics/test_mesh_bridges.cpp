// Liquid bridges with mesh walls (issue #17 item 1, physics/mesh_wall_bridges.hpp): on a flat
// mesh a wet sphere's bridge forms, holds, pulls and ruptures as on the analytic plane (the same
// volumes, the same forces, the same rupture step), it stays one bridge while the sphere hangs
// apart and drifts across the mesh's edges, and a sphere in a concave crease holds two bridges,
// one per face, as between two analytic walls. Liquid is conserved throughout.
#include "mesh_fixtures.hpp"
#include "physics/wall_bridges.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace wetdem;
using namespace wetdem::physics;
using namespace wetdem::physics::testing;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

/// The paper's wall bridges: theta = 20 deg, sigma = 0.01859 N/m, V_max,w = 0.1 r^3.
WallBridgeParams wall_bridge_params()
{
    return {make_liquid_bridge_params(0.01859, 20.0 * k_pi / 180.0, 0.6, 0.0, 0.0, 0.5), 0.1, 0.0};
}

const double k_film = 0.05 * 4.0 / 3.0 * k_pi * k_radius * k_radius * k_radius;  // > V_max,w
const double k_v_max_w = 0.1 * k_radius * k_radius * k_radius;

/// One wet sphere on mesh walls that take bridges (MeshSim with the paper's wall bridges).
struct WetMeshSim : MeshSim {
    WetMeshSim()
    {
        params = make_params(glass(0.5), glass(0.5), PairKind::particle_wall);
        bridges = wall_bridge_params();
    }
    void add_mesh(const TriangleSoup& soup)
    {
        meshes.emplace_back(build_triangle_mesh(soup, 0.0), MeshMotion{}, 2.0 * k_radius,
                            mesh_bridge_reach({*bridges}, k_radius));
    }
    [[nodiscard]] std::size_t slots() const { return contacts.slots_of(0) == nullptr ? 0 : contacts.slots_of(0)->size(); }
    [[nodiscard]] double bridge_liquid() const
    {
        std::vector<double> v(store.num_owned(), 0.0);
        add_mesh_bridge_liquid(contacts, v);
        return v[0];
    }
};

/// The same sphere on the analytic plane z = 0 with its wall bridge.
struct WetPlaneSim {
    MiniSim<HertzMindlin> sim;
    WallBridgeParams bridges = wall_bridge_params();

    void compute_forces()
    {
        sim.compute_forces();
        apply_wall_bridges(sim.store, sim.walls, sim.wall_contacts, bridges);
    }
    void step()
    {
        kick_half(sim.store, k_dt);
        drift(sim.store, k_dt);
        compute_forces();
        kick_half(sim.store, k_dt);
    }
};

}  // namespace

TEST_CASE("A wet sphere's bridge with a flat mesh forms, pulls and ruptures as its bridge with the analytic plane",
          "[physics][mesh][liquid]")
{
    WetPlaneSim plane;
    plane.sim.wall_params = make_params(glass(0.5), glass(0.5), PairKind::particle_wall);
    plane.sim.walls.push_back(make_plane_wall(Vec3::Zero(), Vec3::UnitZ()));
    WetMeshSim mesh;
    mesh.add_mesh(flat_grid(0.01, 8));
    // dropped onto a vertex shared by six triangles: it lands, forms the bridge, bounces on it
    const Vec3 x0(0.0, 0.0, k_radius + 1e-5), v0(0.0, 0.0, -0.05);
    plane.sim.add_sphere(x0, v0);
    mesh.store.add_owned(0, x0, v0, Vec3::Zero(), k_radius, sphere_mass(), sphere_inertia(), k_film);
    plane.sim.store.film[0] = k_film;
    plane.compute_forces();
    mesh.compute_forces();
    double worst = 0.0, peak = 0.0;
    for (int k = 0; k < 4000; ++k) {
        plane.step();
        mesh.step();
        worst = std::max(worst, (plane.sim.store.force[0] - mesh.store.force[0]).norm());
        peak = std::max(peak, plane.sim.store.force[0].norm());
    }
    // the bridge took V_max,w of the film, as the plane's did, and holds the sphere
    REQUIRE(mesh.slots() == 1);
    CHECK(mesh.contacts.slots_of(0)->front().history.wet);
    CHECK_THAT(mesh.store.film[0], WithinRel(k_film - k_v_max_w, 1e-14));
    CHECK_THAT(mesh.bridge_liquid(), WithinRel(k_v_max_w, 1e-14));
    CHECK(mesh.store.film[0] == plane.sim.store.film[0]);
    CHECK(peak > 0.0);
    CHECK(worst < 1e-9 * peak);
    // pulled off at 0.3 m/s (the bridge's work to rupture is that of about 7 cm/s): the capillary
    // force acts while apart, then the bridge ruptures at the same step on both, and all of it
    // returns to the film
    plane.sim.store.v[0] = mesh.store.v[0] = Vec3(0.0, 0.0, 0.3);
    int ruptured_plane = -1, ruptured_mesh = -1;
    double pull = 0.0;
    for (int k = 0; k < 2000; ++k) {
        plane.step();
        mesh.step();
        worst = std::max(worst, (plane.sim.store.force[0] - mesh.store.force[0]).norm());
        if (mesh.slots() == 1 && !mesh.contacts.slots_of(0)->front().history.touching)
            pull = std::max(pull, -mesh.store.force[0].z());  // the bridge's pull while apart
        if (ruptured_plane < 0 && !plane.sim.wall_contacts.history_of(0, 0).wet) ruptured_plane = k;
        if (ruptured_mesh < 0 && mesh.slots() == 0) ruptured_mesh = k;
    }
    CHECK(ruptured_plane > 0);
    CHECK(ruptured_mesh == ruptured_plane);
    CHECK(pull > 0.1 * 4.0 * k_pi * k_radius * wall_bridge_params().bridge.sigma_cos_theta);
    CHECK(worst < 1e-9 * peak);
    CHECK_THAT(mesh.store.film[0], WithinRel(k_film, 1e-15));
    CHECK(mesh.bridge_liquid() == 0.0);
}

TEST_CASE("A bridged sphere hanging apart from a mesh keeps its one bridge while it drifts across edges",
          "[physics][mesh][liquid]")
{
    WetMeshSim mesh;
    mesh.add_mesh(flat_grid(0.01, 8));  // squares of 2.5 mm, edges and diagonals to cross
    // a bridge formed on touching, then the sphere held 20 um off the surface and moved sideways
    const Vec3 x0(-0.004, -0.0031, k_radius - 1e-7);
    mesh.store.add_owned(0, x0, Vec3::Zero(), Vec3::Zero(), k_radius, sphere_mass(), sphere_inertia(), k_film);
    mesh.compute_forces();
    REQUIRE(mesh.slots() == 1);
    REQUIRE(mesh.contacts.slots_of(0)->front().history.wet);
    const double gap = 20e-6;  // far below the rupture distance of V_max,w, 0.68 mm
    REQUIRE(gap < rupture_distance(mesh.bridges->bridge, k_v_max_w));
    const double f_expected = capillary_force(mesh.bridges->bridge, 2.0 * k_radius, k_v_max_w, gap);
    for (int k = 0; k <= 400; ++k) {
        // prescribed: 20 um above the plane, 8 mm along a slanted line over edges and vertices
        mesh.store.x[0] = Vec3(-0.004 + 2e-5 * k, -0.0031 + 1.3e-5 * k, k_radius + gap);
        mesh.store.v[0] = Vec3::Zero();
        mesh.t += k_dt;
        mesh.compute_forces();
        REQUIRE(mesh.slots() == 1);
        const MeshSlot& slot = mesh.contacts.slots_of(0)->front();
        REQUIRE(slot.history.wet);
        REQUIRE_FALSE(slot.history.touching);
        CHECK(slot.history.tangential_spring == Vec3::Zero());
        // pulled straight down by the capillary force of that gap, whatever triangle is under it
        CHECK_THAT(mesh.store.force[0].z(), WithinRel(-f_expected, 1e-12));
        CHECK_THAT(mesh.store.force[0].head<2>().norm(), WithinAbs(0.0, 1e-12 * f_expected));
    }
    CHECK(mesh.store.x[0].x() > 0.0);  // it crossed the middle of the mesh (an edge every 2.5 mm)
    CHECK_THAT(mesh.store.film[0] + mesh.bridge_liquid(), WithinRel(k_film, 1e-15));
}

TEST_CASE("A wet sphere in a concave crease of a mesh holds two bridges, as between two analytic walls",
          "[physics][mesh][liquid]")
{
    // the floor z = 0 and the wall x = 0 (facing +x), meeting along the y axis
    TriangleSoup soup;
    const double L = 0.01;
    soup.push_back({Vec3(0, -L, 0), Vec3(L, -L, 0), Vec3(L, L, 0)});
    soup.push_back({Vec3(0, -L, 0), Vec3(L, L, 0), Vec3(0, L, 0)});
    soup.push_back({Vec3(0, -L, 0), Vec3(0, L, L), Vec3(0, -L, L)});
    soup.push_back({Vec3(0, -L, 0), Vec3(0, L, 0), Vec3(0, L, L)});
    WetMeshSim mesh;
    mesh.add_mesh(soup);
    WetPlaneSim planes;
    planes.sim.wall_params = mesh.params;
    planes.sim.walls.push_back(make_plane_wall(Vec3::Zero(), Vec3::UnitZ()));
    planes.sim.walls.push_back(make_plane_wall(Vec3::Zero(), Vec3::UnitX()));
    const Vec3 x0(k_radius - 1e-6, 0.0, k_radius - 1e-6);  // touching both faces
    mesh.store.add_owned(0, x0, Vec3::Zero(), Vec3::Zero(), k_radius, sphere_mass(), sphere_inertia(), k_film);
    planes.sim.add_sphere(x0, Vec3::Zero());
    planes.sim.store.film[0] = k_film;
    mesh.compute_forces();
    planes.compute_forces();
    REQUIRE(mesh.slots() == 2);
    for (const MeshSlot& slot : *mesh.contacts.slots_of(0)) CHECK(slot.history.wet);
    CHECK_THAT(mesh.store.film[0], WithinRel(k_film - 2.0 * k_v_max_w, 1e-14));
    CHECK(mesh.store.film[0] == planes.sim.store.film[0]);
    CHECK_THAT(mesh.bridge_liquid(), WithinRel(2.0 * k_v_max_w, 1e-14));
    // the bed of two bridges pulls it into the corner as the two planes' bridges do
    const double f = (planes.sim.store.force[0] - mesh.store.force[0]).norm();
    CHECK(f < 1e-9 * planes.sim.store.force[0].norm());
}
