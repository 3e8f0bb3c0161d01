#pragma once
// Domain decomposition: the cells of the grid form a graph (26-neighbourhood, periodic wrap),
// each vertex weighted by the particles in its cell, each edge by the particles on its two
// sides (a proxy for the pairs that would cross a cut there). METIS k-way cuts it into one part
// per rank. A new cut is relabelled so that each new part takes the number of the old part it
// overlaps most (in particles), so a re-balance moves few particles.
#include "core/cell_grid.hpp"

#include <mpi.h>

#include <cstdint>
#include <vector>

namespace wetdem::parallel {

/// Part of every cell, from METIS (nparts == 1: all zero). Deterministic for the same input.
[[nodiscard]] std::vector<int> partition_cells(const CellGrid& grid, const std::vector<std::int64_t>& cell_counts,
                                               int nparts);

/// Renumbers the parts of `fresh` so that each matches the part of `previous` it shares most
/// particles with (greedy on the overlap matrix, largest overlaps first).
[[nodiscard]] std::vector<int> relabel_to_overlap(const std::vector<int>& fresh, const std::vector<int>& previous,
                                                  const std::vector<std::int64_t>& cell_counts, int nparts);

/// Collective: sums the per-cell counts of owned particles over ranks, cuts on rank 0 and
/// broadcasts the cell -> rank map. With `previous` non-empty the parts are relabelled to it.
[[nodiscard]] std::vector<int> decompose(const CellGrid& grid, const std::vector<std::int64_t>& local_cell_counts,
                                         const std::vector<int>& previous, MPI_Comm comm);

/// max / mean of the owned-particle counts over ranks (1 = perfect balance). Collective.
[[nodiscard]] double load_imbalance(std::size_t num_owned, MPI_Comm comm);

}  // namespace wetdem::parallel
