// The checkpoint side of a Simulation: restore() resumes a run from a checkpoint read by
// io::read_checkpoint (any number of ranks wrote it, any number reads it), checkpoint_state()
// gives what a checkpoint holds of this rank. A snapshot takes the particles from the store and
// its contact rows from drivers/measures.hpp. The time step itself is in drivers/simulation.cpp.
#include "drivers/simulation.hpp"

#include "io/species_mixture.hpp"
#include "parallel/comm.hpp"
#include "parallel/migration.hpp"
#include "parallel/partition.hpp"
#include "parallel/work_model.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace wetdem::drivers {

void Simulation::restore(const io::CheckpointState& state)
{
    const io::CheckpointParticles& in = state.particles;
    const int me = parallel::rank(comm_), n_ranks = parallel::size(comm_);
    const std::size_t n = in.size();
    if (state.walls != static_cast<int>(walls_.size()))  // the same on every rank
        throw io::CaseError("the checkpoint holds the histories of " + std::to_string(state.walls) + " walls, the case has " +
                            std::to_string(walls_.size()));
    if (state.meshes != static_cast<int>(spec_.meshes.size()))
        throw io::CaseError("the checkpoint holds the contacts of " + std::to_string(state.meshes) + " mesh walls, the case has " +
                            std::to_string(spec_.meshes.size()));

    // The decomposition, the halo and the neighbour list are built as the uninterrupted run built
    // them at its last rebuild: from the positions of that moment (x_at_build). The list is then
    // valid for exactly as long as that run's was, and the next rebuild comes at the same step.
    // The current positions are put back afterwards and sent to the ghosts.

    // 1. the run's grid (radii never change: the largest one is the run's) and a fresh cut
    double r_local = 0.0;
    for (const double r : in.radius) r_local = std::max(r_local, r);
    const double r_max = grid_radius(spec_, parallel::allreduce(r_local, parallel::Op::Max, comm_));
    set_up_grid(r_max);
    set_up_meshes(r_max);
    std::vector<std::int64_t> work(static_cast<std::size_t>(grid_.num_cells()), 0);
    for (std::size_t i = 0; i < n; ++i) work[grid_.cell_of(in.x_at_build[i])] += parallel::WorkWeights::particle;
    cell_owner_ = parallel::decompose(grid_, work, {}, comm_);

    // 2. this rank's slab as owned particles, every field as saved (species of the case's)
    store_ = in;
    const std::size_t n_species = io::species_count(spec_);
    std::uint64_t bad_species = 0;
    for (const std::uint8_t k : in.species) bad_species = std::max<std::uint64_t>(bad_species, k >= n_species ? k + 1u : 0u);
    if (const auto worst = parallel::allreduce(static_cast<unsigned long long>(bad_species), parallel::Op::Max, comm_); worst > 0)
        throw io::CaseError("the checkpoint holds particles of species " + std::to_string(worst - 1) + ", but the case has " +
                            std::to_string(n_species) + " species");

    // 3. every contact to the rank(s) whose slab holds one of its particles. The slabs are
    //    consecutive runs of the id order: the first id of each slab locates a particle.
    std::vector<unsigned long long> first_id(static_cast<std::size_t>(n_ranks), 0);
    first_id[static_cast<std::size_t>(me)] = n > 0 ? in.gid.front() : ~0ULL;
    parallel::allreduce(first_id, parallel::Op::Max, comm_);  // each slot is set by one rank only
    std::vector<std::pair<GlobalId, int>> starts;            // (first id, rank) of the non-empty slabs
    for (int r = 0; r < n_ranks; ++r)
        if (first_id[static_cast<std::size_t>(r)] != ~0ULL) starts.emplace_back(first_id[static_cast<std::size_t>(r)], r);
    auto holder = [&starts](GlobalId id) {
        const auto it = std::upper_bound(starts.begin(), starts.end(), std::make_pair(id, std::numeric_limits<int>::max()));
        return it == starts.begin() ? starts.front().second : std::prev(it)->second;
    };
    std::vector<std::vector<HistoryRecord>> send(static_cast<std::size_t>(n_ranks));
    for (const io::ContactRecord& c : state.contacts) {
        const HistoryRecord record{{c.first, c.second}, c.history};
        const int a = holder(c.first), b = holder(c.second);
        send[static_cast<std::size_t>(a)].push_back(record);
        if (b != a) send[static_cast<std::size_t>(b)].push_back(record);
    }
    std::vector<std::vector<HistoryRecord>> attached(n);  // per slab particle, its contacts
    auto slab_index = [&in](GlobalId id) -> long {
        const auto it = std::lower_bound(in.gid.begin(), in.gid.end(), id);
        return it != in.gid.end() && *it == id ? static_cast<long>(it - in.gid.begin()) : -1;
    };
    std::string missing;  // a contact naming a particle the checkpoint does not hold (an edited file)
    for (const HistoryRecord& record : parallel::send_to_ranks(send, comm_))
        for (const GlobalId end : {record.key.first, record.key.second})
            if (const long i = slab_index(end); i >= 0) attached[static_cast<std::size_t>(i)].push_back(record);
            else if (holder(end) == me && missing.empty())
                missing = "the checkpoint's contact of particles " + std::to_string(record.key.first) + " and " +
                          std::to_string(record.key.second) + " names particle " + std::to_string(end) + ", which it does not hold";
    if (const int finder = parallel::allreduce(missing.empty() ? n_ranks : me, parallel::Op::Min, comm_); finder < n_ranks) {
        parallel::broadcast(missing, finder, comm_);
        throw io::CaseError(missing);
    }

    // 4. every particle to the owner of its cell at the last build, with every field (its position
    //    now, the forces of the last step) and its contacts with particles and with walls (those
    //    of the slab's particles); then the second half of a rebuild, from the build positions
    std::vector<std::vector<WallHistoryRecord>> attached_walls(n);  // per slab particle, its engaged wall contacts
    for (const WallHistoryRecord& r : state.wall_contacts)
        if (const long i = slab_index(r.particle); i >= 0) attached_walls[static_cast<std::size_t>(i)].push_back(r);
    contacts_.clear_saved();
    wall_contacts_.clear_saved();
    std::vector<int> dest(n);
    for (std::size_t i = 0; i < n; ++i) {
        dest[i] = cell_owner_[grid_.cell_of(in.x_at_build[i])];
        if (dest[i] == me) {
            contacts_.adopt(attached[i]);
            wall_contacts_.adopt(attached_walls[i]);
        }
    }
    ++rebuilds_;
    parallel::migrate_with_records<HistoryRecord, WallHistoryRecord>(  // from reader slabs: not counted as migrations
        store_, dest, in_checkpoint, comm_, [&](std::size_t i) { return std::make_tuple(attached[i], attached_walls[i]); },
        [this](std::size_t, const auto& arrived) { adopt_records(arrived); });
    std::swap(store_.x, store_.x_at_build);  // the lists, cells and ghosts from the build positions
    arrange_after_migration();
    std::swap(store_.x, store_.x_at_build);  // back: owned positions now and at the build ...
    halo_.update(store_);                    // ... and the ghosts' positions now

    step_ = state.step;
    restore_mesh_contacts(state);
    liquid_initial_ = state.liquid_initial;
    migrations_before_ = {state.migrations, state.rebalance_migrations};
    audits_passed_ = state.audits_passed;
    // the audits compare with the particles the whole run started with (a file without them:
    // with those it holds)
    census_ = state.initial_particles > 0 ? parallel::ParticleCensus{state.initial_particles, state.initial_id_checksum}
                                          : parallel::take_census(store_, comm_);
}

void Simulation::restore_mesh_contacts(const io::CheckpointState& state)
{
    if (meshes_.empty()) return;
    // every rank reads a slab of them: each keeps those of its own particles (a one-off exchange
    // of every record with every rank; mesh contacts are a few per particle at a wall)
    const std::vector<std::vector<io::MeshContactRecord>> out(static_cast<std::size_t>(parallel::size(comm_)),
                                                              state.mesh_contacts);
    std::vector<physics::MeshSlotRecord> mine;
    for (const io::MeshContactRecord& r : parallel::send_to_ranks(out, comm_))
        if (owned_index_.count(r.particle) != 0) mine.push_back({r.particle, r.index, {r.mesh, r.triangle, r.history}});
    // binned now, from the positions now: the candidates cover what they must whenever they were binned
    double moved2 = 0.0;
    for (std::size_t i = 0; i < store_.num_owned(); ++i)
        moved2 = std::max(moved2, grid_.minimum_image(store_.x[i] - store_.x_at_build[i]).squaredNorm());
    mesh_bin_moved_ = std::sqrt(parallel::allreduce(moved2, parallel::Op::Max, comm_));
    bin_meshes(std::move(mine));
}

io::CheckpointState Simulation::checkpoint_state() const
{
    io::CheckpointState out;
    out.step = step_;
    out.time = time();
    out.dt = dt_;
    out.liquid_initial = liquid_initial_;
    out.wall_angle = wall_angle();
    out.wall_angular_velocity = drum_angular_velocity(time());
    out.case_text = spec_.case_text;
    out.case_dir = spec_.case_dir;
    out.walls = static_cast<int>(walls_.size());
    out.with_species = !spec_.species.empty();
    const RunCounts moved = total_migrations();
    out.migrations = moved.migrations;
    out.rebalance_migrations = moved.rebalance_migrations;
    out.audits_passed = audits_passed_;
    out.initial_particles = census_.count;
    out.initial_id_checksum = census_.id_checksum;
    out.live_particles = &store_;  // written from the store itself (its owned particles): no copy
    out.live_contacts = &contacts_;  // likewise the contacts: read from the contact store at the write
    out.live_list = &list_;
    out.wall_contacts = wall_contacts_.engaged_records(store_);
    out.meshes = static_cast<int>(meshes_.size());
    for (const physics::MeshSlotRecord& r : mesh_contacts_.slot_records(store_))
        out.mesh_contacts.push_back({r.particle, r.index, r.slot.mesh, r.slot.triangle, r.slot.history});
    return out;
}

}  // namespace wetdem::drivers
