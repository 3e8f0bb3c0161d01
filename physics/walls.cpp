#include "physics/walls.hpp"

#include <stdexcept>
#include <string>

namespace wetdem::physics {
namespace {

// Relative tolerance for "parallel" and "perpendicular" checks on user vectors.
constexpr double k_direction_tolerance = 1e-12;

bool is_parallel(const Vec3& a, const Vec3& unit) { return a.cross(unit).norm() <= k_direction_tolerance * a.norm(); }

}  // namespace

Wall make_plane_wall(const Vec3& point, const Vec3& normal, const Vec3& velocity)
{
    const double length = normal.norm();
    if (!(length > 0.0)) throw std::invalid_argument("make_plane_wall: zero normal");
    Wall w;
    w.shape = WallShape::plane;
    w.point = point;
    w.normal = normal / length;
    if (std::abs(velocity.dot(w.normal)) > k_direction_tolerance * velocity.norm())
        throw std::invalid_argument("make_plane_wall: the velocity must lie within the plane");
    w.velocity = velocity;
    return w;
}

std::vector<Wall> make_drum_walls(double radius, double width, bool end_plates)
{
    if (!(radius > 0.0) || !(width > 0.0))
        throw std::invalid_argument("make_drum_walls: radius " + std::to_string(radius) + " and width " +
                                    std::to_string(width) + " must be > 0");
    std::vector<Wall> walls;
    Wall shell;
    shell.shape = WallShape::cylinder_inside;
    shell.radius = radius;
    walls.push_back(shell);
    if (!end_plates) return walls;
    walls.push_back(make_plane_wall(Vec3(0.0, -0.5 * width, 0.0), Vec3::UnitY()));
    walls.push_back(make_plane_wall(Vec3(0.0, 0.5 * width, 0.0), -Vec3::UnitY()));
    return walls;
}

std::vector<Wall> make_box_walls(const Vec3& lo, const Vec3& hi, const std::array<bool, 3>& periodic,
                                 const std::array<Vec3, 6>& velocities)
{
    static const char* const k_face_names[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
    std::vector<Wall> walls;
    for (int d = 0; d < 3; ++d) {
        if (periodic[d]) continue;
        if (!(lo[d] < hi[d])) throw std::invalid_argument("make_box_walls: lo must be below hi in a walled direction");
        const Vec3 axis = Vec3::Unit(d);
        for (int side = 0; side < 2; ++side) {
            const int face = 2 * d + side;
            const Vec3 point = side == 0 ? Vec3(lo) : Vec3(hi);
            const Vec3 normal = side == 0 ? axis : Vec3(-axis);
            if (velocities[face][d] != 0.0)
                throw std::invalid_argument(std::string("make_box_walls: the velocity of face ") + k_face_names[face] +
                                            " must lie within the face");
            walls.push_back(make_plane_wall(point, normal, velocities[face]));
        }
    }
    return walls;
}

void set_rotation(std::vector<Wall>& walls, const Vec3& omega)
{
    if (omega.norm() > 0.0) {
        for (const Wall& w : walls) {
            const Vec3 axis = w.shape == WallShape::plane ? w.normal : Vec3(Vec3::UnitY());
            if (!is_parallel(omega, axis))
                throw std::invalid_argument("set_rotation: omega must be along each plane's normal and the cylinder axis");
        }
    }
    for (Wall& w : walls) w.omega_wall = omega;
}

}  // namespace wetdem::physics
