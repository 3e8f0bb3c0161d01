#pragma once
// The work of a step, as the decomposition balances it: an estimate of the time a rank spends on
// each owned particle, in integer units of about 1/8 of a listed pair's classification,
//
//   w_i = 96 + Σ_{pairs p of i} (4 + 36·touching_p + 16·bridged_apart_p),
//
// the sum over the listed pairs that have i as an end (an owned-ghost pair is evaluated on both
// of its ranks, so each end's rank pays for it). The weights are the relative costs that the
// profile of the drum gives (`--profile`, perf, benchmarks/RESULTS_issue15.md): the particle's
// own work (integration, walls, its share of the list build and the halo) ≈ 24 listed pairs'
// classification; a touching pair's law, staging and gather ≈ 9 more; a bridged pair that is
// apart (its bridge force, its shares) ≈ 4 more. Deterministic: the same particles and contacts
// give the same weights on any rank.
#include "core/contact_history.hpp"
#include "core/pair_histories.hpp"
#include "core/neighbor_list.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wetdem::parallel {

/// The weights of the work model, in its units.
struct WorkWeights {
    static constexpr std::int64_t particle = 96;
    static constexpr std::int64_t listed_pair_end = 4;
    static constexpr std::int64_t touching_pair_end = 36;  ///< besides listed_pair_end
    static constexpr std::int64_t bridged_apart_end = 16;  ///< besides listed_pair_end
};

/// w_i of each of the `num_owned` owned particles of the list's last build, whose pair p has the
/// history histories[p]. \pre histories.size() == list.num_pairs().
[[nodiscard]] std::vector<std::int64_t> particle_work(const NeighborList& list, const PairHistories& histories,
                                                      std::size_t num_owned);

}  // namespace wetdem::parallel
