#include "parallel/migration.hpp"

#include "parallel/comm.hpp"

#include <cstring>
#include <stdexcept>

namespace wetdem::parallel {

std::size_t migrate(ParticleStore& store, const std::vector<int>& dest, std::uint32_t policy, MPI_Comm comm,
                    const PackPayload& pack, const UnpackPayload& unpack)
{
    if (store.num_ghost() != 0 || dest.size() != store.num_owned())
        throw std::logic_error("migrate: ghosts present or dest size != num_owned");
    const int me = rank(comm), n_ranks = size(comm);

    // Message per particle: [fields of the policy][payload size: uint64][payload bytes].
    std::vector<std::vector<std::byte>> send(n_ranks);
    std::vector<char> keep(store.num_owned(), 1);
    std::vector<std::byte> payload;
    std::size_t n_left = 0;
    for (std::size_t i = 0; i < store.num_owned(); ++i) {
        if (dest[i] == me) continue;
        keep[i] = 0;
        ++n_left;
        auto& buf = send[dest[i]];
        store.pack(i, policy, buf);
        payload.clear();
        pack(i, payload);
        const std::uint64_t bytes = payload.size();
        const std::size_t at = buf.size();
        buf.resize(at + sizeof(bytes) + payload.size());
        std::memcpy(buf.data() + at, &bytes, sizeof(bytes));
        if (!payload.empty()) std::memcpy(buf.data() + at + sizeof(bytes), payload.data(), payload.size());
    }
    const auto recv = exchange_bytes(send, comm);
    store.compact_owned(keep);
    for (const auto& buf : recv) {
        std::size_t offset = 0;
        while (offset < buf.size()) {
            offset = store.unpack_new_owned(policy, buf.data(), offset);
            std::uint64_t bytes = 0;
            std::memcpy(&bytes, buf.data() + offset, sizeof(bytes));
            offset += sizeof(bytes);
            unpack(store.num_owned() - 1, buf.data() + offset, bytes);
            offset += bytes;
        }
    }
    return n_left;
}

}  // namespace wetdem::parallel
