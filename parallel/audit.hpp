#pragma once
// Conservation audits, run every N steps on all ranks together:
//  - no particle lost or duplicated: the global count and an id checksum (sum over particles of
//    a 64-bit mix of the id, wrapping; exact and independent of order) equal their start values;
//  - no NaN or infinity in position, velocity, angular velocity, force, torque or film;
//  - liquid (audit_bridges): every film and bridge share of an owned particle is finite and
//    >= 0, and the two copies of every cross-rank bridge agree bit for bit (DESIGN.md §4).
// A failure gives every rank the same one-line message naming the step and the particle(s).
#include "core/contact_history.hpp"
#include "core/pair_histories.hpp"
#include "core/neighbor_list.hpp"
#include "core/particle_store.hpp"
#include "core/wall_contact_store.hpp"
#include "parallel/halo.hpp"

#include <mpi.h>

#include <cstdint>
#include <optional>
#include <string>

namespace wetdem::parallel {

struct ParticleCensus {
    std::int64_t count = 0;
    std::uint64_t id_checksum = 0;
    bool operator==(const ParticleCensus& o) const noexcept { return count == o.count && id_checksum == o.id_checksum; }
};

/// Global count and id checksum of the owned particles. Collective.
[[nodiscard]] ParticleCensus take_census(const ParticleStore& store, MPI_Comm comm);

/// Returns the failure message (identical on every rank), or nothing when all is well. Collective.
[[nodiscard]] std::optional<std::string> audit_particles(const ParticleStore& store, const ParticleCensus& expected,
                                                         std::int64_t step, MPI_Comm comm);

/// Liquid audit of the listed pairs (history[p] belongs to pair p of `list`, whose ghosts came
/// from `halo`) and of the wall contacts `walls`: films, particle-wall and particle-particle bridge shares of owned particles
/// finite and >= 0; then each rank sends its copy (shares, flags) of every bridge to an owned
/// particle's partner on another rank to that partner's owner, who compares it with its own
/// copy bit for bit. Returns the failure message (identical on every rank: the lowest pair
/// wins), or nothing. Collective over comm.
[[nodiscard]] std::optional<std::string> audit_bridges(const ParticleStore& store, const NeighborList& list,
                                                       const PairHistories& history,
                                                       const WallContactStore& walls, const Halo& halo, std::int64_t step,
                                                       MPI_Comm comm);

}  // namespace wetdem::parallel
