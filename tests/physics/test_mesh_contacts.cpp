// Triangle meshes (issue #17): the closest point of a triangle and its feature, welding and
// connectivity, and one contact per touched feature of a mesh (edges and vertices shared by
// several triangles touched once; no bump across the edge of two coplanar triangles).
#include "physics/mesh_contacts.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

using namespace wetdem;
using namespace wetdem::physics;
using Catch::Matchers::WithinAbs;

namespace {

/// The square [0, 1]^2 of the plane z = 0 as two triangles sharing the diagonal (0,0)-(1,1).
TriangleSoup unit_square()
{
    return {{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)}, {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)}};
}

/// A fan of n triangles around the origin in the plane z = 0 (radius 1), apex at the origin;
/// with `depth` > 0 the rim is raised by depth (a shallow cone, concave upwards).
TriangleSoup fan(int n, double depth)
{
    TriangleSoup soup;
    for (int k = 0; k < n; ++k) {
        const double a0 = 2.0 * k_pi * k / n, a1 = 2.0 * k_pi * (k + 1) / n;
        soup.push_back({Vec3(0, 0, 0), Vec3(std::cos(a0), std::sin(a0), depth), Vec3(std::cos(a1), std::sin(a1), depth)});
    }
    return soup;
}

std::vector<MeshContact> contacts_of(const TriangleMesh& mesh, const Vec3& x, double r)
{
    std::vector<std::uint32_t> all(mesh.size());
    for (std::uint32_t t = 0; t < all.size(); ++t) all[t] = t;
    std::vector<MeshContact> out, scratch;
    sphere_mesh_contacts(mesh, x, r, 0.0, all.data(), all.size(), out, scratch);
    return out;
}

}  // namespace

TEST_CASE("The closest point of a triangle lies on the feature of the region of the point", "[physics][mesh]")
{
    const Vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
    const ClosestPoint face = closest_point_on_triangle(Vec3(0.5, 0.5, 0.3), a, b, c);
    CHECK(face.feature == TriangleFeature::face);
    CHECK((face.point - Vec3(0.5, 0.5, 0)).norm() < 1e-15);

    const ClosestPoint edge0 = closest_point_on_triangle(Vec3(1.0, -0.5, 0.2), a, b, c);
    CHECK(edge0.feature == TriangleFeature::edge);
    CHECK(edge0.index == 0);
    CHECK((edge0.point - Vec3(1, 0, 0)).norm() < 1e-15);

    const ClosestPoint edge1 = closest_point_on_triangle(Vec3(1.5, 1.5, 0.0), a, b, c);  // beyond the hypotenuse
    CHECK(edge1.feature == TriangleFeature::edge);
    CHECK(edge1.index == 1);
    CHECK((edge1.point - Vec3(1, 1, 0)).norm() < 1e-15);

    const ClosestPoint edge2 = closest_point_on_triangle(Vec3(-0.4, 0.7, 0.0), a, b, c);
    CHECK(edge2.feature == TriangleFeature::edge);
    CHECK(edge2.index == 2);
    CHECK((edge2.point - Vec3(0, 0.7, 0)).norm() < 1e-15);

    const ClosestPoint corner_b = closest_point_on_triangle(Vec3(3, -1, 1), a, b, c);
    CHECK(corner_b.feature == TriangleFeature::vertex);
    CHECK(corner_b.index == 1);
    CHECK(corner_b.point == b);
    const ClosestPoint corner_a = closest_point_on_triangle(Vec3(-1, -1, 0), a, b, c);
    CHECK(corner_a.feature == TriangleFeature::vertex);
    CHECK(corner_a.index == 0);

    // a projection on an edge, or within the band of it, belongs to the edge; near a corner, to the corner
    CHECK(closest_point_on_triangle(Vec3(1.0, 0.0, 0.5), a, b, c).feature == TriangleFeature::edge);
    CHECK(closest_point_on_triangle(Vec3(1.0, 1e-12, 0.5), a, b, c).feature == TriangleFeature::edge);
    CHECK(closest_point_on_triangle(Vec3(1.0, 1e-6, 0.5), a, b, c).feature == TriangleFeature::face);
    const ClosestPoint near_c = closest_point_on_triangle(Vec3(1e-13, 2.0 - 1e-13, 0.5), a, b, c);
    CHECK(near_c.feature == TriangleFeature::vertex);
    CHECK(near_c.index == 2);
}

TEST_CASE("Welding joins the shared corners and the connectivity lists each edge's and vertex's triangles",
          "[physics][mesh]")
{
    const TriangleMesh square = build_triangle_mesh(unit_square(), 0.0);
    CHECK(square.size() == 2);
    CHECK(square.vertices.size() == 4);
    CHECK(square.edges.size() == 5);
    const std::uint32_t diagonal = square.sides[0][2];  // triangle 0: corner 2 (1,1) to corner 0 (0,0)
    CHECK(diagonal == square.sides[1][0]);
    CHECK(square.edge_has_triangle(diagonal, 0));
    CHECK(square.edge_has_triangle(diagonal, 1));
    CHECK_FALSE(square.edge_has_triangle(square.sides[0][0], 1));
    CHECK(square.normals[0] == Vec3::UnitZ());
    CHECK(square.vertex_has_triangle(0, 0));
    CHECK(square.vertex_has_triangle(0, 1));

    // corners 1e-9 apart weld with a tolerance of 1e-8, not with 0
    TriangleSoup shifted = unit_square();
    shifted[1][1] += Vec3(1e-9, -1e-9, 0.0);
    CHECK(build_triangle_mesh(shifted, 1e-8).vertices.size() == 4);
    CHECK(build_triangle_mesh(shifted, 0.0).vertices.size() == 5);

    // a triangle of zero area, or one whose corners weld together, is dropped and counted
    TriangleSoup with_slivers = unit_square();
    with_slivers.push_back({Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), Vec3(1, 1, 0)});
    with_slivers.push_back({Vec3(0, 0, 0), Vec3(1e-10, 0, 0), Vec3(0, 1, 0)});
    const TriangleMesh cleaned = build_triangle_mesh(with_slivers, 1e-8);
    CHECK(cleaned.size() == 2);
    CHECK(cleaned.dropped_degenerate == 2);

    TriangleSoup bad = unit_square();
    bad[0][0].x() = NAN;
    CHECK_THROWS_AS(build_triangle_mesh(bad, 0.0), std::invalid_argument);
    CHECK_THROWS_AS(build_triangle_mesh(unit_square(), -1.0), std::invalid_argument);
}

TEST_CASE("A sphere on a face, an edge or a vertex shared by several triangles gets one contact", "[physics][mesh]")
{
    const double r = 0.1;
    const TriangleMesh square = build_triangle_mesh(unit_square(), 0.0);

    // inside triangle 0, near the diagonal: triangle 1 also touches (at the diagonal) but is shadowed
    auto on_face = contacts_of(square, Vec3(0.55, 0.45, 0.08), r);
    REQUIRE(on_face.size() == 1);
    CHECK(on_face[0].triangle == 0);
    CHECK(on_face[0].feature == TriangleFeature::face);
    CHECK_THAT(on_face[0].overlap, WithinAbs(0.02, 1e-15));
    CHECK(on_face[0].normal == Vec3::UnitZ());

    // exactly above the diagonal: both triangles name the edge, one contact
    auto on_diagonal = contacts_of(square, Vec3(0.5, 0.5, 0.08), r);
    REQUIRE(on_diagonal.size() == 1);
    CHECK(on_diagonal[0].feature == TriangleFeature::edge);
    CHECK_THAT(on_diagonal[0].overlap, WithinAbs(0.02, 1e-15));

    // above the shared corner (0,0): one contact, at the corner
    auto on_corner = contacts_of(square, Vec3(-0.01, -0.01, 0.05), r);
    REQUIRE(on_corner.size() == 1);
    CHECK(on_corner[0].feature == TriangleFeature::vertex);
    CHECK(on_corner[0].point == Vec3::Zero());

    // the apex of a flat fan of six: one contact, straight up
    const TriangleMesh flat_fan = build_triangle_mesh(fan(6, 0.0), 0.0);
    auto apex = contacts_of(flat_fan, Vec3(0, 0, 0.09), r);
    REQUIRE(apex.size() == 1);
    CHECK((apex[0].normal - Vec3::UnitZ()).norm() < 1e-15);

    // a ridge: the sphere beyond both faces touches the shared edge once
    const TriangleSoup ridge = {{Vec3(0, -1, -1), Vec3(1, -1, -1), Vec3(1, 0, 0)},
                                {Vec3(0, -1, -1), Vec3(1, 0, 0), Vec3(0, 0, 0)},
                                {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, -1)},
                                {Vec3(0, 0, 0), Vec3(1, 1, -1), Vec3(0, 1, -1)}};
    const TriangleMesh ridge_mesh = build_triangle_mesh(ridge, 0.0);
    auto over_ridge = contacts_of(ridge_mesh, Vec3(0.5, 0.0, 0.09), r);
    REQUIRE(over_ridge.size() == 1);
    CHECK(over_ridge[0].feature == TriangleFeature::edge);
    CHECK((over_ridge[0].point - Vec3(0.5, 0, 0)).norm() < 1e-15);
    CHECK_THAT(over_ridge[0].overlap, WithinAbs(0.01, 1e-15));

    // a concave crease (a valley): the sphere touches both faces
    const TriangleSoup valley = {{Vec3(0, -1, 1), Vec3(1, -1, 1), Vec3(1, 0, 0)},
                                 {Vec3(0, -1, 1), Vec3(1, 0, 0), Vec3(0, 0, 0)},
                                 {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 1)},
                                 {Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(0, 1, 1)}};
    const TriangleMesh valley_mesh = build_triangle_mesh(valley, 0.0);
    auto in_valley = contacts_of(valley_mesh, Vec3(0.5, 0.0, 0.13), r);
    REQUIRE(in_valley.size() == 2);
    CHECK(in_valley[0].feature == TriangleFeature::face);
    CHECK(in_valley[1].feature == TriangleFeature::face);
    CHECK_THAT(in_valley[0].normal.y() + in_valley[1].normal.y(), WithinAbs(0.0, 1e-15));
    CHECK(in_valley[0].triangle < in_valley[1].triangle);

    CHECK(contacts_of(square, Vec3(0.5, 0.5, 0.1), r).empty());  // just clear
}

TEST_CASE("A sphere moving across the shared edge of two coplanar triangles feels no bump", "[physics][mesh]")
{
    const double r = 0.1, height = 0.095;
    const TriangleMesh square = build_triangle_mesh(unit_square(), 0.0);
    // across the diagonal, from triangle 0 (below it) to triangle 1, in fine steps and across the
    // band on either side of the edge: always one contact, overlap 0.005 and normal +z
    for (int k = -400; k <= 400; ++k) {
        const double s = k * 1e-3 * 1e-3 + (k % 7 == 0 ? 1e-13 * k : 0.0);
        const Vec3 x(0.5 + s, 0.5 - s, height);
        const auto c = contacts_of(square, x, r);
        REQUIRE(c.size() == 1);
        CHECK_THAT(c[0].overlap, WithinAbs(r - height, 1e-15));
        CHECK((c[0].normal - Vec3::UnitZ()).norm() < 1e-12);
    }
}
