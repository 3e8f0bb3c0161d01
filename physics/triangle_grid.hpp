#pragma once
// A uniform grid over a mesh in its body frame, for the triangles near a point: each triangle is
// listed in every cell whose centre is within reach + h of it, h = (sqrt 3 / 2) x the cell edge
// (a cell's half diagonal; the distance grown by a relative 1e-6 against rounding); the
// triangles near p are those of p's cell. Since p is within h of its cell's centre, every
// triangle within `reach` of p (closer than reach to some point of it) is among them; the
// caller tests the distance exactly. Testing the cells' centres rather than the triangles' bounding boxes keeps a
// long slanted triangle (an end plate's ring sector) out of the many cells of its box it never
// comes near. The cell edge is 2 reach, grown so that the grid has at most k_max_cells cells.
// Lists are in ascending triangle order. Units: m.
#include "physics/triangle_mesh.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace wetdem::physics {

class TriangleGrid {
public:
    static constexpr std::size_t k_max_cells = std::size_t{1} << 22;

    TriangleGrid() = default;
    /// \pre reach > 0
    TriangleGrid(const TriangleMesh& mesh, double reach);

    /// The triangles listed in the cell of p (none outside the grid), ascending.
    void near(const Vec3& p, const std::uint32_t*& first, const std::uint32_t*& last) const noexcept;
    [[nodiscard]] double reach() const noexcept { return reach_; }

private:
    [[nodiscard]] bool cell_of(const Vec3& p, std::array<std::int64_t, 3>& c) const noexcept;

    Vec3 lo_ = Vec3::Zero();
    double cell_ = 1.0;
    double reach_ = 0.0;
    std::array<std::int64_t, 3> dims_{0, 0, 0};
    std::vector<std::uint32_t> offsets_{0};  // compressed rows: cell -> triangles
    std::vector<std::uint32_t> triangles_;
};

}  // namespace wetdem::physics
