#pragma once
// Migration of owned particles to the ranks that now own them: the fields of a policy
// (core/particle_fields.hpp: on_migrate in a rebuild, in_checkpoint when a restart spreads a
// checkpoint's slabs) and, per particle, lists of records of the caller's types (its contact
// histories with other particles and with walls).
#include "core/particle_store.hpp"
#include "parallel/records.hpp"

#include <mpi.h>

#include <cstddef>
#include <functional>
#include <tuple>
#include <vector>

namespace wetdem::parallel {

/// Appends particle i's payload bytes to buf.
using PackPayload = std::function<void(std::size_t i, std::vector<std::byte>& buf)>;
/// Receives the payload of a particle that arrived at local index i.
using UnpackPayload = std::function<void(std::size_t i, const std::byte* data, std::size_t bytes)>;

/// Sends every owned particle i with dest[i] != this rank there, with its fields of `policy` and
/// the payload pack(i) appends; unpack(j, ...) receives the payload of a particle that arrived at
/// local index j.
/// \pre store has no ghosts; dest[i] is the new owner of owned particle i (same size as owned)
/// \post particles with dest != this rank are gone; received ones are appended (by source rank,
///       in the sender's order). Returns how many particles left this rank. Collective.
std::size_t migrate(ParticleStore& store, const std::vector<int>& dest, std::uint32_t policy, MPI_Comm comm,
                    const PackPayload& pack, const UnpackPayload& unpack);

/// migrate() with a typed payload of one or more lists of records (one per type of Records, each
/// sent with its count): records_of(i) gives those that travel with owned particle i, as a
/// std::tuple<std::vector<Records>...>; arrived(j, lists) takes those of a particle that arrived
/// at local index j (the same tuple).
template <class... Records, class RecordsOf, class Arrived>
std::size_t migrate_with_records(ParticleStore& store, const std::vector<int>& dest, std::uint32_t policy, MPI_Comm comm,
                                 RecordsOf&& records_of, Arrived&& arrived)
{
    return migrate(
        store, dest, policy, comm,
        [&](std::size_t i, std::vector<std::byte>& buf) {
            std::apply([&buf](const auto&... lists) { (append_counted_records(buf, lists), ...); }, records_of(i));
        },
        [&](std::size_t j, const std::byte* data, std::size_t bytes) {
            std::size_t offset = 0;
            // a braced list is evaluated left to right: the lists in the order they were packed
            const std::tuple<std::vector<Records>...> lists{counted_records_from<Records>(data, bytes, offset)...};
            arrived(j, lists);
        });
}

}  // namespace wetdem::parallel
