#include "physics/wall_surface.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace wetdem::physics {
namespace {

constexpr int k_n = k_wall_picture_segments;

std::uint32_t add_vertex(WallSurface& s, const Vec3& p)
{
    s.vertices.push_back(p);
    return static_cast<std::uint32_t>(s.vertices.size() - 1);
}

void add_triangle(WallSurface& s, std::uint32_t wall, std::uint32_t a, std::uint32_t b, std::uint32_t c)
{
    s.triangles.push_back({a, b, c});
    s.wall.push_back(wall);
}

Vec3 on_circle(double radius, double y, int k)
{
    const double a = 2.0 * k_pi * k / k_n;
    return Vec3(radius * std::cos(a), y, radius * std::sin(a));
}

void draw_shell(WallSurface& s, std::uint32_t wall, double radius, double y0, double y1)
{
    const auto first = static_cast<std::uint32_t>(s.vertices.size());
    for (int k = 0; k < k_n; ++k) {
        add_vertex(s, on_circle(radius, y0, k));
        add_vertex(s, on_circle(radius, y1, k));
    }
    for (int k = 0; k < k_n; ++k) {
        const std::uint32_t a = first + 2 * k, b = a + 1;
        const std::uint32_t c = first + 2 * ((k + 1) % k_n), d = c + 1;
        add_triangle(s, wall, a, c, b);  // normals towards the axis
        add_triangle(s, wall, b, c, d);
    }
}

void draw_disc(WallSurface& s, std::uint32_t wall, double radius, double y, bool facing_plus_y)
{
    const std::uint32_t centre = add_vertex(s, Vec3(0.0, y, 0.0));
    const auto first = static_cast<std::uint32_t>(s.vertices.size());
    for (int k = 0; k < k_n; ++k) add_vertex(s, on_circle(radius, y, k));
    for (int k = 0; k < k_n; ++k) {
        const std::uint32_t a = first + k, b = first + (k + 1) % k_n;
        if (facing_plus_y) add_triangle(s, wall, centre, b, a);
        else add_triangle(s, wall, centre, a, b);
    }
}

/// The rectangle the plane cuts from the box: the box's extent along the two axes the normal is
/// farthest from, at the plane's height along the third.
void draw_plane(WallSurface& s, std::uint32_t wall, const Wall& w, const Vec3& lo, const Vec3& hi)
{
    int axis = 0;
    w.normal.cwiseAbs().maxCoeff(&axis);
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    std::array<std::uint32_t, 4> corner{};
    for (int k = 0; k < 4; ++k) {
        Vec3 p = Vec3::Zero();
        p[u] = (k == 1 || k == 2) ? hi[u] : lo[u];
        p[v] = (k >= 2) ? hi[v] : lo[v];
        // on the plane: n . (p - point) = 0 solved for the normal's main axis
        p[axis] = w.point[axis] - (w.normal[u] * (p[u] - w.point[u]) + w.normal[v] * (p[v] - w.point[v])) / w.normal[axis];
        corner[k] = add_vertex(s, p);
    }
    const bool counter_clockwise = w.normal[axis] > 0.0;
    if (counter_clockwise) {
        add_triangle(s, wall, corner[0], corner[1], corner[2]);
        add_triangle(s, wall, corner[0], corner[2], corner[3]);
    } else {
        add_triangle(s, wall, corner[0], corner[2], corner[1]);
        add_triangle(s, wall, corner[0], corner[3], corner[2]);
    }
}

}  // namespace

WallSurface triangulate_walls(const std::vector<Wall>& walls, const Vec3& lo, const Vec3& hi, double angle)
{
    WallSurface s;
    double shell_radius = 0.0;
    for (const Wall& w : walls)
        if (w.shape == WallShape::cylinder_inside) shell_radius = std::max(shell_radius, w.radius);
    const auto across_the_shell = [&](const Wall& w) {
        return w.shape == WallShape::plane && shell_radius > 0.0 && std::abs(std::abs(w.normal.y()) - 1.0) < 1e-12;
    };
    // the shell runs between its end plates, or over the box
    double y0 = INFINITY, y1 = -INFINITY;
    for (const Wall& w : walls)
        if (across_the_shell(w)) {
            y0 = std::min(y0, w.point.y());
            y1 = std::max(y1, w.point.y());
        }
    if (!(y1 > y0)) {
        y0 = lo.y();
        y1 = hi.y();
    }
    for (std::uint32_t k = 0; k < walls.size(); ++k) {
        const Wall& w = walls[k];
        if (w.shape == WallShape::cylinder_inside) draw_shell(s, k, w.radius, y0, y1);
        else if (across_the_shell(w)) draw_disc(s, k, shell_radius, w.point.y(), w.normal.y() > 0.0);
        else draw_plane(s, k, w, lo, hi);
    }
    if (angle != 0.0) {
        const Eigen::Matrix3d turn = Eigen::AngleAxisd(angle, Vec3::UnitY()).toRotationMatrix();
        for (Vec3& p : s.vertices) p = turn * p;
    }
    return s;
}

void append_mesh_surface(WallSurface& surface, const TriangleMesh& mesh, const MeshPose& pose, std::uint32_t wall)
{
    const auto first = static_cast<std::uint32_t>(surface.vertices.size());
    for (const Vec3& v : mesh.vertices) surface.vertices.push_back(pose.to_lab(v));
    for (const auto& t : mesh.corners) {
        surface.triangles.push_back({first + t[0], first + t[1], first + t[2]});
        surface.wall.push_back(wall);
    }
}

}  // namespace wetdem::physics
