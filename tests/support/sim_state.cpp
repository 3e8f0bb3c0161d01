#include "tests/support/sim_state.hpp"

#include "parallel/comm.hpp"

#include <algorithm>
#include <cstring>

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

bool same(const ContactHistory& a, const ContactHistory& b)
{
    return same(a.tangential_spring, b.tangential_spring) && same(a.rolling_spring, b.rolling_spring) &&
           a.touching == b.touching;
}

bool same(const ParticleState& a, const ParticleState& b)
{
    if (a.gid != b.gid || !same(a.x, b.x) || !same(a.v, b.v) || !same(a.omega, b.omega) ||
        std::memcmp(&a.film, &b.film, sizeof(double)) != 0)
        return false;
    for (int w = 0; w < k_max_walls; ++w)
        if (!same(a.walls[w], b.walls[w])) return false;
    return true;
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
        p.walls = s.wall_history[i];
        append(particles, p);
    }
    for (const auto& [key, history] : sim.live_contacts()) append(contacts, ContactState{key.first, key.second, history});
    RunState state;
    state.particles = unpack_all<ParticleState>(parallel::gather_bytes(particles, 0, sim.comm()));
    state.contacts = unpack_all<ContactState>(parallel::gather_bytes(contacts, 0, sim.comm()));
    std::sort(state.particles.begin(), state.particles.end(),
              [](const ParticleState& a, const ParticleState& b) { return a.gid < b.gid; });
    std::sort(state.contacts.begin(), state.contacts.end(), [](const ContactState& a, const ContactState& b) {
        return a.first != b.first ? a.first < b.first : a.second < b.second;
    });
    return state;
}

long first_particle_difference(const RunState& a, const RunState& b)
{
    if (a.particles.size() != b.particles.size()) return 0;
    for (std::size_t k = 0; k < a.particles.size(); ++k)
        if (!same(a.particles[k], b.particles[k])) return static_cast<long>(k);
    return -1;
}

long first_contact_difference(const RunState& a, const RunState& b)
{
    if (a.contacts.size() != b.contacts.size()) return 0;
    for (std::size_t k = 0; k < a.contacts.size(); ++k)
        if (!same(a.contacts[k], b.contacts[k])) return static_cast<long>(k);
    return -1;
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

}  // namespace wetdem::testing
