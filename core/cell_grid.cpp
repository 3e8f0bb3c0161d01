#include "core/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace wetdem {

namespace {

std::string short_text(double x)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", x);
    return text;
}

}  // namespace

std::string CellGrid::problem(const Vec3& lo, const Vec3& hi, double min_cell_size, std::array<bool, 3> /*periodic: a period may hold 1 cell*/)
{
    if (!(min_cell_size > 0.0 && std::isfinite(min_cell_size))) return "the cell size must be a positive finite number";
    double cells = 1.0;
    for (int k = 0; k < 3; ++k) {
        const double length = hi[k] - lo[k];
        if (!(length > 0.0 && std::isfinite(length))) return "hi must exceed lo by a finite length in every direction";
        cells *= std::max(1.0, std::floor(length / min_cell_size));
    }
    if (cells > k_max_cells)
        return short_text(cells) + " cells of " + short_text(min_cell_size) + " m, more than " +
               std::to_string(static_cast<long long>(k_max_cells)) + " (the domain is far larger than its particles need)";
    return "";
}

CellGrid::CellGrid(const Vec3& lo, const Vec3& hi, double min_cell_size, std::array<bool, 3> periodic)
    : lo_(lo), hi_(hi), length_(hi - lo), periodic_(periodic), any_periodic_(periodic[0] || periodic[1] || periodic[2])
{
    if (const std::string p = problem(lo, hi, min_cell_size, periodic); !p.empty()) throw std::invalid_argument("CellGrid: " + p);
    for (int k = 0; k < 3; ++k) {
        n_[k] = std::max(1, static_cast<int>(std::floor(length_[k] / min_cell_size)));
        h_[k] = length_[k] / n_[k];
    }
}

std::array<int, 3> CellGrid::coords_of(const Vec3& x) const noexcept
{
    std::array<int, 3> c{};
    for (int k = 0; k < 3; ++k) {
        const double t = std::floor((x[k] - lo_[k]) / h_[k]);
        // NaN and far-away points land in a boundary cell; audits report non-finite values.
        c[k] = t >= n_[k] ? n_[k] - 1 : (t >= 0.0 ? static_cast<int>(t) : 0);
    }
    return c;
}

std::array<int, 3> CellGrid::coords(int cell) const noexcept
{
    return {cell % n_[0], (cell / n_[0]) % n_[1], cell / (n_[0] * n_[1])};
}

int CellGrid::neighbor_cells(int cell, std::array<int, 27>& out) const noexcept
{
    const auto c = coords(cell);
    int count = 0;
    for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                std::array<int, 3> m{c[0] + dx, c[1] + dy, c[2] + dz};
                bool inside = true;
                for (int k = 0; k < 3; ++k) {
                    if (m[k] >= 0 && m[k] < n_[k]) continue;
                    if (!periodic_[k]) { inside = false; break; }
                    m[k] = (m[k] + n_[k]) % n_[k];
                }
                if (!inside) continue;
                const int idx = index(m);
                if (std::find(out.begin(), out.begin() + count, idx) == out.begin() + count) out[count++] = idx;
            }
    return count;
}

Vec3 CellGrid::wrap(Vec3 x) const noexcept
{
    for (int k = 0; k < 3; ++k) {
        if (!periodic_[k]) continue;
        if (x[k] >= hi_[k]) x[k] -= length_[k];
        else if (x[k] < lo_[k]) x[k] += length_[k];
    }
    return x;
}


}  // namespace wetdem
