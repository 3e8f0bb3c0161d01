#include "physics/pair_forces.hpp"

namespace wetdem::physics {

void gather_pair_forces(ParticleStore& s, const NeighborList& list, const std::vector<PairResult>& results) noexcept
{
    for (std::size_t i = 0; i < s.num_owned(); ++i) {
        Vec3 f = s.force[i], t = s.torque[i];
        for (const Incidence* e = list.incident_begin(i); e != list.incident_end(i); ++e) {
            const PairResult& r = results[e->pair];
            if (!r.active) continue;
            if (e->is_first) {
                f += r.force_on_first;
                t += r.torque_on_first;
            } else {
                f -= r.force_on_first;
                t += r.torque_on_second;
            }
        }
        s.force[i] = f;
        s.torque[i] = t;
    }
}

std::size_t count_owned_contacts(const ParticleStore& s, const NeighborList& list,
                                 const std::vector<ContactHistory>& history) noexcept
{
    std::size_t n = 0;
    for (std::size_t p = 0; p < list.num_pairs(); ++p)
        if (history[p].touching && !s.is_ghost(list.first[p])) ++n;
    return n;
}

}  // namespace wetdem::physics
