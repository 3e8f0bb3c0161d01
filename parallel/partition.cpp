#include "parallel/partition.hpp"

#include "parallel/comm.hpp"
#include "parallel/work_model.hpp"

#include <metis.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <tuple>

namespace wetdem::parallel {

static_assert(sizeof(idx_t) * 8 == IDXTYPEWIDTH, "METIS idx_t width");

std::vector<int> partition_cells(const CellGrid& grid, const std::vector<std::int64_t>& cell_work, int nparts)
{
    const int n = grid.num_cells();
    if (static_cast<int>(cell_work.size()) != n) throw std::invalid_argument("partition_cells: work size");
    if (nparts <= 1) return std::vector<int>(static_cast<std::size_t>(n), 0);

    // METIS sums the weights in idx_t (32 bits): past 2^30 in all, the work is cut in coarser units.
    std::int64_t total = 0;
    for (const std::int64_t w : cell_work) total += w;
    const std::int64_t unit = 1 + total / (std::int64_t{1} << 30);
    // Empty cells weigh 1 so that the empty space, where particles may go, is split too.
    std::vector<idx_t> xadj(static_cast<std::size_t>(n) + 1, 0), adjncy, vwgt(n), adjwgt;
    std::array<int, 27> stencil{};
    for (int c = 0; c < n; ++c) {
        vwgt[c] = static_cast<idx_t>(1 + cell_work[c] / unit);
        const int count = grid.neighbor_cells(c, stencil);
        std::sort(stencil.begin(), stencil.begin() + count);
        for (int s = 0; s < count; ++s) {
            if (stencil[s] == c) continue;
            adjncy.push_back(stencil[s]);
            adjwgt.push_back(static_cast<idx_t>(1 + (cell_work[c] + cell_work[stencil[s]]) / WorkWeights::particle / unit));
        }
        xadj[c + 1] = static_cast<idx_t>(adjncy.size());
    }
    idx_t nvtxs = n, ncon = 1, np = nparts, objval = 0;
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_SEED] = 1;
    options[METIS_OPTION_CONTIG] = 0;
    std::vector<idx_t> part(n, 0);
    const int rc = METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), vwgt.data(), nullptr, adjwgt.data(),
                                       &np, nullptr, nullptr, options, &objval, part.data());
    if (rc != METIS_OK) throw std::runtime_error("METIS_PartGraphKway failed with code " + std::to_string(rc));
    return {part.begin(), part.end()};
}

std::vector<int> relabel_to_overlap(const std::vector<int>& fresh, const std::vector<int>& previous,
                                    const std::vector<std::int64_t>& cell_work, int nparts)
{
    std::vector<std::int64_t> overlap(static_cast<std::size_t>(nparts) * nparts, 0);
    for (std::size_t c = 0; c < fresh.size(); ++c) overlap[fresh[c] * nparts + previous[c]] += cell_work[c];
    std::vector<std::tuple<std::int64_t, int, int>> candidates;  // (-overlap, new, old): deterministic order
    for (int a = 0; a < nparts; ++a)
        for (int b = 0; b < nparts; ++b) candidates.emplace_back(-overlap[a * nparts + b], a, b);
    std::sort(candidates.begin(), candidates.end());
    std::vector<int> label(nparts, -1);
    std::vector<char> taken(nparts, 0);
    for (const auto& [neg, a, b] : candidates) {
        if (label[a] >= 0 || taken[b]) continue;
        label[a] = b;
        taken[b] = 1;
    }
    std::vector<int> out(fresh.size());
    for (std::size_t c = 0; c < fresh.size(); ++c) out[c] = label[fresh[c]];
    return out;
}

std::vector<int> decompose(const CellGrid& grid, const std::vector<std::int64_t>& local_cell_work,
                           const std::vector<int>& previous, MPI_Comm comm)
{
    std::vector<std::int64_t> work = local_cell_work;
    allreduce(work, Op::Sum, comm);
    const int n_ranks = size(comm);
    std::vector<int> owner;
    std::string error;
    if (rank(comm) == 0) {
        try {
            owner = partition_cells(grid, work, n_ranks);
            if (!previous.empty()) owner = relabel_to_overlap(owner, previous, work, n_ranks);
        } catch (const std::exception& e) {
            error = e.what();
        }
    }
    broadcast(error, 0, comm);
    if (!error.empty()) throw std::runtime_error("decomposition: " + error);
    broadcast(owner, 0, comm);
    return owner;
}

double load_imbalance(double rank_work, MPI_Comm comm)
{
    const double max = allreduce(rank_work, Op::Max, comm), sum = allreduce(rank_work, Op::Sum, comm);
    return sum > 0.0 ? max * size(comm) / sum : 1.0;
}

}  // namespace wetdem::parallel
