#include "drivers/simulation.hpp"

#include "core/integrator.hpp"
#include "core/keyed_random.hpp"
#include "drivers/scenario.hpp"
#include "parallel/comm.hpp"
#include "parallel/migration.hpp"
#include "parallel/partition.hpp"
#include "physics/wall_forces.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

namespace wetdem::drivers {

namespace {
constexpr double k_pi = 3.14159265358979323846;
}

std::size_t PairKeyHash::operator()(const PairKey& k) const noexcept
{
    return static_cast<std::size_t>(mix64(k.first * 0x9e3779b97f4a7c15ULL ^ k.second));
}

Simulation::Simulation(const io::SimulationSpec& spec, MPI_Comm comm) : Simulation(spec, make_initial_particles(spec), comm) {}

Simulation::Simulation(const io::SimulationSpec& spec, const std::vector<io::ParticleRecord>& particles, MPI_Comm comm)
    : spec_(spec), comm_(comm), dt_(spec.time.dt), model_(make_contact_model(spec)), walls_(make_walls(spec))
{
    initialise(particles);
}

void Simulation::initialise(const std::vector<io::ParticleRecord>& particles)
{
    const Domain domain = make_domain(spec_);
    margin_ = spec_.neighbor.skin;
    const double r_max = std::max(max_radius(particles), spec_.particle.radius);
    grid_ = CellGrid(domain.lo, domain.hi, 2.0 * r_max + margin_, domain.periodic);

    // Initial cut: each rank counts a share of the list (every rank holds all of it), the sum
    // over ranks is the full per-cell count.
    const int me = parallel::rank(comm_), n_ranks = parallel::size(comm_);
    std::vector<std::int64_t> counts(static_cast<std::size_t>(grid_.num_cells()), 0);
    for (std::size_t k = me; k < particles.size(); k += n_ranks) ++counts[grid_.cell_of(grid_.wrap(particles[k].x))];
    cell_owner_ = parallel::decompose(grid_, counts, {}, comm_);

    const double density = spec_.particle.density;
    for (const auto& p : particles) {
        const Vec3 x = grid_.wrap(p.x);
        if (cell_owner_[grid_.cell_of(x)] != me) continue;
        const double m = density * 4.0 / 3.0 * k_pi * p.radius * p.radius * p.radius;
        store_.add_owned(p.id, x, p.v, p.omega, p.radius, m, 0.4 * m * p.radius * p.radius, p.film);
    }
    census_ = parallel::take_census(store_, comm_);
    rebuild(false);
    compute_forces();
}

double Simulation::max_displacement_squared() const
{
    double d2 = 0.0;
    for (std::size_t i = 0; i < store_.num_owned(); ++i)
        d2 = std::max(d2, grid_.minimum_image(store_.x[i] - x_at_build_[i]).squaredNorm());
    return parallel::allreduce(d2, parallel::Op::Max, comm_);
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
    if (forced || max_displacement_squared() > half_skin * half_skin) {
        rebalance_requested_ = false;
        imbalance_ = parallel::load_imbalance(store_.num_owned(), comm_);
        rebuild(forced || imbalance_ > spec_.parallel.rebalance_threshold);
        timer_.mark(Phase::Rebuild);
    } else {
        halo_.update(store_);
        timer_.mark(Phase::Halo);
    }
    compute_forces();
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
            physics::evaluate_pairs<Law>(store_, list_, grid_, model.particle, dt_, pair_history_, pair_results_);
            physics::gather_pair_forces(store_, list_, pair_results_);
            timer_.mark(Phase::Pairs);
            physics::add_wall_forces<Law>(store_, walls_, model.wall, dt_);
            timer_.mark(Phase::Walls);
        },
        model_);
}

void Simulation::rebuild(bool repartition)
{
    ++rebuilds_;
    // 1. keep the history of every live contact, keyed by its ids
    saved_history_.clear();
    std::vector<PairKey> keys(list_.num_pairs());
    for (std::size_t p = 0; p < list_.num_pairs(); ++p) {
        keys[p] = {store_.gid[list_.first[p]], store_.gid[list_.second[p]]};
        if (pair_history_[p].touching) saved_history_[keys[p]] = pair_history_[p];
    }

    // 2. new owners: a new cut when asked, then every particle to the owner of its cell
    if (repartition) {
        std::vector<std::int64_t> counts(static_cast<std::size_t>(grid_.num_cells()), 0);
        for (std::size_t i = 0; i < store_.num_owned(); ++i) ++counts[grid_.cell_of(store_.x[i])];
        cell_owner_ = parallel::decompose(grid_, counts, cell_owner_, comm_);
        ++rebalances_;
    }
    std::vector<int> dest(store_.num_owned());
    for (std::size_t i = 0; i < store_.num_owned(); ++i) dest[i] = cell_owner_[grid_.cell_of(store_.x[i])];

    // 3. migrate, each particle with the histories of its live contacts
    using Entry = std::pair<PairKey, ContactHistory>;
    auto pack = [this, &keys](std::size_t i, std::vector<std::byte>& buf) {
        for (const Incidence* e = list_.incident_begin(i); e != list_.incident_end(i); ++e) {
            if (!pair_history_[e->pair].touching) continue;
            const Entry entry{keys[e->pair], pair_history_[e->pair]};
            const std::size_t at = buf.size();
            buf.resize(at + sizeof(Entry));
            std::memcpy(buf.data() + at, &entry, sizeof(Entry));
        }
    };
    auto unpack = [this](std::size_t, const std::byte* data, std::size_t bytes) {
        for (std::size_t at = 0; at + sizeof(Entry) <= bytes; at += sizeof(Entry)) {
            Entry entry;
            std::memcpy(static_cast<void*>(&entry), data + at, sizeof(Entry));
            saved_history_[entry.first] = entry.second;
        }
    };
    store_.clear_ghosts();
    migrations_ += static_cast<std::int64_t>(parallel::migrate(store_, dest, comm_, pack, unpack));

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
    list_.build(store_, grid_, margin_);

    // 5. the new pairs take their history back
    pair_history_.assign(list_.num_pairs(), ContactHistory{});
    for (std::size_t p = 0; p < list_.num_pairs(); ++p) {
        const auto it = saved_history_.find({store_.gid[list_.first[p]], store_.gid[list_.second[p]]});
        if (it != saved_history_.end()) pair_history_[p] = it->second;
    }
    x_at_build_.assign(store_.x.begin(), store_.x.begin() + static_cast<std::ptrdiff_t>(store_.num_owned()));
}

std::optional<std::string> Simulation::audit()
{
    timer_.restart();
    auto result = parallel::audit_particles(store_, census_, step_, comm_);
    timer_.mark(Phase::Audit);
    return result;
}

Vec3 Simulation::drum_angular_velocity(double t) const noexcept
{
    if (spec_.scenario != io::Scenario::Drum || t < spec_.drum.settle_time) return Vec3::Zero();
    return Vec3(0.0, 2.0 * k_pi * spec_.drum.rpm / 60.0, 0.0);
}

double Simulation::wall_angle() const noexcept
{
    if (spec_.scenario != io::Scenario::Drum) return 0.0;
    return std::max(0.0, time() - spec_.drum.settle_time) * 2.0 * k_pi * spec_.drum.rpm / 60.0;
}

double Simulation::total_kinetic_energy() const
{
    return parallel::allreduce(kinetic_energy(store_), parallel::Op::Sum, comm_);
}

std::int64_t Simulation::total_contacts() const
{
    const auto local = static_cast<std::int64_t>(physics::count_owned_contacts(store_, list_, pair_results_));
    return parallel::allreduce(local, parallel::Op::Sum, comm_);
}

std::optional<ContactHistory> Simulation::contact_history(GlobalId a, GlobalId b) const
{
    const PairKey key{std::min(a, b), std::max(a, b)};
    for (std::size_t p = 0; p < list_.num_pairs(); ++p)
        if (store_.gid[list_.first[p]] == key.first && store_.gid[list_.second[p]] == key.second) return pair_history_[p];
    return std::nullopt;
}

std::vector<std::pair<PairKey, ContactHistory>> Simulation::live_contacts() const
{
    std::vector<std::pair<PairKey, ContactHistory>> out;
    for (std::size_t p = 0; p < list_.num_pairs(); ++p)
        if (pair_history_[p].touching && !store_.is_ghost(list_.first[p]))
            out.push_back({{store_.gid[list_.first[p]], store_.gid[list_.second[p]]}, pair_history_[p]});
    return out;
}

}  // namespace wetdem::drivers
