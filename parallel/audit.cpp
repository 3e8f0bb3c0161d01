#include "parallel/audit.hpp"

#include "parallel/comm.hpp"
#include "core/keyed_random.hpp"

#include <cmath>
#include <limits>

namespace wetdem::parallel {

namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

/// Name of the first non-finite field of particle i, or nullptr.
const char* bad_field(const ParticleStore& s, std::size_t i)
{
    if (!finite(s.x[i])) return "position";
    if (!finite(s.v[i])) return "velocity";
    if (!finite(s.omega[i])) return "angular velocity";
    if (!finite(s.force[i])) return "force";
    if (!finite(s.torque[i])) return "torque";
    if (!std::isfinite(s.film[i])) return "film volume";
    return nullptr;
}

}  // namespace

ParticleCensus take_census(const ParticleStore& store, MPI_Comm comm)
{
    ParticleCensus c;
    c.count = static_cast<std::int64_t>(store.num_owned());
    for (std::size_t i = 0; i < store.num_owned(); ++i) c.id_checksum += mix64(store.gid[i]);
    c.count = allreduce(c.count, Op::Sum, comm);
    c.id_checksum = allreduce(c.id_checksum, Op::Sum, comm);
    return c;
}

std::optional<std::string> audit_particles(const ParticleStore& store, const ParticleCensus& expected,
                                           std::int64_t step, MPI_Comm comm)
{
    // Non-finite values: the lowest offending id over all ranks is reported by its owner.
    constexpr GlobalId none = std::numeric_limits<GlobalId>::max();
    GlobalId worst = none;
    const char* field = nullptr;
    for (std::size_t i = 0; i < store.num_owned(); ++i) {
        if (store.gid[i] >= worst) continue;
        if (const char* f = bad_field(store, i)) {
            worst = store.gid[i];
            field = f;
        }
    }
    const GlobalId global_worst = allreduce(worst, Op::Min, comm);
    if (global_worst != none) {
        const int reporter = allreduce(worst == global_worst ? rank(comm) : -1, Op::Max, comm);
        std::string message;
        if (rank(comm) == reporter)
            message = "audit at step " + std::to_string(step) + ": particle " + std::to_string(global_worst) +
                      " has a non-finite " + field;
        broadcast(message, reporter, comm);
        return message;
    }
    const ParticleCensus now = take_census(store, comm);
    if (now.count != expected.count)
        return "audit at step " + std::to_string(step) + ": " + std::to_string(now.count) + " particles, expected " +
               std::to_string(expected.count) + " (particles lost or duplicated)";
    if (!(now == expected))
        return "audit at step " + std::to_string(step) + ": particle id checksum changed (a particle was duplicated "
               "and another lost)";
    return std::nullopt;
}

}  // namespace wetdem::parallel
