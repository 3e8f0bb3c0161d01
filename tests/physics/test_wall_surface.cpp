// The analytic walls drawn as triangles (issue #17 item 6): the drum's shell and end plates,
// facing the domain, turned with the drum; a box's planes cut to the box.
#include "physics/wall_surface.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>

using namespace wetdem;
using namespace wetdem::physics;
using Catch::Matchers::WithinAbs;

namespace {

Vec3 triangle_normal(const WallSurface& s, std::size_t t)
{
    const auto& c = s.triangles[t];
    return (s.vertices[c[1]] - s.vertices[c[0]]).cross(s.vertices[c[2]] - s.vertices[c[0]]).normalized();
}

Vec3 triangle_centre(const WallSurface& s, std::size_t t)
{
    const auto& c = s.triangles[t];
    return (s.vertices[c[0]] + s.vertices[c[1]] + s.vertices[c[2]]) / 3.0;
}

}  // namespace

TEST_CASE("The drum is drawn as its shell and two end plates facing the beads", "[physics]")
{
    const double radius = 0.0605, width = 0.022;
    const std::vector<Wall> drum = make_drum_walls(radius, width);
    const Vec3 lo(-radius - 1e-3, -0.5 * width - 1e-3, -radius - 1e-3), hi = -lo;
    const WallSurface s = triangulate_walls(drum, lo, hi, 0.0);
    const std::size_t n = k_wall_picture_segments;
    REQUIRE(s.triangles.size() == 4 * n);
    REQUIRE(s.wall.size() == s.triangles.size());
    std::size_t per_wall[3] = {0, 0, 0};
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
        ++per_wall[s.wall[t]];
        const Vec3 centre = triangle_centre(s, t), normal = triangle_normal(s, t);
        if (s.wall[t] == 0) {  // the shell, between the plates, normals towards the axis
            for (const auto v : s.triangles[t]) {
                CHECK_THAT(std::hypot(s.vertices[v].x(), s.vertices[v].z()), WithinAbs(radius, 1e-15));
                CHECK(std::abs(std::abs(s.vertices[v].y()) - 0.5 * width) < 1e-15);
            }
            CHECK(normal.dot(Vec3(-centre.x(), 0.0, -centre.z()).normalized()) > 0.99);
        } else {  // plates at y = -w/2 facing +y, and at +w/2 facing -y
            const double side = s.wall[t] == 1 ? -1.0 : 1.0;
            CHECK_THAT(centre.y(), WithinAbs(0.5 * side * width, 1e-15));
            CHECK_THAT(normal.y(), WithinAbs(-side, 1e-12));
        }
    }
    CHECK(per_wall[0] == 2 * n);
    CHECK(per_wall[1] == n);
    CHECK(per_wall[2] == n);

    // turned by 0.3 rad about +y: every vertex is the unturned one rotated
    const WallSurface turned = triangulate_walls(drum, lo, hi, 0.3);
    REQUIRE(turned.vertices.size() == s.vertices.size());
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.3, Vec3::UnitY()).toRotationMatrix();
    double moved = 0.0;
    for (std::size_t v = 0; v < s.vertices.size(); ++v) {
        CHECK((turned.vertices[v] - turn * s.vertices[v]).norm() < 1e-15);
        moved = std::max(moved, (turned.vertices[v] - s.vertices[v]).norm());
    }
    CHECK(moved > 0.25 * radius);

    // the axially periodic drum: the shell alone, over the box in y
    const WallSurface shell = triangulate_walls(make_drum_walls(radius, width, false), lo, hi, 0.0);
    CHECK(shell.triangles.size() == 2 * n);
    for (const Vec3& p : shell.vertices) CHECK(std::abs(std::abs(p.y()) - hi.y()) < 1e-15);
}

TEST_CASE("A box's planes are drawn as the box's faces, facing inwards", "[physics]")
{
    const Vec3 lo(0.0, -0.01, 0.0), hi(0.02, 0.01, 0.05);
    const std::vector<Wall> box = make_box_walls(lo, hi, {false, true, false});  // periodic in y: 4 planes
    const WallSurface s = triangulate_walls(box, lo, hi, 0.0);
    REQUIRE(s.triangles.size() == 8);
    const Vec3 middle = 0.5 * (lo + hi);
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
        const Wall& w = box[s.wall[t]];
        for (const auto v : s.triangles[t]) {
            CHECK_THAT((s.vertices[v] - w.point).dot(w.normal), WithinAbs(0.0, 1e-15));
            CHECK((s.vertices[v].array() >= lo.array() - 1e-15).all());
            CHECK((s.vertices[v].array() <= hi.array() + 1e-15).all());
        }
        CHECK(triangle_normal(s, t).dot(w.normal) > 0.999);
        CHECK((middle - triangle_centre(s, t)).dot(w.normal) > 0.0);
    }
}

TEST_CASE("A mesh wall is drawn at its pose, after the analytic walls", "[physics][mesh]")
{
    const TriangleMesh mesh = build_triangle_mesh({{Vec3(0.01, 0.0, 0.0), Vec3(0.02, 0.0, 0.0), Vec3(0.01, 0.0, 0.01)}}, 0.0);
    MeshMotion turning;  // a quarter turn about +y in 1 s, from t = 0.5 s
    turning.axis = Vec3::UnitY();
    turning.omega = 0.5 * k_pi;
    turning.start = 0.5;
    WallSurface surface = triangulate_walls(make_drum_walls(0.05, 0.02, true), Vec3::Constant(-0.06), Vec3::Constant(0.06), 0.0);
    const std::size_t before = surface.vertices.size(), drawn = surface.triangles.size();
    append_mesh_surface(surface, mesh, mesh_pose(turning, 1.5), 3);
    REQUIRE(surface.vertices.size() == before + 3);
    REQUIRE(surface.triangles.size() == drawn + 1);
    CHECK(surface.wall.back() == 3);
    CHECK(surface.triangles.back()[0] == before);
    // +x turns into -z about +y (right hand): (0.01, 0, 0) -> (0, 0, -0.01)
    CHECK((surface.vertices[before] - Vec3(0.0, 0.0, -0.01)).norm() < 1e-15);
    CHECK((surface.vertices[before + 2] - Vec3(0.01, 0.0, -0.01)).norm() < 1e-15);
    // at rest before the start
    WallSurface at_rest;
    append_mesh_surface(at_rest, mesh, mesh_pose(turning, 0.25), 0);
    CHECK(at_rest.vertices[1] == Vec3(0.02, 0.0, 0.0));
}
