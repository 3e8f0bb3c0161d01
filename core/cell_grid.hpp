#pragma once
// A fixed, uniform grid of cells over the simulation domain. It serves three jobs: binning
// particles for the neighbour search, owning particles (a particle belongs to the rank that
// owns the cell of its centre), and the graph that parallel/ partitions.
//
// Periodic directions wrap: positions are kept in [lo, hi) and pair displacements use the
// minimum image, computed from the two raw positions so that every rank gets the same bits.
// Non-periodic directions clamp: a point outside the box falls in the nearest boundary cell.
//
// A periodic direction may be shorter than 3 cells: with 2 cells the 3x3x3 block holds both
// (each once), with 1 cell (a period shorter than 2 cell sizes, the cell then as long as the
// period) the block spans the whole period, so the search still finds every pair, through its
// minimum image. That image is the only one within reach only while the period is at least
// twice the reach; callers that allow shorter periods check what they need (drivers/scenario:
// a period of at least 4 largest radii, so that two beads touch through one image only).
#include "core/vec3.hpp"

#include <array>
#include <string>
#include <vector>

namespace wetdem {

class CellGrid {
public:
    CellGrid() = default;
    /// Cells of edge >= min_cell_size covering [lo, hi); a direction shorter than min_cell_size
    /// has one cell, as long as the direction. \pre hi > lo (throws std::invalid_argument
    /// otherwise, as for the other problems of problem()).
    CellGrid(const Vec3& lo, const Vec3& hi, double min_cell_size, std::array<bool, 3> periodic);

    /// At most this many cells (their per-cell arrays stay well below a GB; a larger grid means a
    /// domain far too large for its particles, e.g. a drum radius of 1e4 m).
    static constexpr double k_max_cells = 134217728.0;  // 2^27
    /// Why the grid of these arguments cannot be built, "" when it can (the constructor throws
    /// std::invalid_argument with it; callers that read user input check first).
    [[nodiscard]] static std::string problem(const Vec3& lo, const Vec3& hi, double min_cell_size, std::array<bool, 3> periodic);

    [[nodiscard]] int num_cells() const noexcept { return n_[0] * n_[1] * n_[2]; }
    [[nodiscard]] const std::array<int, 3>& dims() const noexcept { return n_; }
    [[nodiscard]] const Vec3& lo() const noexcept { return lo_; }
    [[nodiscard]] const Vec3& hi() const noexcept { return hi_; }
    [[nodiscard]] const Vec3& cell_size() const noexcept { return h_; }
    [[nodiscard]] const std::array<bool, 3>& periodic() const noexcept { return periodic_; }
    [[nodiscard]] bool any_periodic() const noexcept { return any_periodic_; }

    [[nodiscard]] std::array<int, 3> coords_of(const Vec3& x) const noexcept;
    [[nodiscard]] int index(const std::array<int, 3>& c) const noexcept { return c[0] + n_[0] * (c[1] + n_[1] * c[2]); }
    [[nodiscard]] std::array<int, 3> coords(int cell) const noexcept;
    [[nodiscard]] int cell_of(const Vec3& x) const noexcept { return index(coords_of(x)); }

    /// The distinct cells of the 3x3x3 block around `cell` (itself included), periodic wrap
    /// applied, cells beyond a non-periodic boundary left out. Returns how many were written.
    int neighbor_cells(int cell, std::array<int, 27>& out) const noexcept;

    /// Position mapped into [lo, hi) along periodic directions (one period at most).
    [[nodiscard]] Vec3 wrap(Vec3 x) const noexcept;

    /// Displacement d mapped to its minimum image along periodic directions (inline: it is in
    /// the pair loop).
    [[nodiscard]] Vec3 minimum_image(Vec3 d) const noexcept
    {
        if (!any_periodic_) return d;
        for (int k = 0; k < 3; ++k) {
            if (!periodic_[k]) continue;
            if (d[k] > 0.5 * length_[k]) d[k] -= length_[k];
            else if (d[k] < -0.5 * length_[k]) d[k] += length_[k];
        }
        return d;
    }

private:
    Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Ones(), h_ = Vec3::Ones(), length_ = Vec3::Ones();
    std::array<int, 3> n_{{1, 1, 1}};
    std::array<bool, 3> periodic_{{false, false, false}};
    bool any_periodic_ = false;
};

}  // namespace wetdem
