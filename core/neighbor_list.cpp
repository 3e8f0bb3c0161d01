#include "core/neighbor_list.hpp"

#include <algorithm>

namespace wetdem {

const Incidence* NeighborList::find_incidence(const ParticleStore& store, std::size_t i, GlobalId partner) const noexcept
{
    auto partner_gid = [&](const Incidence& e) { return store.gid[e.is_first ? second[e.pair] : first[e.pair]]; };
    const Incidence* e = std::lower_bound(incident_begin(i), incident_end(i), partner,
                                          [&](const Incidence& x, GlobalId gid) { return partner_gid(x) < gid; });
    return e != incident_end(i) && partner_gid(*e) == partner ? e : nullptr;
}

void NeighborList::build(const ParticleStore& store, const CellGrid& grid, double margin,
                         const std::vector<std::pair<std::uint32_t, std::uint32_t>>& extra)
{
    ++builds_;
    const std::size_t n = store.size(), n_owned = store.num_owned();
    const int n_cells = grid.num_cells();

    // Bin every particle (owned and ghost) by counting sort on its cell.
    cell_of_.resize(n);
    cell_start_.assign(static_cast<std::size_t>(n_cells) + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        cell_of_[i] = static_cast<std::uint32_t>(grid.cell_of(store.x[i]));
        ++cell_start_[cell_of_[i] + 1];
    }
    for (int c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
    cell_items_.resize(n);
    {
        std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
        for (std::size_t i = 0; i < n; ++i) cell_items_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    }

    first.clear();
    second.clear();
    std::array<int, 27> stencil{};
    int count = 0, stencil_cell = -1;  // owned particles come sorted by cell: one stencil per cell
    for (std::size_t i = 0; i < n_owned; ++i) {
        if (static_cast<int>(cell_of_[i]) != stencil_cell) {
            stencil_cell = static_cast<int>(cell_of_[i]);
            count = grid.neighbor_cells(stencil_cell, stencil);
        }
        for (int s = 0; s < count; ++s) {
            const int c = stencil[s];
            for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
                const std::uint32_t j = cell_items_[k];
                if (j == i || (j < n_owned && j < i)) continue;  // owned pairs once, from the lower index
                const double reach = store.radius[i] + store.radius[j] + margin;
                if (grid.minimum_image(store.x[i] - store.x[j]).squaredNorm() >= reach * reach) continue;
                const bool i_first = store.gid[i] < store.gid[j];
                first.push_back(static_cast<std::uint32_t>(i_first ? i : j));
                second.push_back(static_cast<std::uint32_t>(i_first ? j : i));
            }
        }
    }

    for (const auto& [i, j] : extra) {
        const double reach = store.radius[i] + store.radius[j] + margin;
        const bool listed = grid.minimum_image(store.x[i] - store.x[j]).squaredNorm() < reach * reach &&
                            (i < n_owned || j < n_owned);
        if (listed || (i >= n_owned && j >= n_owned)) continue;
        const bool i_first = store.gid[i] < store.gid[j];
        first.push_back(i_first ? i : j);
        second.push_back(i_first ? j : i);
    }

    // Pairs of two owned particles first (stable: each part keeps the build order).
    {
        std::vector<std::uint32_t> f, g;
        f.reserve(first.size());
        g.reserve(first.size());
        for (int ghost_part = 0; ghost_part < 2; ++ghost_part) {
            for (std::size_t p = 0; p < first.size(); ++p) {
                const bool with_ghost = first[p] >= n_owned || second[p] >= n_owned;
                if (with_ghost != (ghost_part == 1)) continue;
                f.push_back(first[p]);
                g.push_back(second[p]);
            }
            if (ghost_part == 0) num_local_ = f.size();
        }
        first.swap(f);
        second.swap(g);
    }

    // Incidence of owned particles, sorted by partner gid.
    offset.assign(n_owned + 1, 0);
    for (std::size_t p = 0; p < first.size(); ++p) {
        if (first[p] < n_owned) ++offset[first[p] + 1];
        if (second[p] < n_owned) ++offset[second[p] + 1];
    }
    for (std::size_t i = 0; i < n_owned; ++i) offset[i + 1] += offset[i];
    incidence.resize(offset[n_owned]);
    {
        std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
        for (std::size_t p = 0; p < first.size(); ++p) {
            const auto pu = static_cast<std::uint32_t>(p);
            if (first[p] < n_owned) incidence[fill[first[p]]++] = {pu, 1};
            if (second[p] < n_owned) incidence[fill[second[p]]++] = {pu, 0};
        }
    }
    for (std::size_t i = 0; i < n_owned; ++i) {
        auto partner_gid = [&](const Incidence& e) { return store.gid[e.is_first ? second[e.pair] : first[e.pair]]; };
        std::sort(incidence.begin() + offset[i], incidence.begin() + offset[i + 1],
                  [&](const Incidence& a, const Incidence& b) { return partner_gid(a) < partner_gid(b); });
    }
    slot_first.assign(first.size(), dump_slot());
    slot_second.assign(first.size(), dump_slot());
    for (std::size_t e = 0; e < incidence.size(); ++e)
        (incidence[e].is_first ? slot_first : slot_second)[incidence[e].pair] = static_cast<std::uint32_t>(e);
}

}  // namespace wetdem
