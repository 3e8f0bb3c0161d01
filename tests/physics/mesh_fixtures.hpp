#pragma once
// Shared set-up for the mesh-wall tests (test_mesh_walls.cpp, test_mesh_bridges.cpp): a flat
// triangulated plane and a one-sphere velocity Verlet driver on mesh walls, with the mesh wall
// bridges applied after the contact forces when `bridges` is set.
#include "physics/hertz_mindlin.hpp"
#include "physics/mesh_wall_bridges.hpp"
#include "physics/mesh_wall_forces.hpp"
#include "physics_fixtures.hpp"

#include <optional>
#include <vector>

namespace wetdem::physics::testing {

/// The plane z = 0 over [-L, L]^2 as an n x n grid of squares, each cut in two triangles.
inline TriangleSoup flat_grid(double half_width, int n)
{
    TriangleSoup soup;
    const double h = 2.0 * half_width / n;
    const auto node = [&](int i, int j) { return Vec3(-half_width + i * h, -half_width + j * h, 0.0); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            soup.push_back({node(i, j), node(i + 1, j), node(i + 1, j + 1)});
            soup.push_back({node(i, j), node(i + 1, j + 1), node(i, j + 1)});
        }
    return soup;
}

/// One sphere on mesh walls with gravity: velocity Verlet as MiniSim, the mesh binned at every
/// step with a margin of one radius (so any motion within a step stays covered).
struct MeshSim {
    ParticleStore store;
    std::vector<MeshWall> meshes;
    MeshContacts contacts;
    HertzMindlin::Params params = make_params(glass(0.9), glass(0.9), PairKind::particle_wall);
    std::optional<WallBridgeParams> bridges;  ///< wall bridges on every mesh that takes them
    Vec3 gravity = Vec3::Zero();
    double t = 0.0;

    void compute_forces()
    {
        reset_forces_to_gravity(store, gravity);
        contacts.bin(store, meshes, k_radius, t);
        add_mesh_wall_forces<HertzMindlin>(store, meshes, contacts, {{params}}, t, k_dt);
        if (bridges) apply_mesh_wall_bridges(store, meshes, contacts, {*bridges}, t);
    }
    void step()
    {
        kick_half(store, k_dt);
        drift(store, k_dt);
        t += k_dt;
        compute_forces();
        kick_half(store, k_dt);
    }
};

}  // namespace wetdem::physics::testing
