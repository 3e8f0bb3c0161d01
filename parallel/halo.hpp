#pragma once
// Ghost (halo) exchange. A rank sends each owned particle as a ghost to every other rank that
// owns a cell in the 3x3x3 block around the particle's cell; the cell edge is at least the
// interaction range, so every partner of an owned particle is then present locally.
//
// build() runs at each neighbour-list rebuild: it decides the exports, sends the full ghost
// fields and appends the imports after the owned particles, grouped by source rank. update()
// runs every other step: it refreshes the moving fields of the same ghosts, in the same order.
// The plan knows local indices, ranks and bytes only, never physics.
#include "core/cell_grid.hpp"
#include "core/particle_store.hpp"
#include "parallel/records.hpp"

#include <mpi.h>

#include <cstdint>
#include <vector>

namespace wetdem::parallel {

class Halo {
public:
    /// \pre store has no ghosts; cell_owner[c] is the rank owning cell c (same on all ranks)
    /// \post store holds the ghosts after its owned particles. Collective.
    void build(ParticleStore& store, const CellGrid& grid, const std::vector<int>& cell_owner, MPI_Comm comm);

    /// \pre build() was called and owned particles were not reordered since
    /// \post every ghost holds its owner's current position, velocity, angular velocity and film.
    void update(ParticleStore& store) const
    {
        start_update(store);
        finish_update(store);
    }
    /// update() in two halves, so that work on owned particles only can run while the messages
    /// travel: start_update packs and posts them, finish_update waits and unpacks (a no-op when
    /// nothing was started). Ghost fields must not be read in between.
    void start_update(ParticleStore& store) const;
    void finish_update(ParticleStore& store) const;

    /// Sends the records to_owner[k] to ghost_source_ranks()[k] (the owners of this rank's
    /// ghosts) and returns, concatenated in rank order, what the ranks holding this rank's
    /// particles as ghosts sent here. Collective over the halo neighbours.
    template <class Record>
    [[nodiscard]] std::vector<Record> send_to_ghost_owners(const std::vector<std::vector<Record>>& to_owner) const
    {
        std::vector<std::vector<std::byte>> bytes(to_owner.size());
        for (std::size_t k = 0; k < to_owner.size(); ++k) append_records(bytes[k], to_owner[k]);
        const std::vector<std::byte> in = send_bytes_to_ghost_owners(bytes);
        return records_from<Record>(in.data(), in.size());
    }

    /// Ranks that own this rank's ghosts, and which of them owns ghost slot `slot`.
    [[nodiscard]] const std::vector<int>& ghost_source_ranks() const noexcept { return recv_ranks_; }
    [[nodiscard]] std::size_t ghost_source_index(std::size_t slot) const noexcept;

    [[nodiscard]] std::size_t num_export() const noexcept;
    [[nodiscard]] std::size_t bytes_per_update() const noexcept { return num_export() * update_bytes_; }
    [[nodiscard]] std::size_t num_neighbor_ranks() const noexcept { return send_ranks_.size(); }

private:
    [[nodiscard]] std::vector<std::byte> send_bytes_to_ghost_owners(const std::vector<std::vector<std::byte>>& to_owner) const;

    MPI_Comm comm_ = MPI_COMM_NULL;
    std::vector<int> send_ranks_, recv_ranks_;
    std::vector<std::vector<std::uint32_t>> send_index_;  // per send rank, local indices
    std::vector<std::size_t> recv_first_, recv_count_;    // per recv rank, ghost slots
    std::size_t update_bytes_ = 0;
    mutable std::vector<std::vector<std::byte>> send_buf_, recv_buf_;
    mutable std::vector<MPI_Request> requests_;
    mutable bool update_pending_ = false;
};

}  // namespace wetdem::parallel
