#include "drivers/simulation.hpp"

#include "core/integrator.hpp"
#include "core/keyed_random.hpp"
#include "core/solid_sphere.hpp"
#include "drivers/measures.hpp"
#include "drivers/mesh_walls.hpp"
#include "drivers/scenario.hpp"
#include "drivers/species_model.hpp"
#include "parallel/comm.hpp"
#include "parallel/migration.hpp"
#include "parallel/partition.hpp"
#include "parallel/work_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace wetdem::drivers {

Simulation::Simulation(const io::SimulationSpec& spec, MPI_Comm comm) : Simulation(spec, make_initial_particles(spec), comm) {}

Simulation::Simulation(const io::SimulationSpec& spec, std::vector<io::ParticleRecord> particles, MPI_Comm comm)
    : spec_(spec), comm_(comm), dt_(spec.time.dt), model_(make_contact_model(spec)), liquid_(make_liquid_model(spec)),
      wall_bridges_(make_wall_bridge_model(spec, liquid_)), walls_(make_walls(spec))
{
    set_up_species();
    initialise(std::move(particles));
}

Simulation::Simulation(const io::SimulationSpec& spec, const io::CheckpointState& state, MPI_Comm comm)
    : spec_(spec), comm_(comm), dt_(spec.time.dt), model_(make_contact_model(spec)), liquid_(make_liquid_model(spec)),
      wall_bridges_(make_wall_bridge_model(spec, liquid_)), walls_(make_walls(spec))
{
    set_up_species();
    restore(state);
}

void Simulation::set_up_species()
{
    if (liquid_) liquid_pairs_ = make_species_liquid_model(spec_, *liquid_);
    wall_bridges_species_.clear();
    if (wall_bridges_)  // species k against a wall: its own contact angle, the pair (k, k)
        for (std::uint8_t k = 0; k < liquid_pairs_.n; ++k)
            wall_bridges_species_.push_back({liquid_pairs_.of(k, k), wall_bridges_->beta, wall_bridges_->v_max_absolute});
    liquid_step_.species_bridges.clear();
    for (const io::SpeciesSpec& sp : spec_.species) liquid_step_.species_bridges.push_back(sp.bridges ? 1 : 0);
}

void Simulation::initialise(std::vector<io::ParticleRecord> particles)
{
    const double r_max = grid_radius(spec_, max_radius(particles));
    set_up_grid(r_max);
    set_up_meshes(r_max);
    check_mesh_overlaps(spec_, meshes_, particles);

    // Initial cut, by particles (no contact is known yet): each rank weighs a share of the list
    // (every rank holds all of it), the sum over ranks is the full per-cell work.
    const int me = parallel::rank(comm_), n_ranks = parallel::size(comm_);
    std::vector<std::int64_t> work(static_cast<std::size_t>(grid_.num_cells()), 0);
    for (std::size_t k = me; k < particles.size(); k += n_ranks)
        work[grid_.cell_of(grid_.wrap(particles[k].x))] += parallel::WorkWeights::particle;
    cell_owner_ = parallel::decompose(grid_, work, {}, comm_);

    // per species (one without [[species]] tables: [particle] and [liquid]): density and film
    std::vector<double> density{spec_.particle.density}, film_fraction{spec_.liquid.initial_film_fraction};
    if (!spec_.species.empty()) {
        density.clear();
        film_fraction.clear();
        for (const io::SpeciesSpec& sp : spec_.species) {
            density.push_back(sp.particle.density);
            film_fraction.push_back(sp.bridges ? sp.initial_film_fraction : 0.0);
        }
    }
    std::size_t mine = 0;
    for (const auto& p : particles) mine += cell_owner_[grid_.cell_of(grid_.wrap(p.x))] == me;
    store_.reserve(mine);
    for (const auto& p : particles) {
        const Vec3 x = grid_.wrap(p.x);
        if (cell_owner_[grid_.cell_of(x)] != me) continue;
        const double volume = sphere_volume(p.radius);
        const double m = solid_sphere_mass(density[p.species], p.radius);
        const double film = !liquid_ ? 0.0 : (p.has_film ? p.film : film_fraction[p.species] * volume);
        store_.add_owned(p.id, x, p.v, p.omega, p.radius, m, solid_sphere_inertia(m, p.radius), film, p.species);
    }
    std::vector<io::ParticleRecord>().swap(particles);  // every rank read all of them: gone before the first list
    census_ = parallel::take_census(store_, comm_);
    rebuild(false);
    liquid_initial_ = total_liquid(*this).total();
    compute_forces();
    // Pairs that touch at the start (a packed bed from a CSV file) are contacts without a bridge:
    // their bridges form now, as they would on touching during the run (liquid is conserved).
    if (liquid_) liquid_events();
}

void Simulation::set_up_grid(double r_max)
{
    const Domain domain = make_domain(spec_);
    // The list holds the pairs within contact + skin, and every bridged pair (listed at each
    // rebuild whatever its distance: a bridge reaches at most the rupture distance of the
    // largest bridge). The cells, and with them the halo, reach that far, so a bridged
    // partner is always present; new bridges form only on contact, which the skin covers.
    margin_ = spec_.neighbor.skin;
    // (the largest over the species pairs: their contact angles set the rupture distance)
    double bridge_reach = 0.0;
    if (liquid_)
        for (const physics::LiquidBridgeParams& pair : liquid_pairs_.values)
            bridge_reach = std::max(bridge_reach, physics::rupture_distance(pair, physics::bridge_max_volume(
                                                                                      pair, physics::bridge_radius(r_max, r_max))));
    grid_ = make_grid(spec_, domain, 2.0 * r_max + margin_ + bridge_reach, r_max);
}

void Simulation::set_up_meshes(double r_max)
{
    // the candidates of a binning hold while a particle moves less than the skin from it; a mesh
    // with bridges lists its triangles out to the largest bridge's rupture distance beyond that
    const double bridge_reach = wall_bridges_ ? physics::mesh_bridge_reach(wall_bridges_species_, r_max) : 0.0;
    meshes_ = make_mesh_walls(spec_, r_max + spec_.neighbor.skin, bridge_reach);
}

void Simulation::bin_meshes(std::vector<physics::MeshSlotRecord> carried)
{
    if (meshes_.empty()) return;
    mesh_contacts_.bin(store_, meshes_, spec_.neighbor.skin, time(), std::move(carried));
}

double Simulation::max_displacement_squared()
{
    double d2 = 0.0;
    for (std::size_t i = 0; i < store_.num_owned(); ++i)
        d2 = std::max(d2, grid_.minimum_image(store_.x[i] - store_.x_at_build[i]).squaredNorm());
    // the watched stop flag rides along as a second element: one collective per step either way
    double both[2] = {d2, stop_flag_ != nullptr ? static_cast<double>(*stop_flag_) : 0.0};
    parallel::check_mpi(MPI_Allreduce(MPI_IN_PLACE, both, 2, MPI_DOUBLE, MPI_MAX, comm_), "MPI_Allreduce");
    stop_signal_ = static_cast<int>(both[1]);
    return both[0];
}

void Simulation::refuse_runaway(double moved2)
{
    // The list is rebuilt once a particle has moved skin/2, so it can only have moved beyond the
    // skin in a single step: 100 m/s at the reference dt, far beyond any granular flow. Bridged
    // and touching pairs may have left the cells' reach: stop with the particle named.
    GlobalId id = std::numeric_limits<GlobalId>::max();
    for (std::size_t i = 0; i < store_.num_owned(); ++i)
        if (grid_.minimum_image(store_.x[i] - store_.x_at_build[i]).squaredNorm() == moved2) id = std::min(id, store_.gid[i]);
    id = parallel::allreduce(static_cast<unsigned long long>(id), parallel::Op::Min, comm_);
    char text[320];
    std::snprintf(text, sizeof text,
                  "step %lld: particle %llu moved %.3g m since the last neighbour-list build, more than neighbor.skin = %.3g m: its speed "
                  "is far too high for time.dt = %.3g s (gravity, drum.rpm, the initial velocities or forces out of range?)",
                  static_cast<long long>(step_), static_cast<unsigned long long>(id), std::sqrt(moved2), spec_.neighbor.skin,
                  dt_);
    throw io::CaseError(text);
}

void Simulation::advance()
{
    timer_.restart();
    kick_half(store_, dt_);
    drift(store_, dt_);
    if (grid_.periodic()[0] || grid_.periodic()[1] || grid_.periodic()[2])
        for (std::size_t i = 0; i < store_.num_owned(); ++i) store_.x[i] = grid_.wrap(store_.x[i]);
    ++step_;
    timer_.mark(Phase::Integrate);

    const double half_skin = 0.5 * spec_.neighbor.skin;
    const bool forced = rebalance_requested_ ||
                        (spec_.parallel.force_rebalance_step >= 0 && step_ == spec_.parallel.force_rebalance_step);
    const double moved2 = max_displacement_squared();  // every step: it also carries the stop flag
    if (!rebuild_requested_ && moved2 > spec_.neighbor.skin * spec_.neighbor.skin) refuse_runaway(moved2);
    if (forced || rebuild_requested_ || moved2 > half_skin * half_skin) {
        rebalance_requested_ = false;
        rebuild_requested_ = false;
        imbalance_ = measure_imbalance();
        rebuild(forced || rebalance_due());
        timer_.mark(Phase::Rebuild);
    } else {
        halo_.start_update(store_);  // finished inside compute_forces, after the owned-owned pairs
        timer_.mark(Phase::Halo);
        // moved since the binning <= moved since the build now + at the binning (both global maxima)
        const double moved = std::sqrt(moved2);
        if (!meshes_.empty() && mesh_contacts_.needs_binning(meshes_, moved + mesh_bin_moved_, time())) {
            bin_meshes(mesh_contacts_.slot_records(store_));
            mesh_bin_moved_ = moved;
            timer_.mark(Phase::Walls);
        }
    }
    compute_forces();
    if (liquid_) liquid_events();
    timer_.restart();
    kick_half(store_, dt_);
    timer_.mark(Phase::Integrate);
}

void Simulation::compute_forces()
{
    timer_.restart();
    reset_forces_to_gravity(store_, spec_.gravity);
    physics::set_rotation(walls_, drum_angular_velocity(time()));
    std::visit(
        [this](const auto& model) {
            using Law = typename std::decay_t<decltype(model)>::Law;
            physics::evaluate_pairs<Law>(store_, list_, grid_, model.particle, liquid_ ? &liquid_pairs_ : nullptr, dt_,
                                         contacts_.histories(), pair_results_, events_, [this] {
                                             timer_.mark(Phase::Pairs);
                                             halo_.finish_update(store_);
                                             timer_.mark(Phase::Halo);
                                         });
            timer_.mark(Phase::Pairs);
            physics::gather_pair_forces(store_, list_, pair_results_);
            timer_.mark(Phase::Gather);
            physics::add_wall_forces<Law>(store_, walls_, wall_contacts_, model.wall, dt_, wall_batch_);
            if (!meshes_.empty()) physics::add_mesh_wall_forces<Law>(store_, meshes_, mesh_contacts_, model.mesh, time(), dt_);
            timer_.mark(Phase::Walls);
        },
        model_);
}

void Simulation::rebuild(bool repartition)
{
    ++rebuilds_;
    // 1. keep the history of every engaged contact, keyed by its ids (a wall contact: by the
    //    particle's id and the wall)
    contacts_.save_engaged(store_, list_);
    wall_contacts_.save_engaged(store_);

    // 2. new owners: a new cut when asked, then every particle to the owner of its cell
    if (repartition) {
        const std::vector<std::int64_t> work = parallel::particle_work(list_, contacts_.histories(), store_.num_owned());
        std::vector<std::int64_t> cell_work(static_cast<std::size_t>(grid_.num_cells()), 0);
        for (std::size_t i = 0; i < store_.num_owned(); ++i) cell_work[grid_.cell_of(store_.x[i])] += work[i];
        cell_owner_ = parallel::decompose(grid_, cell_work, cell_owner_, comm_);
        ++rebalances_;
    }
    std::vector<int> dest(store_.num_owned());
    for (std::size_t i = 0; i < store_.num_owned(); ++i) dest[i] = cell_owner_[grid_.cell_of(store_.x[i])];

    // 3. migrate, each particle with the histories of its engaged contacts (with particles and
    //    with walls), and its mesh slots
    carried_mesh_slots_ = send_mesh_slots(dest);
    store_.clear_ghosts();
    const auto sent = static_cast<std::int64_t>(parallel::migrate_with_records<HistoryRecord, WallHistoryRecord>(
        store_, dest, on_migrate, comm_,
        [this](std::size_t i) { return std::make_tuple(contacts_.records_of(i, list_), wall_contacts_.records_of(i, store_)); },
        [this](std::size_t, const auto& arrived) { adopt_records(arrived); }));
    migrations_ += sent;
    if (repartition) rebalance_migrations_ += sent;
    arrange_after_migration();
    if (repartition) imbalance_after_cut_ = measure_imbalance();
    std::copy(store_.x.begin(), store_.x.begin() + static_cast<std::ptrdiff_t>(store_.num_owned()), store_.x_at_build.begin());
}

double Simulation::measure_imbalance() const
{
    std::int64_t mine = 0;
    for (const std::int64_t w : parallel::particle_work(list_, contacts_.histories(), store_.num_owned())) mine += w;
    return parallel::load_imbalance(static_cast<double>(mine), comm_);
}

bool Simulation::rebalance_due() const
{
    // A cut that could not do better than the threshold (coarse cells, few per rank) is not
    // repeated at every rebuild: the work must have drifted 1 % past what that cut gave.
    constexpr double k_drift_past_last_cut = 1.01;
    return imbalance_ > spec_.parallel.rebalance_threshold && imbalance_ > k_drift_past_last_cut * imbalance_after_cut_;
}

void Simulation::arrange_after_migration()
{
    // 4. owned particles in cell order (neighbours close in memory), then ghosts, then the list
    std::vector<std::size_t> order(store_.num_owned());
    std::iota(order.begin(), order.end(), 0);
    std::vector<int> cell(store_.num_owned());
    for (std::size_t i = 0; i < store_.num_owned(); ++i) cell[i] = grid_.cell_of(store_.x[i]);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return cell[a] != cell[b] ? cell[a] < cell[b] : store_.gid[a] < store_.gid[b];
    });
    store_.permute_owned(order);
    halo_.build(store_, grid_, cell_owner_, comm_);
    list_.build(store_, grid_, margin_, liquid_ ? contacts_.bridged_pairs(store_) : std::vector<std::pair<std::uint32_t, std::uint32_t>>{});

    // 5. the new pairs take their history back; every bridge of an owned particle must be listed
    //    again, or its liquid would be lost: check it
    owned_index_.clear();
    for (std::size_t i = 0; i < store_.num_owned(); ++i) owned_index_[store_.gid[i]] = static_cast<std::uint32_t>(i);
    const std::size_t lost_bridges = contacts_.take_back(store_, list_, owned_index_);
    if (liquid_ && lost_bridges != 0)
        throw std::logic_error("rebuild at step " + std::to_string(step_) + ": " + std::to_string(lost_bridges) +
                               " liquid bridges left the neighbour list before rupturing");
    physics::find_wall_candidates(store_, walls_, spec_.neighbor.skin, owned_index_, wall_contacts_);  // valid while moved < skin/2
    bin_meshes(std::move(carried_mesh_slots_));
    carried_mesh_slots_.clear();
    mesh_bin_moved_ = 0.0;
}

void Simulation::adopt_records(const std::tuple<std::vector<HistoryRecord>, std::vector<WallHistoryRecord>>& arrived)
{
    contacts_.adopt(std::get<0>(arrived));
    wall_contacts_.adopt(std::get<1>(arrived));
}

std::vector<physics::MeshSlotRecord> Simulation::send_mesh_slots(const std::vector<int>& dest)
{
    if (meshes_.empty()) return {};  // the same on every rank: no collective
    const int me = parallel::rank(comm_);
    std::vector<physics::MeshSlotRecord> kept;
    std::vector<std::vector<physics::MeshSlotRecord>> out(static_cast<std::size_t>(parallel::size(comm_)));
    for (std::size_t i = 0; i < store_.num_owned(); ++i)
        if (const physics::MeshSlots* slots = mesh_contacts_.slots_of(i))
            for (std::uint32_t q = 0; q < slots->size(); ++q)
                (dest[i] == me ? kept : out[static_cast<std::size_t>(dest[i])]).push_back({store_.gid[i], q, (*slots)[q]});
    const std::vector<physics::MeshSlotRecord> arrived = parallel::send_to_ranks(out, comm_);
    kept.insert(kept.end(), arrived.begin(), arrived.end());
    return kept;
}

std::optional<std::string> Simulation::audit()
{
    timer_.restart();
    auto result = parallel::audit_particles(store_, census_, step_, comm_);
    if (!result && liquid_)
        result = parallel::audit_bridges(store_, list_, contacts_.histories(), wall_contacts_, halo_, step_, comm_);
    if (!result && liquid_) {
        const double drift = liquid_drift(total_liquid(*this));
        if (!(std::abs(drift) <= k_max_liquid_drift)) {
            char text[160];
            std::snprintf(text, sizeof text, "audit at step %lld: total liquid drifted by %.3e (relative), more than %.0e",
                          static_cast<long long>(step_), drift, k_max_liquid_drift);
            result = text;
        }
    }
    if (!result) ++audits_passed_;
    timer_.mark(Phase::Audit);
    return result;
}

RunCounts Simulation::total_migrations() const
{
    std::vector<std::int64_t> sums{migrations_, rebalance_migrations_};
    parallel::allreduce(sums, parallel::Op::Sum, comm_);
    return {migrations_before_.migrations + sums[0], migrations_before_.rebalance_migrations + sums[1]};
}

parallel::ParticleCensus Simulation::current_census() const { return parallel::take_census(store_, comm_); }

double Simulation::liquid_drift(const physics::LiquidTally& now) const noexcept
{
    if (!liquid_ || liquid_initial_ == 0.0) return 0.0;
    return (now.total() - liquid_initial_) / liquid_initial_;
}

void Simulation::liquid_events()
{
    timer_.restart();
    liquid_step_.begin(list_.num_pairs());
    liquid_step_.film_start = store_.film;
    physics::apply_local_liquid_events(store_, list_, events_, *liquid_, contacts_.histories(), liquid_step_);
    reconcile_bridges();
    physics::resolve_bridges(store_, list_, events_, *liquid_, contacts_.histories(), liquid_step_);
    if (wall_bridges_ && spec_.liquid.wall_bridges) physics::apply_wall_bridges(store_, walls_, wall_contacts_, wall_bridges_species_);
    if (wall_bridges_ && !meshes_.empty()) physics::apply_mesh_wall_bridges(store_, meshes_, mesh_contacts_, wall_bridges_species_, time());
    timer_.mark(Phase::Liquid);
}

void Simulation::reconcile_bridges()
{
    // Offer of one end of a cross-rank bridge, sent to the owner of the other end.
    struct Offer {
        GlobalId to, from;
        double share, added;
    };
    std::vector<std::vector<Offer>> out(halo_.ghost_source_ranks().size());
    for (const std::uint32_t p : liquid_step_.touched_pairs()) {
        const std::uint32_t a = list_.first[p], b = list_.second[p];
        if (store_.is_ghost(a) == store_.is_ghost(b)) continue;  // both owned: nothing to send
        const int mine = store_.is_ghost(a) ? 1 : 0;
        const physics::BridgeOffer& offer = liquid_step_[p].end[mine];
        if (!offer.changed) continue;
        const std::uint32_t ghost = mine == 0 ? b : a;
        out[halo_.ghost_source_index(ghost)].push_back({store_.gid[ghost], store_.gid[mine == 0 ? a : b], offer.share, offer.added});
    }
    for (const Offer& record : halo_.send_to_ghost_owners(out)) {
        const Incidence* e = list_.find_incidence(store_, owned_index_.at(record.to), record.from);
        if (e == nullptr)
            throw std::logic_error("bridge reconciliation: particle " + std::to_string(record.to) + " has no pair with " +
                                   std::to_string(record.from));
        physics::BridgeOffer& theirs = liquid_step_.touch(e->pair, contacts_.histories()[e->pair]).end[e->is_first ? 1 : 0];
        theirs = {record.share, record.added, true};
    }
}

std::vector<std::pair<PairKey, ContactHistory*>> Simulation::listed_pairs_for_test()
{
    std::vector<std::pair<PairKey, ContactHistory*>> out;
    PairHistories& histories = contacts_.histories();
    for (std::size_t p = 0; p < list_.num_pairs(); ++p)
        if (histories.has_slot(p)) out.push_back({{store_.gid[list_.first[p]], store_.gid[list_.second[p]]}, &histories.claim(p)});
    return out;
}

}  // namespace wetdem::drivers
