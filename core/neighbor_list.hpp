#pragma once
// Verlet neighbour list with a skin, as a half list of pairs in canonical orientation.
//
// Pair p joins particles first[p] and second[p] (local indices) with gid[first] < gid[second],
// listed when |x_i - x_j| < r_i + r_j + margin (margin = skin + any extra interaction range,
// e.g. the liquid-bridge rupture distance). Owned-owned pairs appear once, owned-ghost pairs
// once on each rank that sees them, ghost-ghost pairs never. For every owned particle the list
// also keeps its incident pairs sorted by the partner's global id: summing pair results in that
// order makes a particle's force independent of storage order and of the decomposition. Each
// pair also knows the incidence entry of each of its ends (slot_first, slot_second), so a pair
// loop can tell the owned particle's sum, at that entry, where the pair's result is.
// The list stays valid while no particle has moved more than skin/2 since the build.
#include "core/cell_grid.hpp"
#include "core/particle_store.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace wetdem {

struct Incidence {
    std::uint32_t pair;    ///< index into the pair arrays
    std::uint32_t is_first;///< 1 if this particle is first[pair] (lower gid), else 0
};

class NeighborList {
public:
    /// Rebuilds from scratch. `extra` are pairs of local indices (at least one owned) listed
    /// whatever their distance, e.g. liquid bridges that reach beyond the margin; a pair the
    /// distance test lists already is not listed twice.
    /// \pre store holds owned particles and ghosts, all inside `grid`.
    void build(const ParticleStore& store, const CellGrid& grid, double margin,
               const std::vector<std::pair<std::uint32_t, std::uint32_t>>& extra = {});

    [[nodiscard]] std::size_t num_pairs() const noexcept { return first.size(); }
    /// Pairs 0 .. num_local_pairs() - 1 join two owned particles, the others an owned particle
    /// and a ghost: the local ones can be evaluated before the ghosts are updated.
    [[nodiscard]] std::size_t num_local_pairs() const noexcept { return num_local_; }
    /// How many times build() has run: pair p means the same pair until this changes.
    [[nodiscard]] std::uint64_t build_count() const noexcept { return builds_; }

    /// Incident pairs of owned particle i, sorted by partner gid.
    [[nodiscard]] const Incidence* incident_begin(std::size_t i) const noexcept { return incidence.data() + offset[i]; }
    [[nodiscard]] const Incidence* incident_end(std::size_t i) const noexcept { return incidence.data() + offset[i + 1]; }
    /// The incidence of owned particle i with the particle of global id `partner`, or nullptr.
    [[nodiscard]] const Incidence* find_incidence(const ParticleStore& store, std::size_t i, GlobalId partner) const noexcept;

    std::vector<std::uint32_t> first, second;  ///< pair ends, gid[first] < gid[second]
    std::vector<std::uint32_t> offset;         ///< CSR offsets into `incidence`, size num_owned + 1
    std::vector<Incidence> incidence;
    /// Incidence entry of first[p] (of second[p]) in `incidence`, or dump_slot() for a ghost end.
    std::vector<std::uint32_t> slot_first, slot_second;
    /// The slot index of every ghost end: one past the last incidence entry (write-only).
    [[nodiscard]] std::uint32_t dump_slot() const noexcept { return static_cast<std::uint32_t>(incidence.size()); }

private:
    std::uint64_t builds_ = 0;
    std::size_t num_local_ = 0;
    std::vector<std::uint32_t> cell_start_, cell_items_, cell_of_;  // binning scratch, reused
};

}  // namespace wetdem
