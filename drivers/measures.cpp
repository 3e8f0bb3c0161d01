// Measures of a running Simulation (see measures.hpp).
#include "drivers/measures.hpp"

#include "core/integrator.hpp"
#include "io/species_mixture.hpp"
#include "parallel/comm.hpp"
#include "physics/liquid_bridge.hpp"

#include <algorithm>

namespace wetdem::drivers {

namespace {

const PairHistories& histories(const Simulation& sim) { return sim.contact_store().histories(); }

/// Liquid in the mesh wall bridges of each owned particle, m^3.
std::vector<double> mesh_bridge_liquid(const Simulation& sim)
{
    std::vector<double> out(sim.particles().num_owned(), 0.0);
    physics::add_mesh_bridge_liquid(sim.mesh_contacts(), out);
    return out;
}

}  // namespace

double total_kinetic_energy(const Simulation& sim)
{
    return parallel::allreduce(kinetic_energy(sim.particles()), parallel::Op::Sum, sim.comm());
}

std::int64_t total_contacts(const Simulation& sim)
{
    const auto local = static_cast<std::int64_t>(physics::count_owned_contacts(sim.particles(), sim.neighbor_list(), histories(sim)));
    return parallel::allreduce(local, parallel::Op::Sum, sim.comm());
}

physics::LiquidTally total_liquid(const Simulation& sim)
{
    physics::LiquidTally t = physics::tally_liquid(sim.particles(), sim.neighbor_list(), histories(sim), sim.wall_contacts());
    if (!sim.meshes().empty()) {
        for (const double v : mesh_bridge_liquid(sim)) t.wall_bridges += v;
        t.wall_bridge_count += physics::count_mesh_bridges(sim.mesh_contacts());
    }
    std::vector<double> sums{t.film, t.bridges, t.wall_bridges};
    parallel::allreduce(sums, parallel::Op::Sum, sim.comm());
    t.film = sums[0];
    t.bridges = sums[1];
    t.wall_bridges = sums[2];
    std::vector<std::int64_t> counts{t.bridge_count, t.wall_bridge_count};
    parallel::allreduce(counts, parallel::Op::Sum, sim.comm());
    t.bridge_count = counts[0];
    t.wall_bridge_count = counts[1];
    return t;
}

double liquid_drift(const Simulation& sim) { return sim.liquid_drift(total_liquid(sim)); }

std::vector<std::int64_t> species_particle_counts(const Simulation& sim)
{
    std::vector<std::int64_t> counts(io::species_count(sim.spec()), 0);
    const ParticleStore& s = sim.particles();
    for (std::size_t i = 0; i < s.num_owned(); ++i) ++counts.at(s.species[i]);
    parallel::allreduce(counts, parallel::Op::Sum, sim.comm());
    return counts;
}

std::vector<std::int64_t> bridge_volume_histogram(const Simulation& sim, int bins)
{
    std::vector<std::int64_t> counts(static_cast<std::size_t>(bins), 0);
    if (sim.wet()) {
        const ParticleStore& s = sim.particles();
        const NeighborList& list = sim.neighbor_list();
        for (std::size_t p = 0; p < list.num_pairs(); ++p) {
            const ContactHistory& h = histories(sim)[p];
            if (!h.wet || s.is_ghost(list.first[p])) continue;
            const double v_max = physics::bridge_max_volume(
                *sim.liquid_params(), physics::bridge_radius(s.radius[list.first[p]], s.radius[list.second[p]]));
            const double fraction = h.bridge_volume() / v_max;
            ++counts[static_cast<std::size_t>(std::clamp(static_cast<int>(fraction * bins), 0, bins - 1))];
        }
    }
    parallel::allreduce(counts, parallel::Op::Sum, sim.comm());
    return counts;
}

double mean_bridge_force(const Simulation& sim)
{
    std::vector<double> sum_and_count{0.0, 0.0};
    if (sim.wet()) {
        const ParticleStore& s = sim.particles();
        const NeighborList& list = sim.neighbor_list();
        for (std::size_t p = 0; p < list.num_pairs(); ++p) {
            const ContactHistory& h = histories(sim)[p];
            const std::uint32_t i = list.first[p], j = list.second[p];
            if (!h.wet || s.is_ghost(i)) continue;
            const double separation = sim.grid().minimum_image(s.x[j] - s.x[i]).norm() - s.radius[i] - s.radius[j];
            const double R = physics::bridge_radius(s.radius[i], s.radius[j]);
            const physics::LiquidBridgeParams& pair = sim.liquid_pair_params().of(s.species[i], s.species[j]);
            sum_and_count[0] += physics::capillary_force(pair, R, h.bridge_volume(), separation);
            sum_and_count[1] += 1.0;
        }
    }
    parallel::allreduce(sum_and_count, parallel::Op::Sum, sim.comm());
    return sum_and_count[1] > 0.0 ? sum_and_count[0] / sum_and_count[1] : 0.0;
}

physics::ParticleLiquid liquid_per_particle(const Simulation& sim)
{
    physics::ParticleLiquid out = physics::liquid_per_particle(sim.particles(), sim.neighbor_list(), histories(sim), sim.wall_contacts());
    if (!sim.meshes().empty()) {  // a mesh wall bridge is all the particle's, as an analytic wall's
        const std::vector<double> mesh = mesh_bridge_liquid(sim);
        for (std::size_t i = 0; i < mesh.size(); ++i) {
            out.liquid[i] += mesh[i];
            out.own[i] += mesh[i];
        }
    }
    return out;
}

std::vector<io::SnapshotContact> snapshot_contacts(const Simulation& sim)
{
    const ParticleStore& s = sim.particles();
    const NeighborList& list = sim.neighbor_list();
    const physics::PairResults& results = sim.pair_results();
    std::vector<io::SnapshotContact> out;
    std::size_t count = 0;  // counted first: the rows of every contact at once, sized exactly
    for (std::size_t p = 0; p < list.num_pairs(); ++p) count += histories(sim)[p].engaged() && !s.is_ghost(list.first[p]);
    out.reserve(count);
    for (std::size_t p = 0; p < list.num_pairs(); ++p) {
        const ContactHistory& h = histories(sim)[p];
        const std::uint32_t i = list.first[p], j = list.second[p];
        if (!h.engaged() || s.is_ghost(i)) continue;
        const Vec3 d = sim.grid().minimum_image(s.x[i] - s.x[j]);
        const double dist = d.norm();
        io::SnapshotContact c;
        c.first = s.gid[i];
        c.second = s.gid[j];
        c.overlap = s.radius[i] + s.radius[j] - dist;
        c.normal_force = dist > 0.0 ? results.force_on_first(list, histories(sim), p).dot(d) / dist : 0.0;  // 0 before a restart's first step
        c.bridge_volume = h.wet ? h.bridge_volume() : 0.0;
        out.push_back(c);
    }
    return out;
}

std::optional<ContactHistory> contact_history(const Simulation& sim, GlobalId a, GlobalId b)
{
    const ParticleStore& s = sim.particles();
    const NeighborList& list = sim.neighbor_list();
    const PairKey key{std::min(a, b), std::max(a, b)};
    for (std::size_t p = 0; p < list.num_pairs(); ++p)
        if (s.gid[list.first[p]] == key.first && s.gid[list.second[p]] == key.second) return histories(sim)[p];
    return std::nullopt;
}

std::vector<std::pair<PairKey, ContactHistory>> touching_contacts(const Simulation& sim)
{
    const ParticleStore& s = sim.particles();
    const NeighborList& list = sim.neighbor_list();
    std::vector<std::pair<PairKey, ContactHistory>> out;
    for (std::size_t p = 0; p < list.num_pairs(); ++p)
        if (histories(sim)[p].touching && !s.is_ghost(list.first[p]))
            out.push_back({{s.gid[list.first[p]], s.gid[list.second[p]]}, histories(sim)[p]});
    return out;
}

}  // namespace wetdem::drivers
