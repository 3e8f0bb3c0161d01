#pragma once
// Copies of other ranks' particles within a given reach of this rank's cells, for observables
// that look further than the interaction range (the granular temperature's 3 radii): unlike the
// halo, which reaches one cell, the reach here is any distance, and the copies are plain records
// made for one measurement, not ghosts in the store.
//
// Owned particle i is sent to every rank that owns a cell overlapping the cube of half-edge
// `reach` around x_i (periodic directions wrap). So every particle within `reach` of a particle
// that this rank owns arrives here (a cube contains the sphere).
#include "core/cell_grid.hpp"
#include "parallel/comm.hpp"

#include <mpi.h>

#include <cstring>
#include <type_traits>
#include <vector>

namespace wetdem::parallel {

/// The ranks other than `me` owning a cell that overlaps the cube [x - reach, x + reach]^3,
/// ascending, each once (written into `ranks`, which is cleared first).
void ranks_within_reach(const Vec3& x, double reach, const CellGrid& grid, const std::vector<int>& cell_owner, int me,
                        std::vector<int>& ranks);

/// Sends record k (of position positions[k]) to every rank ranks_within_reach() names and
/// returns what the other ranks sent here, in rank order, each rank's records in its order.
/// Record must be trivially copyable. Collective.
template <class Record>
[[nodiscard]] std::vector<Record> exchange_nearby(const std::vector<Record>& records, const std::vector<Vec3>& positions,
                                                  double reach, const CellGrid& grid, const std::vector<int>& cell_owner,
                                                  MPI_Comm comm)
{
    static_assert(std::is_trivially_copyable_v<Record>);
    const int me = rank(comm);
    std::vector<std::vector<std::byte>> send(static_cast<std::size_t>(size(comm)));
    std::vector<int> to;
    for (std::size_t k = 0; k < records.size(); ++k) {
        ranks_within_reach(positions[k], reach, grid, cell_owner, me, to);
        for (const int r : to) {
            std::vector<std::byte>& out = send[static_cast<std::size_t>(r)];
            const std::size_t at = out.size();
            out.resize(at + sizeof(Record));
            std::memcpy(out.data() + at, &records[k], sizeof(Record));
        }
    }
    const std::vector<std::vector<std::byte>> received = exchange_bytes(send, comm);
    std::vector<Record> copies;
    for (const std::vector<std::byte>& bytes : received) {
        const std::size_t n = bytes.size() / sizeof(Record);
        const std::size_t at = copies.size();
        copies.resize(at + n);
        if (n > 0) std::memcpy(&copies[at], bytes.data(), n * sizeof(Record));
    }
    return copies;
}

}  // namespace wetdem::parallel
