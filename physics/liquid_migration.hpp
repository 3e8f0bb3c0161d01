#pragma once
// Liquid migration between particles (Mani et al. 2013 as updated by Roy et al. 2018; rules in
// shared/PAPER.md), in phases that make the result independent of storage order and of the
// decomposition. Only a particle's owner writes its film and its shares of its bridges.
//
//  A. local (per owned particle i, partners in global-id order), from the state at the start
//     of the event phase:
//     - formation with partner j (both of species that take part in bridges, else i offers
//       nothing and the contact stays dry until it opens): V_e = film_i + film_j, draw factor f = min(1, V_max / V_e);
//       i offers min(f film_i, what is left of its film) (several formations debit the film in
//       partner order and never below zero); V_e <= V_min forms no bridge;
//     - rupture of a bridge V_b: i receives V_b / 2; C_D of it is spread evenly over i's other
//       bridges that survive the step (added to i's shares), the rest, or all of it when i has
//       no other wet bridge, goes to i's film.
//  B. reconciliation (in drivers/, through parallel/): for each bridge whose other particle is a
//     ghost, the owner's offered share and added liquid go to the ghost's owner.
//  C. resolution, identical on every rank holding the pair: a formed bridge takes both offers
//     (a contact that formed without liquid stays dry until it opens); a bridge that received
//     liquid and exceeds V_max is capped, the excess E goes back to the films in proportion to
//     what each side added; a ruptured bridge is emptied. Excess reaches owned films in
//     partner-id order.
// Units: m^3.
#include "core/contact_history.hpp"
#include "core/pair_histories.hpp"
#include "core/neighbor_list.hpp"
#include "core/particle_store.hpp"
#include "core/wall_contact_store.hpp"
#include "physics/liquid_bridge.hpp"
#include "physics/pair_forces.hpp"

#include <algorithm>
#include <vector>

namespace wetdem::physics {

/// One end's contribution to a bridge in the current step.
struct BridgeOffer {
    double share = 0.0;  ///< the end's share after phase A (before the cap), m^3
    double added = 0.0;  ///< liquid the end added to an existing bridge in phase A, m^3
    bool changed = false;
};

/// Per-pair scratch of the event phase: [0] = first (lower gid) end, [1] = second end.
struct BridgeUpdate {
    BridgeOffer end[2];
};

/// The scratch of one event phase. Only pairs with an event, or whose bridge receives liquid,
/// are touched, so the phase costs O(events), not O(pairs).
class LiquidStep {
public:
    /// Starts a step over `n_pairs` pairs; forgets what the last one touched.
    void begin(std::size_t n_pairs);
    /// The pair's update, initialised from its history on the first touch of the step.
    BridgeUpdate& touch(std::uint32_t p, const ContactHistory& h);
    [[nodiscard]] bool touched(std::uint32_t p) const noexcept { return stamp_[p] == now_; }
    [[nodiscard]] const BridgeUpdate& operator[](std::uint32_t p) const noexcept { return updates_[p]; }
    [[nodiscard]] const std::vector<std::uint32_t>& touched_pairs() const noexcept { return touched_; }

    std::vector<double> film_start;  ///< films of all particles (owned and ghost) at the phase start
    /// Per species, 1 when it takes part in bridges (io/case_spec.hpp SpeciesSpec::bridges);
    /// empty: every species does. A pair with a species that does not forms no bridge.
    std::vector<std::uint8_t> species_bridges;
    [[nodiscard]] bool bridges_between(std::uint8_t a, std::uint8_t b) const noexcept
    {
        return species_bridges.empty() || (species_bridges[a] != 0 && species_bridges[b] != 0);
    }

private:
    std::vector<BridgeUpdate> updates_;
    std::vector<std::uint32_t> stamp_;
    std::vector<std::uint32_t> touched_;
    std::uint32_t now_ = 0;
};

/// The liquid the two ends of a capped bridge take back into their films, m^3.
struct BridgeExcess {
    double first = 0.0, second = 0.0;
};

/// The cap of a bridge that received liquid (phase C): with the ends' shares s_0, s_1 after
/// phase A and the liquid a_0, a_1 each added there, the excess E = s_0 + s_1 - V_max (when
/// positive) goes back in proportion to what each end added (half each when neither added):
///   E_0 = E a_0 / (a_0 + a_1),   E_1 = E - E_0,
/// each at most the end's own share. Exactly, E_k <= a_k <= s_k; in floating point E_k can
/// exceed s_k by an ulp of V_max (e.g. s_1 = a_1 when the end held nothing and the bridge sat at
/// V_max), which would leave a share of -1e-25 m^3; the bridge keeps that ulp instead. Units m^3.
[[nodiscard]] inline BridgeExcess split_bridge_excess(double share_first, double share_second, double added_first,
                                                      double added_second, double v_max) noexcept
{
    BridgeExcess out;
    const double total = share_first + share_second;
    if (!(total > v_max)) return out;
    const double excess = total - v_max;
    const double added = added_first + added_second;
    const double first = added > 0.0 ? excess * (added_first / added) : 0.5 * excess;
    out.first = std::min(first, share_first);
    out.second = std::min(excess - first, share_second);
    return out;
}

/// Phase A. \pre step.begin() called and step.film_start holds the films of this step's start.
/// \post the owned ends of the touched pairs hold their offers; owned films debited / credited.
void apply_local_liquid_events(ParticleStore& s, const NeighborList& list, const std::vector<BridgeEvent>& events,
                               const LiquidBridgeParams& params, const PairHistories& history,
                               LiquidStep& step);

/// Phase C. \pre the ghost ends of touched pairs hold their owners' offers (phase B).
/// \post history shares and flags final; owned films hold their returned excess.
void resolve_bridges(ParticleStore& s, const NeighborList& list, const std::vector<BridgeEvent>& events,
                     const LiquidBridgeParams& params, PairHistories& history, LiquidStep& step);

/// Sums over owned particles: films, own shares of bridges (wall bridges included), and the
/// count of particle-particle bridges whose lower-gid particle is owned (each once over all ranks).
struct LiquidTally {
    double film = 0.0;
    double bridges = 0.0;              ///< in particle-particle bridges
    std::int64_t bridge_count = 0;     ///< particle-particle bridges
    double wall_bridges = 0.0;         ///< in bridges with walls (analytic and mesh)
    std::int64_t wall_bridge_count = 0;
    [[nodiscard]] double total() const noexcept { return film + bridges + wall_bridges; }
};
[[nodiscard]] LiquidTally tally_liquid(const ParticleStore& s, const NeighborList& list,
                                       const PairHistories& history, const WallContactStore& walls) noexcept;

/// Liquid held by each owned particle, the observable of the reference paper's Fig. 7D: its film
/// plus half of each of its particle-particle bridges plus the whole of its wall bridges, m^3
/// (summed over all particles this is the total liquid); the number of its particle-particle
/// bridges; and `own`: its film plus its own share of each bridge plus its wall bridges, m^3 —
/// the liquid that is the particle's (DESIGN.md §3), which final.csv carries so that a run
/// continued from it starts with every drop (io/final_csv.hpp).
struct ParticleLiquid {
    std::vector<double> liquid;
    std::vector<int> bridges;
    std::vector<double> own;
};
[[nodiscard]] ParticleLiquid liquid_per_particle(const ParticleStore& s, const NeighborList& list,
                                                 const PairHistories& history, const WallContactStore& walls);

}  // namespace wetdem::physics
