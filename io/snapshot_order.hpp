#pragma once
// Global id order for collective output, without gathering anything on one rank.
//
// Records (a particle, a contact) carry a key (major, minor), e.g. (gid, 0) or the two ids of a
// contact. A KeyOrder, made once from the keys of this rank's records, tells where each record
// goes so that rank r holds the r-th contiguous piece of the globally sorted sequence, and where
// its piece starts; then it moves any column of values of those records (one field at a time)
// into that order. Each rank writes its piece as one contiguous block of rows (one collective
// write per dataset, see h5::write_rows).
//
// Scheme (bucketing by key range): the global range [min, max] of the major keys is cut into P
// equal intervals (one MPI_MAX allreduce of {max, ~min}); every record goes to the rank of its
// interval (one sparse all-to-all of the keys), each rank sorts the keys it received, and one
// allgather of the counts gives every rank its first row. A column then takes one sparse
// all-to-all of its values, which land straight in their sorted place.
//
// Memory per rank: the plan is two indices per record (O(N / P) for ids spread evenly, as
// wetdem's are: 1..N) and P counts; moving a column costs that column about three times over
// (its values as sent, as received and in order), so a writer that orders field by field never
// holds more than one field's copies at once. Nothing of size N is held anywhere. Uneven ids only
// unbalance the writers, never the result.
#include "io/hdf5_common.hpp"

#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

namespace wetdem::io {

struct OrderKey {
    std::uint64_t major = 0, minor = 0;
    bool operator<(const OrderKey& o) const noexcept { return major != o.major ? major < o.major : minor < o.minor; }
    bool operator==(const OrderKey& o) const noexcept { return major == o.major && minor == o.minor; }
};

class KeyOrder {
public:
    /// The order of this rank's records, keys[k] the key of record k. Equal keys are ordered by
    /// the rank and index of the record that holds them. Collective.
    KeyOrder(const std::vector<OrderKey>& keys, MPI_Comm comm);

    /// This rank's rows of the global order: [block().offset, block().offset + block().count).
    [[nodiscard]] const h5::RowBlock& block() const noexcept { return block_; }

    /// `values` holds `per_record` values for each of this rank's records (record k at
    /// [k per_record, (k + 1) per_record)); returns those of this rank's rows of the global
    /// order, in that order, `per_record` each. \pre values.size() == per_record x records. Collective.
    template <class T>
    [[nodiscard]] std::vector<T> apply(const std::vector<T>& values, std::size_t per_record = 1) const
    {
        return apply(values.data(), values.size(), per_record);
    }

    /// The same for `count` values at `values` (e.g. the owned part of a column with ghosts).
    template <class T>
    [[nodiscard]] std::vector<T> apply(const T* values, std::size_t count, std::size_t per_record) const
    {
        static_assert(std::is_trivially_copyable_v<T>, "KeyOrder moves values as bytes");
        check_size(count, per_record);
        std::vector<T> out(block_.count * per_record);
        move_bytes(reinterpret_cast<const std::byte*>(values), per_record * sizeof(T), reinterpret_cast<std::byte*>(out.data()));
        return out;
    }

private:
    /// \throws std::invalid_argument unless size == per_record x this rank's records
    void check_size(std::size_t size, std::size_t per_record) const;
    /// Moves `bytes` bytes per record from `in` (this rank's records, in record order) to `out`
    /// (this rank's rows, in global order). Collective.
    void move_bytes(const std::byte* in, std::size_t bytes, std::byte* out) const;

    MPI_Comm comm_;
    std::size_t records_ = 0;
    /// the records in the order they are sent: grouped by destination rank, rank order;
    /// send_count_[r] of them go to rank r
    std::vector<std::size_t> send_order_;
    std::vector<std::size_t> send_count_;
    /// for the k-th value received (sources in rank order, each in its send order), its row in
    /// this rank's block
    std::vector<std::size_t> place_;
    h5::RowBlock block_;
};

}  // namespace wetdem::io
