#include "physics/pair_forces.hpp"

namespace wetdem::physics {

void gather_pair_forces(ParticleStore& s, const NeighborList& list, PairResults& results)
{
    const PairShare* const share = results.share.data();
    const std::uint32_t* const entry_share = results.entry_share.data();
    const std::uint32_t* const offset = list.offset.data();
    Vec3* const force = s.force.data();
    Vec3* const torque = s.torque.data();
    for (std::size_t i = 0; i < s.num_owned(); ++i) {
        Vec3 f = force[i], t = torque[i];
        for (std::uint32_t e = offset[i]; e < offset[i + 1]; ++e) {  // partner-gid order
            const PairShare& from = share[entry_share[e]];
            f += from.force;
            t += from.torque;
        }
        force[i] = f;
        torque[i] = t;
    }
}

std::size_t count_owned_contacts(const ParticleStore& s, const NeighborList& list,
                                 const PairHistories& history) noexcept
{
    std::size_t n = 0;
    for (std::size_t p = 0; p < list.num_pairs(); ++p)
        if (history[p].touching && !s.is_ghost(list.first[p])) ++n;
    return n;
}

}  // namespace wetdem::physics
