#include "parallel/work_model.hpp"

#include <stdexcept>

namespace wetdem::parallel {

std::vector<std::int64_t> particle_work(const NeighborList& list, const PairHistories& histories,
                                        std::size_t num_owned)
{
    if (histories.size() != list.num_pairs()) throw std::logic_error("particle_work: one history per listed pair");
    std::vector<std::int64_t> work(num_owned, WorkWeights::particle);
    if (list.offset.size() != num_owned + 1) return work;  // no list built yet: the particles alone
    for (std::size_t i = 0; i < num_owned; ++i)
        for (const Incidence* e = list.incident_begin(i); e != list.incident_end(i); ++e) {
            const ContactHistory& h = histories[e->pair];
            work[i] += WorkWeights::listed_pair_end;
            if (h.touching) work[i] += WorkWeights::touching_pair_end;
            else if (h.wet) work[i] += WorkWeights::bridged_apart_end;
        }
    return work;
}

}  // namespace wetdem::parallel
