#include "physics/granular_temperature.hpp"

#include <algorithm>
#include <stdexcept>

namespace wetdem::physics {

namespace {

Vec3 position(const FlowPoint& p) { return Vec3(p.x[0], p.x[1], p.x[2]); }
Vec3 velocity(const FlowPoint& p) { return Vec3(p.phi[0], p.phi[1], p.phi[2]); }

/// Indices of all points within `reach` of point i (i included), through a cell grid of edge
/// >= the largest reach, or by looking at every point when the box is too small for one.
class NeighbourSearch {
public:
    NeighbourSearch(const std::vector<FlowPoint>& points, double max_reach, const CellGrid& domain)
        : points_(points), domain_(domain)
    {
        try {
            grid_ = CellGrid(domain.lo(), domain.hi(), max_reach, domain.periodic());
        } catch (const std::invalid_argument&) {  // no grid of cells of this reach (not a positive finite number)
            brute_force_ = true;
            return;
        }
        cell_start_.assign(static_cast<std::size_t>(grid_.num_cells()) + 1, 0);
        std::vector<int> cell_of(points.size());
        for (std::size_t k = 0; k < points.size(); ++k) {
            cell_of[k] = grid_.cell_of(domain.wrap(position(points[k])));
            ++cell_start_[static_cast<std::size_t>(cell_of[k]) + 1];
        }
        for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
        items_.resize(points.size());
        std::vector<std::size_t> fill(cell_start_.begin(), cell_start_.end() - 1);
        for (std::size_t k = 0; k < points.size(); ++k) items_[fill[static_cast<std::size_t>(cell_of[k])]++] = k;
        home_ = std::move(cell_of);
    }

    void within(std::size_t i, double reach, std::vector<std::size_t>& out) const
    {
        out.clear();
        const Vec3 xi = position(points_[i]);
        auto consider = [&](std::size_t j) {
            if (domain_.minimum_image(position(points_[j]) - xi).squaredNorm() <= reach * reach) out.push_back(j);
        };
        if (brute_force_) {
            for (std::size_t j = 0; j < points_.size(); ++j) consider(j);
            return;
        }
        std::array<int, 27> cells{};
        const int n = grid_.neighbor_cells(home_[i], cells);
        for (int c = 0; c < n; ++c) {
            const auto cell = static_cast<std::size_t>(cells[static_cast<std::size_t>(c)]);
            for (std::size_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) consider(items_[k]);
        }
    }

private:
    const std::vector<FlowPoint>& points_;
    const CellGrid& domain_;
    CellGrid grid_;
    bool brute_force_ = false;
    std::vector<std::size_t> cell_start_, items_;
    std::vector<int> home_;
};

}  // namespace

std::vector<double> granular_temperature(const std::vector<FlowPoint>& points, std::size_t n_measured,
                                         const std::vector<double>& reach, const CellGrid& domain)
{
    const double max_reach = reach.empty() ? 0.0 : *std::max_element(reach.begin(), reach.end());
    std::vector<double> temperature(n_measured, 0.0);
    if (n_measured == 0 || !(max_reach > 0.0)) return temperature;
    const NeighbourSearch search(points, max_reach, domain);
    std::vector<std::size_t> near;
    for (std::size_t i = 0; i < n_measured; ++i) {
        search.within(i, reach[i], near);
        std::sort(near.begin(), near.end(), [&](std::size_t a, std::size_t b) { return points[a].gid < points[b].gid; });
        Vec3 sum = Vec3::Zero();
        for (const std::size_t j : near) sum += velocity(points[j]);
        const Vec3 fluctuation = velocity(points[i]) - sum / static_cast<double>(near.size());
        temperature[i] = 0.5 * fluctuation.squaredNorm();
    }
    return temperature;
}

}  // namespace wetdem::physics
