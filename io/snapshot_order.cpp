// Bucketing of records by key range for id-ordered collective output (see snapshot_order.hpp).
#include "io/snapshot_order.hpp"

#include "parallel/comm.hpp"

#include <limits>

namespace wetdem::io::detail {

std::vector<std::vector<std::byte>> exchange_by_bucket(const std::vector<std::uint64_t>& majors,
                                                       const std::vector<std::byte>& packed, std::size_t record_bytes,
                                                       MPI_Comm comm)
{
    const int n_ranks = parallel::size(comm);
    if (n_ranks == 1) return {packed};

    // global [lo, hi] of the keys in one reduction: max(hi) and max(~lo) = ~min(lo)
    std::uint64_t lo = std::numeric_limits<std::uint64_t>::max(), hi = 0;
    for (const std::uint64_t k : majors) {
        lo = std::min(lo, k);
        hi = std::max(hi, k);
    }
    std::vector<unsigned long long> range{hi, ~lo};
    parallel::allreduce(range, parallel::Op::Max, comm);
    hi = range[0];
    lo = ~range[1];

    std::vector<std::vector<std::byte>> send(static_cast<std::size_t>(n_ranks));
    if (lo <= hi) {
        // bucket width ceil((hi - lo + 1) / P) without overflow; bucket = (key - lo) / width < P
        const std::uint64_t width = (hi - lo) / static_cast<std::uint64_t>(n_ranks) + 1;
        for (std::size_t k = 0; k < majors.size(); ++k) {
            const auto dest = static_cast<std::size_t>((majors[k] - lo) / width);
            auto& buf = send[dest];
            buf.insert(buf.end(), packed.begin() + static_cast<std::ptrdiff_t>(k * record_bytes),
                       packed.begin() + static_cast<std::ptrdiff_t>((k + 1) * record_bytes));
        }
    }
    return parallel::exchange_bytes(send, comm);
}

h5::RowBlock rank_ordered_block(std::uint64_t count, MPI_Comm comm)
{
    const int n_ranks = parallel::size(comm), me = parallel::rank(comm);
    std::vector<unsigned long long> counts(static_cast<std::size_t>(n_ranks), 0);
    counts[static_cast<std::size_t>(me)] = count;
    parallel::allreduce(counts, parallel::Op::Sum, comm);  // an allgather of one number per rank
    h5::RowBlock block;
    block.count = count;
    for (int r = 0; r < n_ranks; ++r) {
        if (r < me) block.offset += counts[static_cast<std::size_t>(r)];
        block.total += counts[static_cast<std::size_t>(r)];
    }
    return block;
}

}  // namespace wetdem::io::detail
