#include "tests/support/sim_state.hpp"

#include "drivers/measures.hpp"
#include "drivers/scenario.hpp"
#include "parallel/comm.hpp"
#include "io/csv_particles.hpp"

#include <algorithm>
#include <cstring>
#include <optional>

namespace wetdem::testing {

namespace {

template <class T>
void append(std::vector<std::byte>& buf, const T& value)
{
    const std::size_t at = buf.size();
    buf.resize(at + sizeof(T));
    std::memcpy(buf.data() + at, &value, sizeof(T));
}

template <class T>
std::vector<T> unpack_all(const std::vector<std::byte>& bytes)
{
    std::vector<T> out(bytes.size() / sizeof(T));
    if (!out.empty()) std::memcpy(static_cast<void*>(out.data()), bytes.data(), out.size() * sizeof(T));
    return out;
}

bool same(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

bool same(const ContactHistory& a, const ContactHistory& b)
{
    return same(a.tangential_spring, b.tangential_spring) && same(a.rolling_spring, b.rolling_spring) &&
           same_bits(a.share_first, b.share_first) && same_bits(a.share_second, b.share_second) &&
           a.touching == b.touching && a.wet == b.wet && a.formed_dry == b.formed_dry;
}

bool same(const ParticleState& a, const ParticleState& b)
{
    return a.gid == b.gid && same(a.x, b.x) && same(a.v, b.v) && same(a.omega, b.omega) && same_bits(a.film, b.film);
}

bool same(const WallContactState& a, const WallContactState& b)
{
    return a.particle == b.particle && a.wall == b.wall && same(a.history, b.history);
}

/// The particle id of the first wall contact that differs between a and b (one list may be
/// shorter), or none.
std::optional<GlobalId> first_wall_contact_difference(const RunState& a, const RunState& b)
{
    const std::vector<WallContactState>&x = a.wall_contacts, &y = b.wall_contacts;
    const std::size_t common = std::min(x.size(), y.size());
    for (std::size_t k = 0; k < common; ++k)
        if (!same(x[k], y[k])) return std::min(x[k].particle, y[k].particle);
    if (x.size() != y.size()) return (x.size() > common ? x : y)[common].particle;
    return std::nullopt;
}

bool same(const ContactState& a, const ContactState& b)
{
    return a.first == b.first && a.second == b.second && same(a.history, b.history);
}

}  // namespace

RunState gather_state(const drivers::Simulation& sim)
{
    const ParticleStore& s = sim.particles();
    std::vector<std::byte> particles, contacts;
    for (std::size_t i = 0; i < s.num_owned(); ++i) {
        ParticleState p;
        p.gid = s.gid[i];
        p.x = s.x[i];
        p.v = s.v[i];
        p.omega = s.omega[i];
        p.film = s.film[i];
        append(particles, p);
    }
    for (const auto& [key, history] : touching_contacts(sim)) append(contacts, ContactState{key.first, key.second, history});
    std::vector<std::byte> wall_contacts;
    for (const WallHistoryRecord& r : sim.wall_contacts().engaged_records(s))
        append(wall_contacts, WallContactState{r.particle, r.wall, r.history});
    RunState state;
    state.particles = unpack_all<ParticleState>(parallel::gather_bytes(particles, 0, sim.comm()));
    state.contacts = unpack_all<ContactState>(parallel::gather_bytes(contacts, 0, sim.comm()));
    state.wall_contacts = unpack_all<WallContactState>(parallel::gather_bytes(wall_contacts, 0, sim.comm()));
    std::sort(state.particles.begin(), state.particles.end(),
              [](const ParticleState& a, const ParticleState& b) { return a.gid < b.gid; });
    std::sort(state.contacts.begin(), state.contacts.end(), [](const ContactState& a, const ContactState& b) {
        return a.first != b.first ? a.first < b.first : a.second < b.second;
    });
    std::sort(state.wall_contacts.begin(), state.wall_contacts.end(), [](const WallContactState& a, const WallContactState& b) {
        return a.particle != b.particle ? a.particle < b.particle : a.wall < b.wall;
    });
    return state;
}

long first_particle_difference(const RunState& a, const RunState& b)
{
    if (a.particles.size() != b.particles.size() || a.particles.empty()) return a.particles.size() == b.particles.size() ? -1 : 0;
    std::size_t first = a.particles.size();
    for (std::size_t k = 0; k < a.particles.size() && first == a.particles.size(); ++k)
        if (!same(a.particles[k], b.particles[k])) first = k;
    if (const std::optional<GlobalId> id = first_wall_contact_difference(a, b)) {
        const auto at = std::lower_bound(a.particles.begin(), a.particles.end(), *id,
                                         [](const ParticleState& p, GlobalId gid) { return p.gid < gid; });
        const auto holder = static_cast<std::size_t>(at - a.particles.begin());  // of a wall contact of no particle: the last
        first = std::min(first, std::min(holder, a.particles.size() - 1));
    }
    return first == a.particles.size() ? -1 : static_cast<long>(first);
}

long first_contact_difference(const RunState& a, const RunState& b)
{
    if (a.contacts.size() != b.contacts.size()) return 0;
    for (std::size_t k = 0; k < a.contacts.size(); ++k)
        if (!same(a.contacts[k], b.contacts[k])) return static_cast<long>(k);
    return -1;
}

Differences differences_on_root(const RunState& a, const RunState& b, MPI_Comm comm)
{
    std::vector<long> diff{-1, -1};
    if (parallel::rank(comm) == 0) {
        diff[0] = first_particle_difference(a, b);
        diff[1] = first_contact_difference(a, b);
    }
    parallel::broadcast(diff, 0, comm);
    return {diff[0], diff[1]};
}

RunState run_and_gather(const io::SimulationSpec& spec, MPI_Comm comm, long steps, long rebalance_at_step)
{
    drivers::Simulation sim(spec, comm);
    for (long k = 0; k < steps; ++k) {
        if (k == rebalance_at_step) sim.request_rebalance();
        sim.advance();
    }
    return gather_state(sim);
}

OneRankComparison compare_with_one_rank(const io::SimulationSpec& spec, long steps, long rebalance_at)
{
    RunState reference;
    if (parallel::rank(MPI_COMM_WORLD) == 0) reference = run_and_gather(spec, MPI_COMM_SELF, steps);
    const RunState parallel_run = run_and_gather(spec, MPI_COMM_WORLD, steps, rebalance_at);
    const Differences diff = differences_on_root(reference, parallel_run, MPI_COMM_WORLD);
    std::vector<long> contacts{static_cast<long>(parallel_run.contacts.size())};  // filled on rank 0
    parallel::broadcast(contacts, 0, MPI_COMM_WORLD);
    return {diff.particle, diff.contact, contacts[0]};
}

io::SimulationSpec glass_box_spec(long n_target, Vec3 box_size, std::array<bool, 3> periodic)
{
    io::SimulationSpec spec;
    spec.scenario = io::Scenario::Box;
    spec.box.lo = Vec3::Zero();
    spec.box.hi = box_size;
    spec.box.periodic = periodic;
    spec.init.count = n_target;
    spec.init.speed = 0.05;
    spec.time.dt = 2.5e-6;
    return spec;
}

io::SimulationSpec wet_box_spec(double distribution_coefficient)
{
    io::SimulationSpec spec = glass_box_spec(0, Vec3::Constant(0.02), {false, false, false});
    spec.box.lo = Vec3::Constant(-0.01);
    spec.box.hi = Vec3::Constant(0.01);
    spec.gravity = Vec3::Zero();
    spec.init.source = io::ParticleSource::Csv;  // particles are passed explicitly
    spec.liquid.enabled = true;
    spec.liquid.distribution_coefficient = distribution_coefficient;
    return spec;
}

io::ParticleRecord bead(GlobalId id, const Vec3& x, const Vec3& v, double film)
{
    io::ParticleRecord p;
    p.id = id;
    p.x = x;
    p.v = v;
    p.radius = 1.25e-3;
    p.film = film;
    p.has_film = true;
    return p;
}

namespace {
constexpr double k_shear_wall_speed = 3.0;  // m/s
}

io::SimulationSpec sheared_box_spec(bool wet)
{
    auto spec = glass_box_spec(560, Vec3(0.06, 0.015, 0.015), {true, true, false});
    spec.init.lattice_gap = 0.02e-3;
    spec.init.jitter = 0.01e-3;
    spec.init.speed = 0.05;
    spec.gravity = Vec3::Zero();
    spec.box.wall_velocity[4] = Vec3(-k_shear_wall_speed, 0.0, 0.0);  // zlo
    spec.box.wall_velocity[5] = Vec3(k_shear_wall_speed, 0.0, 0.0);   // zhi
    spec.liquid.enabled = wet;
    return spec;
}

std::vector<io::ParticleRecord> sheared_particles(const io::SimulationSpec& spec)
{
    auto particles = drivers::make_initial_particles(spec);
    const double height = spec.box.hi.z() - spec.box.lo.z();
    for (auto& p : particles) p.v.x() += k_shear_wall_speed * (2.0 * p.x.z() / height - 1.0);
    return particles;
}

double bridge_volume(const drivers::Simulation& sim, GlobalId a, GlobalId b)
{
    const auto h = contact_history(sim, a, b);
    const double mine = !h ? -1.0 : (h->wet ? h->bridge_volume() : 0.0);
    return parallel::allreduce(mine, parallel::Op::Max, sim.comm());
}

namespace {
long owned_slot(const drivers::Simulation& sim, GlobalId id)
{
    const ParticleStore& s = sim.particles();
    for (std::size_t i = 0; i < s.num_owned(); ++i)
        if (s.gid[i] == id) return static_cast<long>(i);
    return -1;
}
}  // namespace

double film_of(const drivers::Simulation& sim, GlobalId id)
{
    const long i = owned_slot(sim, id);
    return parallel::allreduce(i >= 0 ? sim.particles().film[i] : -1.0, parallel::Op::Max, sim.comm());
}

void set_film(drivers::Simulation& sim, GlobalId id, double film)
{
    const long i = owned_slot(sim, id);
    if (i >= 0) sim.particles().film[i] = film;
}

void set_velocity(drivers::Simulation& sim, GlobalId id, const Vec3& v)
{
    const long i = owned_slot(sim, id);
    if (i >= 0) sim.particles().v[i] = v;
}

void move_particle(drivers::Simulation& sim, GlobalId id, const Vec3& x, const Vec3& v)
{
    const long i = owned_slot(sim, id);
    if (i >= 0) {
        sim.particles().x[i] = x;
        sim.particles().v[i] = v;
        sim.particles().force[i] = Vec3::Zero();
    }
    sim.request_rebuild();
}

}  // namespace wetdem::testing
