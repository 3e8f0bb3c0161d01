#pragma once
// Migration of owned particles to the ranks that now own them, each with an opaque payload of
// bytes (its contact history, packed by the caller). parallel/ never interprets the payload.
#include "core/particle_store.hpp"

#include <mpi.h>

#include <cstddef>
#include <functional>
#include <vector>

namespace wetdem::parallel {

/// Appends particle i's payload bytes to buf.
using PackPayload = std::function<void(std::size_t i, std::vector<std::byte>& buf)>;
/// Receives the payload of a particle that arrived at local index i.
using UnpackPayload = std::function<void(std::size_t i, const std::byte* data, std::size_t bytes)>;

/// \pre store has no ghosts; dest[i] is the new owner of owned particle i (same size as owned)
/// \post particles with dest != this rank are gone; received ones are appended (by source rank,
///       in the sender's order). Returns how many particles left this rank. Collective.
std::size_t migrate(ParticleStore& store, const std::vector<int>& dest, MPI_Comm comm, const PackPayload& pack,
                    const UnpackPayload& unpack);

}  // namespace wetdem::parallel
