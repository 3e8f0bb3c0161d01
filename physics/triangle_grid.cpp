#include "physics/triangle_grid.hpp"

#include "physics/closest_point_triangle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wetdem::physics {
namespace {

/// Relative slack of the listing distance (see the header): far above the rounding of a cell's
/// centre and of its distance, far below a cell.
constexpr double k_listing_slack = 1e-6;

}  // namespace

TriangleGrid::TriangleGrid(const TriangleMesh& mesh, double reach) : reach_(reach)
{
    if (!(reach > 0.0)) throw std::invalid_argument("TriangleGrid: reach must be > 0");
    const std::size_t n = mesh.size();
    std::vector<Vec3> box_lo(n), box_hi(n);
    Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
    for (std::size_t t = 0; t < n; ++t) {
        box_lo[t] = mesh.corner(t, 0).cwiseMin(mesh.corner(t, 1)).cwiseMin(mesh.corner(t, 2)) - Vec3::Constant(reach);
        box_hi[t] = mesh.corner(t, 0).cwiseMax(mesh.corner(t, 1)).cwiseMax(mesh.corner(t, 2)) + Vec3::Constant(reach);
        lo = lo.cwiseMin(box_lo[t]);
        hi = hi.cwiseMax(box_hi[t]);
    }
    if (n == 0) return;
    lo_ = lo;
    cell_ = 2.0 * reach;
    while (true) {
        for (int k = 0; k < 3; ++k)
            dims_[k] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((hi[k] - lo[k]) / cell_)));
        if (static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]) <= k_max_cells) break;
        cell_ *= 1.5;
    }
    const auto cells = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);
    // two passes over the cells of the boxes that a triangle comes near: count, then fill (in
    // triangle order: lists ascend)
    std::vector<std::uint32_t> count(cells + 1, 0);
    const double listed_within = (reach + 0.5 * std::sqrt(3.0) * cell_) * (1.0 + k_listing_slack);
    auto for_cells = [&](std::size_t t, auto&& visit) {
        std::array<std::int64_t, 3> a{}, b{};
        for (int k = 0; k < 3; ++k) {
            a[k] = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((box_lo[t][k] - lo_[k]) / cell_)), 0,
                                            dims_[k] - 1);
            b[k] = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((box_hi[t][k] - lo_[k]) / cell_)), 0,
                                            dims_[k] - 1);
        }
        for (std::int64_t i = a[0]; i <= b[0]; ++i)
            for (std::int64_t j = a[1]; j <= b[1]; ++j)
                for (std::int64_t k = a[2]; k <= b[2]; ++k) {
                    const Vec3 centre = lo_ + cell_ * Vec3(static_cast<double>(i) + 0.5, static_cast<double>(j) + 0.5,
                                                           static_cast<double>(k) + 0.5);
                    const ClosestPoint q = closest_point_on_triangle(centre, mesh.corner(t, 0), mesh.corner(t, 1),
                                                                     mesh.corner(t, 2));
                    if ((centre - q.point).squaredNorm() < listed_within * listed_within)
                        visit(static_cast<std::size_t>((i * dims_[1] + j) * dims_[2] + k));
                }
    };
    for (std::size_t t = 0; t < n; ++t) for_cells(t, [&](std::size_t c) { ++count[c + 1]; });
    for (std::size_t c = 0; c < cells; ++c) count[c + 1] += count[c];
    offsets_ = count;
    triangles_.assign(offsets_.back(), 0);
    for (std::size_t t = 0; t < n; ++t)
        for_cells(t, [&](std::size_t c) { triangles_[count[c]++] = static_cast<std::uint32_t>(t); });
}

bool TriangleGrid::cell_of(const Vec3& p, std::array<std::int64_t, 3>& c) const noexcept
{
    for (int k = 0; k < 3; ++k) {
        const double f = std::floor((p[k] - lo_[k]) / cell_);
        if (!(f >= 0.0) || f >= static_cast<double>(dims_[k])) return false;
        c[k] = static_cast<std::int64_t>(f);
    }
    return true;
}

void TriangleGrid::near(const Vec3& p, const std::uint32_t*& first, const std::uint32_t*& last) const noexcept
{
    std::array<std::int64_t, 3> c{};
    first = last = triangles_.data();
    if (triangles_.empty() || !cell_of(p, c)) return;
    const auto cell = static_cast<std::size_t>((c[0] * dims_[1] + c[1]) * dims_[2] + c[2]);
    first = triangles_.data() + offsets_[cell];
    last = triangles_.data() + offsets_[cell + 1];
}

}  // namespace wetdem::physics
