#pragma once
// Domain decomposition: the cells of the grid form a graph (26-neighbourhood, periodic wrap),
// each vertex weighted by the work of its particles (parallel/work_model.hpp; at the first cut,
// before any contact is known, WorkWeights::particle per particle), each edge by the work on its
// two sides in particle units (a proxy for the pairs that would cross a cut there). METIS k-way
// cuts it into one part per rank. A new cut is relabelled so that each new part takes the number
// of the old part it overlaps most (in work), so a re-balance moves few particles.
#include "core/cell_grid.hpp"

#include <mpi.h>

#include <cstdint>
#include <vector>

namespace wetdem::parallel {

/// Part of every cell, from METIS (nparts == 1: all zero). Deterministic for the same input.
[[nodiscard]] std::vector<int> partition_cells(const CellGrid& grid, const std::vector<std::int64_t>& cell_work,
                                               int nparts);

/// Renumbers the parts of `fresh` so that each matches the part of `previous` it shares most
/// work with (greedy on the overlap matrix, largest overlaps first).
[[nodiscard]] std::vector<int> relabel_to_overlap(const std::vector<int>& fresh, const std::vector<int>& previous,
                                                  const std::vector<std::int64_t>& cell_work, int nparts);

/// Collective: sums the per-cell work of the owned particles over ranks, cuts on rank 0 and
/// broadcasts the cell -> rank map. With `previous` non-empty the parts are relabelled to it.
[[nodiscard]] std::vector<int> decompose(const CellGrid& grid, const std::vector<std::int64_t>& local_cell_work,
                                         const std::vector<int>& previous, MPI_Comm comm);

/// max / mean over ranks of each rank's work (1 = perfect balance; no work anywhere: 1). Collective.
[[nodiscard]] double load_imbalance(double rank_work, MPI_Comm comm);

}  // namespace wetdem::parallel
