// The plan of the id order for collective output and the moves of columns along it (see
// snapshot_order.hpp).
#include "io/snapshot_order.hpp"

#include "parallel/comm.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace wetdem::io {

namespace {

/// The rank of each major key's bucket: [min, max] of all ranks' keys cut into P equal intervals.
/// Collective (one allreduce on more than one rank).
std::vector<std::size_t> bucket_ranks(const std::vector<OrderKey>& keys, MPI_Comm comm)
{
    const auto n_ranks = static_cast<std::uint64_t>(parallel::size(comm));
    if (n_ranks == 1) return std::vector<std::size_t>(keys.size(), 0);  // (and the width below would overflow for the full range)
    std::uint64_t lo = std::numeric_limits<std::uint64_t>::max(), hi = 0;
    for (const OrderKey& k : keys) {
        lo = std::min(lo, k.major);
        hi = std::max(hi, k.major);
    }
    std::vector<unsigned long long> range{hi, ~lo};  // max(hi) and max(~lo) = ~min(lo)
    parallel::allreduce(range, parallel::Op::Max, comm);
    hi = range[0];
    lo = ~range[1];
    std::vector<std::size_t> dest(keys.size(), 0);
    if (lo > hi) return dest;  // no keys anywhere
    // bucket width ceil((hi - lo + 1) / P) without overflow; bucket = (key - lo) / width < P
    const std::uint64_t width = (hi - lo) / n_ranks + 1;
    for (std::size_t k = 0; k < keys.size(); ++k) dest[k] = static_cast<std::size_t>((keys[k].major - lo) / width);
    return dest;
}

}  // namespace

KeyOrder::KeyOrder(const std::vector<OrderKey>& keys, MPI_Comm comm) : comm_(comm), records_(keys.size())
{
    // Each buffer below is sized exactly and freed as soon as it is used: the plan is made for
    // every particle and every contact of a snapshot or checkpoint at once.
    const auto n_ranks = static_cast<std::size_t>(parallel::size(comm));
    std::vector<std::size_t> dest = bucket_ranks(keys, comm);
    send_count_.assign(n_ranks, 0);
    for (const std::size_t d : dest) ++send_count_[d];
    send_order_.resize(records_);  // the records by destination rank, in record order (a counting sort)
    {
        std::vector<std::size_t> next(n_ranks, 0);
        for (std::size_t r = 1; r < n_ranks; ++r) next[r] = next[r - 1] + send_count_[r - 1];
        for (std::size_t k = 0; k < records_; ++k) send_order_[next[dest[k]]++] = k;
    }

    std::vector<std::vector<std::byte>> send(n_ranks);
    for (std::size_t r = 0; r < n_ranks; ++r) send[r].reserve(send_count_[r] * sizeof(OrderKey));
    for (const std::size_t k : send_order_) {
        auto& buf = send[dest[k]];
        const auto* p = reinterpret_cast<const std::byte*>(&keys[k]);
        buf.insert(buf.end(), p, p + sizeof(OrderKey));
    }
    std::vector<std::size_t>().swap(dest);
    std::vector<std::vector<std::byte>> received = n_ranks == 1 ? std::move(send) : parallel::exchange_bytes(send, comm);
    std::vector<std::vector<std::byte>>().swap(send);

    // the keys as received, sources in rank order, each in its send order: ordering equal keys by
    // their place here orders them by the rank and index of the record that holds them
    std::size_t n_arrived = 0;
    for (const auto& buf : received) n_arrived += buf.size() / sizeof(OrderKey);
    std::vector<OrderKey> arrived(n_arrived);
    std::size_t next_key = 0;
    for (auto& buf : received) {
        if (!buf.empty()) std::memcpy(static_cast<void*>(arrived.data() + next_key), buf.data(), buf.size());
        next_key += buf.size() / sizeof(OrderKey);
        std::vector<std::byte>().swap(buf);
    }
    std::vector<std::size_t> by_key(n_arrived);
    std::iota(by_key.begin(), by_key.end(), std::size_t{0});
    std::sort(by_key.begin(), by_key.end(), [&arrived](std::size_t a, std::size_t b) {
        return arrived[a] < arrived[b] || (arrived[a] == arrived[b] && a < b);
    });
    std::vector<OrderKey>().swap(arrived);
    place_.resize(n_arrived);
    for (std::size_t row = 0; row < n_arrived; ++row) place_[by_key[row]] = row;
    std::vector<std::size_t>().swap(by_key);

    const int me = parallel::rank(comm);
    std::vector<unsigned long long> counts(n_ranks, 0);
    counts[static_cast<std::size_t>(me)] = n_arrived;
    parallel::allreduce(counts, parallel::Op::Sum, comm);  // an allgather of one number per rank
    block_.count = n_arrived;
    for (std::size_t r = 0; r < n_ranks; ++r) {
        if (r < static_cast<std::size_t>(me)) block_.offset += counts[r];
        block_.total += counts[r];
    }
}

void KeyOrder::check_size(std::size_t size, std::size_t per_record) const
{
    if (size != per_record * records_)
        throw std::invalid_argument("KeyOrder::apply: " + std::to_string(size) + " values for " + std::to_string(records_) +
                                    " records of " + std::to_string(per_record));
}

void KeyOrder::move_bytes(const std::byte* in, std::size_t bytes, std::byte* out) const
{
    if (send_count_.size() == 1) {  // one rank: the received values are the sent ones, in place order
        for (std::size_t j = 0; j < records_; ++j) std::memcpy(out + place_[j] * bytes, in + send_order_[j] * bytes, bytes);
        return;
    }
    std::vector<std::vector<std::byte>> send(send_count_.size());
    std::size_t next = 0;
    for (std::size_t r = 0; r < send.size(); ++r) {
        send[r].resize(send_count_[r] * bytes);
        for (std::size_t j = 0; j < send_count_[r]; ++j, ++next)
            std::memcpy(send[r].data() + j * bytes, in + send_order_[next] * bytes, bytes);
    }
    const auto received = parallel::exchange_bytes(send, comm_);
    send.clear();
    std::size_t k = 0;
    for (const auto& buf : received)
        for (std::size_t j = 0; j < buf.size() / (bytes ? bytes : 1); ++j, ++k) std::memcpy(out + place_[k] * bytes, buf.data() + j * bytes, bytes);
}

}  // namespace wetdem::io
