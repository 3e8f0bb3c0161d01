#include "physics/pair_forces.hpp"

namespace wetdem::physics {

void gather_pair_forces(ParticleStore& s, const NeighborList& list, PairResults& results)
{
    const PairResult* const res = results.value.data();
    const std::uint8_t* const exerts_force = results.exerts_force.data();
    const Incidence* const incidence = list.incidence.data();
    const std::uint32_t* const offset = list.offset.data();
    Vec3* const force = s.force.data();
    Vec3* const torque = s.torque.data();
    std::vector<std::uint32_t>& incident = results.incident;
    for (std::size_t i = 0; i < s.num_owned(); ++i) {
        const std::uint32_t begin = offset[i], end = offset[i + 1];
        if (incident.size() < end - begin) incident.resize(end - begin);
        // the incident entries that exert a force, still in partner-gid order, picked without branches
        std::uint32_t* const picked = incident.data();
        std::uint32_t n = 0;
        for (std::uint32_t e = begin; e < end; ++e) {
            picked[n] = e;
            n += exerts_force[incidence[e].pair];
        }
        Vec3 f = force[i], t = torque[i];
        for (std::uint32_t k = 0; k < n; ++k) {
            const Incidence& e = incidence[picked[k]];
            const PairResult& r = res[e.pair];
            if (e.is_first) {
                f += r.force_on_first;
                t += r.torque_on_first;
            } else {
                f -= r.force_on_first;
                t += r.torque_on_second;
            }
        }
        force[i] = f;
        torque[i] = t;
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
