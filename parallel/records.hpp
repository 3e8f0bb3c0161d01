#pragma once
// Typed messages: plain records (structs of numbers, ids and Eigen vectors) sent between ranks.
// This is the one place where records become bytes and back; callers in drivers/ and io/ name a
// record type and the ranks it goes to, never a byte offset.
//   send_to_ranks(out, comm)               out[r] to rank r (every rank may be a destination)
//   migrate_with_records(...)              (parallel/migration.hpp) a particle with its lists of records
//   Halo::send_to_ghost_owners<Record>     (parallel/halo.hpp) records to the owners of ghosts
// A record is copied as its bytes, so it must be standard-layout and trivially destructible with
// no pointers (Eigen's fixed-size vectors are packed doubles: core/contact_history.hpp checks it).
#include "parallel/comm.hpp"

#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace wetdem::parallel {

template <class Record>
constexpr bool k_is_plain_record = std::is_standard_layout_v<Record> && std::is_trivially_destructible_v<Record>;

/// Appends the bytes of `records` to buf.
template <class Record>
void append_records(std::vector<std::byte>& buf, const std::vector<Record>& records)
{
    static_assert(k_is_plain_record<Record>, "records travel as their bytes");
    if (records.empty()) return;
    const std::size_t at = buf.size();
    buf.resize(at + records.size() * sizeof(Record));
    std::memcpy(buf.data() + at, static_cast<const void*>(records.data()), records.size() * sizeof(Record));
}

/// The records held by `bytes` bytes at data (a multiple of sizeof(Record)).
template <class Record>
std::vector<Record> records_from(const std::byte* data, std::size_t bytes)
{
    static_assert(k_is_plain_record<Record>, "records travel as their bytes");
    std::vector<Record> out(bytes / sizeof(Record));
    if (!out.empty()) std::memcpy(static_cast<void*>(out.data()), data, out.size() * sizeof(Record));
    return out;
}

/// Appends the count of `records`, then their bytes, to buf: one of several lists in a message.
template <class Record>
void append_counted_records(std::vector<std::byte>& buf, const std::vector<Record>& records)
{
    const std::uint64_t count = records.size();
    const std::size_t at = buf.size();
    buf.resize(at + sizeof count);
    std::memcpy(buf.data() + at, &count, sizeof count);
    append_records(buf, records);
}

/// The list of records that append_counted_records wrote at data + offset; offset moves past it.
/// \pre the list lies within the `bytes` bytes at data
template <class Record>
std::vector<Record> counted_records_from(const std::byte* data, std::size_t bytes, std::size_t& offset)
{
    std::uint64_t count = 0;
    if (offset + sizeof count > bytes) throw std::logic_error("counted_records_from: no list at the end of the message");
    std::memcpy(&count, data + offset, sizeof count);
    offset += sizeof count;
    const std::size_t length = static_cast<std::size_t>(count) * sizeof(Record);
    if (offset + length > bytes) throw std::logic_error("counted_records_from: the list runs past its message");
    std::vector<Record> out = records_from<Record>(data + offset, length);
    offset += length;
    return out;
}

/// out[r] goes to rank r; returns what every rank sent here, in rank order (and each rank's in
/// its order). \pre out.size() == size(comm). Collective.
template <class Record>
std::vector<Record> send_to_ranks(const std::vector<std::vector<Record>>& out, MPI_Comm comm)
{
    std::vector<std::vector<std::byte>> send(out.size());
    for (std::size_t r = 0; r < out.size(); ++r) append_records(send[r], out[r]);
    std::vector<Record> in;
    for (const auto& bytes : exchange_bytes(send, comm)) {
        const std::vector<Record> part = records_from<Record>(bytes.data(), bytes.size());
        in.insert(in.end(), part.begin(), part.end());
    }
    return in;
}

}  // namespace wetdem::parallel
