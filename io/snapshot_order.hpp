#pragma once
// Global id order for collective output, without gathering anything on one rank.
//
// Records (a particle, a contact) carry a key (major, minor), e.g. (gid, 0) or the two ids of a
// contact. order_by_key() redistributes them so that rank r holds the r-th contiguous piece of
// the globally sorted sequence, and tells each rank where its piece starts. Each rank then writes
// its piece as one contiguous block of rows (one collective write per dataset, see
// h5::write_rows).
//
// Scheme (bucketing by key range): the global range [min, max] of the major keys is cut into P
// equal intervals (one MPI_MAX allreduce of {max, ~min}); every record goes to the rank of its
// interval (one sparse all-to-all), each rank sorts what it received, and one allgather of the
// counts gives every rank its first row. Memory per rank: the records it owns plus the ones it
// receives (O(N / P) for ids spread evenly, as wetdem's are: 1..N), and P counts; nothing of size
// N is held anywhere. Uneven ids only unbalance the writers, never the result.
#include "io/hdf5_common.hpp"

#include <mpi.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>
#include <vector>

namespace wetdem::io {

struct OrderKey {
    std::uint64_t major = 0, minor = 0;
    bool operator<(const OrderKey& o) const noexcept { return major != o.major ? major < o.major : minor < o.minor; }
    bool operator==(const OrderKey& o) const noexcept { return major == o.major && minor == o.minor; }
};

namespace detail {

/// Destination rank of every major key, and the exchange of the packed records (bytes).
/// \pre collective over comm
std::vector<std::vector<std::byte>> exchange_by_bucket(const std::vector<std::uint64_t>& majors,
                                                       const std::vector<std::byte>& packed, std::size_t record_bytes,
                                                       MPI_Comm comm);

/// Row block of `count` local rows in rank order (allgather of the counts). Collective.
h5::RowBlock rank_ordered_block(std::uint64_t count, MPI_Comm comm);

}  // namespace detail

/// Redistributes `records` over the ranks of comm and sorts them by key(record): on return this
/// rank holds rows [block.offset, block.offset + block.count) of the global order. Equal keys
/// keep no particular order. Collective.
template <class Record, class KeyFn>
std::vector<Record> order_by_key(const std::vector<Record>& records, KeyFn key, h5::RowBlock& block, MPI_Comm comm)
{
    static_assert(std::is_trivially_copyable_v<Record>, "order_by_key moves records as bytes");
    std::vector<std::uint64_t> majors(records.size());
    for (std::size_t k = 0; k < records.size(); ++k) majors[k] = key(records[k]).major;
    std::vector<std::byte> packed(records.size() * sizeof(Record));
    if (!records.empty()) std::memcpy(packed.data(), records.data(), packed.size());
    const auto received = detail::exchange_by_bucket(majors, packed, sizeof(Record), comm);

    std::vector<Record> mine;
    for (const auto& buf : received) {
        const std::size_t n = buf.size() / sizeof(Record);
        const std::size_t at = mine.size();
        mine.resize(at + n);
        if (n > 0) std::memcpy(static_cast<void*>(mine.data() + at), buf.data(), n * sizeof(Record));
    }
    std::sort(mine.begin(), mine.end(), [&key](const Record& a, const Record& b) { return key(a) < key(b); });
    block = detail::rank_ordered_block(mine.size(), comm);
    return mine;
}

}  // namespace wetdem::io
