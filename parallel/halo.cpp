#include "parallel/halo.hpp"

#include "parallel/comm.hpp"

#include <algorithm>
#include <stdexcept>

namespace wetdem::parallel {

void Halo::build(ParticleStore& store, const CellGrid& grid, const std::vector<int>& cell_owner, MPI_Comm comm)
{
    if (store.num_ghost() != 0) throw std::logic_error("Halo::build: ghosts present");
    comm_ = comm;
    const int me = rank(comm), n_ranks = size(comm);

    // 1. exports: each owned particle once to each other rank owning a nearby cell
    std::vector<std::vector<std::uint32_t>> exports(n_ranks);
    std::array<int, 27> stencil{};
    std::array<int, 27> targets{};
    for (std::size_t i = 0; i < store.num_owned(); ++i) {
        const int count = grid.neighbor_cells(grid.cell_of(store.x[i]), stencil);
        int n_targets = 0;
        for (int s = 0; s < count; ++s) {
            const int r = cell_owner[stencil[s]];
            if (r == me || std::find(targets.begin(), targets.begin() + n_targets, r) != targets.begin() + n_targets) continue;
            targets[n_targets++] = r;
            exports[r].push_back(static_cast<std::uint32_t>(i));
        }
    }

    // 2. send the full ghost fields
    std::vector<std::vector<std::byte>> send(n_ranks);
    for (int r = 0; r < n_ranks; ++r)
        for (auto i : exports[r]) store.pack(i, on_ghost_create, send[r]);
    const auto recv = exchange_bytes(send, comm);

    // 3. append the imports, grouped by source rank
    const std::size_t create_bytes = store.bytes_per_particle(on_ghost_create);
    std::size_t n_ghost = 0;
    for (const auto& buf : recv) n_ghost += buf.size() / create_bytes;
    store.resize_ghosts(n_ghost);
    send_ranks_.clear();
    recv_ranks_.clear();
    send_index_.clear();
    recv_first_.clear();
    recv_count_.clear();
    std::size_t slot = store.num_owned();
    for (int r = 0; r < n_ranks; ++r) {
        if (!exports[r].empty()) {
            send_ranks_.push_back(r);
            send_index_.push_back(std::move(exports[r]));
        }
        const std::size_t count = recv[r].size() / create_bytes;
        if (count == 0) continue;
        recv_ranks_.push_back(r);
        recv_first_.push_back(slot);
        recv_count_.push_back(count);
        std::size_t offset = 0;
        for (std::size_t k = 0; k < count; ++k) offset = store.unpack(slot++, on_ghost_create, recv[r].data(), offset);
    }
    update_bytes_ = store.bytes_per_particle(on_ghost_update);
    send_buf_.resize(send_ranks_.size());
    recv_buf_.resize(recv_ranks_.size());
    for (std::size_t k = 0; k < recv_ranks_.size(); ++k) recv_buf_[k].resize(recv_count_[k] * update_bytes_);
}

void Halo::start_update(ParticleStore& store) const
{
    constexpr int tag = 7002;
    requests_.clear();
    for (std::size_t k = 0; k < recv_ranks_.size(); ++k) {
        requests_.emplace_back();
        check_mpi(MPI_Irecv(recv_buf_[k].data(), static_cast<int>(recv_buf_[k].size()), MPI_BYTE, recv_ranks_[k], tag,
                            comm_, &requests_.back()),
                  "MPI_Irecv");
    }
    for (std::size_t k = 0; k < send_ranks_.size(); ++k) {
        store.pack_columns(send_index_[k], on_ghost_update, send_buf_[k]);
        requests_.emplace_back();
        check_mpi(MPI_Isend(send_buf_[k].data(), static_cast<int>(send_buf_[k].size()), MPI_BYTE, send_ranks_[k], tag,
                            comm_, &requests_.back()),
                  "MPI_Isend");
    }
    update_pending_ = true;
}

void Halo::finish_update(ParticleStore& store) const
{
    if (!update_pending_) return;
    update_pending_ = false;
    check_mpi(MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
    for (std::size_t k = 0; k < recv_ranks_.size(); ++k)
        store.unpack_columns(recv_first_[k], recv_count_[k], on_ghost_update, recv_buf_[k].data());
}

std::size_t Halo::ghost_source_index(std::size_t slot) const noexcept
{
    std::size_t k = 0;
    while (k + 1 < recv_first_.size() && slot >= recv_first_[k + 1]) ++k;
    return k;
}

std::vector<std::byte> Halo::send_bytes_to_ghost_owners(const std::vector<std::vector<std::byte>>& to_owner) const
{
    constexpr int tag = 7003;
    requests_.clear();
    for (std::size_t k = 0; k < recv_ranks_.size(); ++k) {
        requests_.emplace_back();
        check_mpi(MPI_Isend(to_owner[k].data(), static_cast<int>(to_owner[k].size()), MPI_BYTE, recv_ranks_[k], tag,
                            comm_, &requests_.back()),
                  "MPI_Isend");
    }
    std::vector<std::byte> received;
    for (const int source : send_ranks_) {  // they hold our particles as ghosts
        MPI_Status status;
        check_mpi(MPI_Probe(source, tag, comm_, &status), "MPI_Probe");
        int bytes = 0;
        check_mpi(MPI_Get_count(&status, MPI_BYTE, &bytes), "MPI_Get_count");
        const std::size_t at = received.size();
        received.resize(at + static_cast<std::size_t>(bytes));
        check_mpi(MPI_Recv(received.data() + at, bytes, MPI_BYTE, source, tag, comm_, MPI_STATUS_IGNORE), "MPI_Recv");
    }
    check_mpi(MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
    return received;
}

std::size_t Halo::num_export() const noexcept
{
    std::size_t n = 0;
    for (const auto& list : send_index_) n += list.size();
    return n;
}

}  // namespace wetdem::parallel
