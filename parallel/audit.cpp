#include "parallel/audit.hpp"

#include "parallel/comm.hpp"
#include "core/keyed_random.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <unordered_map>

namespace wetdem::parallel {

namespace {

/// Name of the first non-finite field of particle i, or nullptr.
const char* bad_field(const ParticleStore& s, std::size_t i)
{
    if (!s.x[i].allFinite()) return "position";
    if (!s.v[i].allFinite()) return "velocity";
    if (!s.omega[i].allFinite()) return "angular velocity";
    if (!s.force[i].allFinite()) return "force";
    if (!s.torque[i].allFinite()) return "torque";
    if (!std::isfinite(s.film[i])) return "film volume";
    // finite speeds can still overflow the energy (a restart from an edited checkpoint, |w| = 1e308)
    if (!std::isfinite(0.5 * s.mass[i] * s.v[i].squaredNorm() + 0.5 * s.inertia[i] * s.omega[i].squaredNorm()))
        return "kinetic energy (its speed or spin overflows)";
    return nullptr;
}

/// The failure to report when several ranks find some: each rank offers its findings with a
/// key, the lowest key over all ranks wins and its finder's message goes to every rank.
class Finding {
public:
    using Key = std::pair<std::uint64_t, std::uint64_t>;
    static constexpr std::uint64_t k_none = std::numeric_limits<std::uint64_t>::max();

    [[nodiscard]] bool beats(const Key& key) const noexcept { return key < key_; }
    /// Keeps the finding if its key is lower than the one kept; `message` is called only then.
    template <class Message>
    void offer(const Key& key, Message&& message)
    {
        if (!beats(key)) return;
        key_ = key;
        message_ = message();
    }
    /// The winning message on every rank, or nothing when no rank found anything. Collective.
    [[nodiscard]] std::optional<std::string> agree(MPI_Comm comm) const
    {
        const std::uint64_t first = allreduce(key_.first, Op::Min, comm);
        if (first == k_none) return std::nullopt;
        const std::uint64_t second = allreduce(key_.first == first ? key_.second : k_none, Op::Min, comm);
        const int reporter = allreduce(key_ == Key{first, second} ? rank(comm) : -1, Op::Max, comm);
        std::string message = message_;
        broadcast(message, reporter, comm);
        return message;
    }

private:
    Key key_{k_none, k_none};
    std::string message_;
};

std::string at_step(std::int64_t step) { return "audit at step " + std::to_string(step) + ": "; }

/// A bad share or film volume v (nullptr when it is finite and >= 0).
const char* bad_volume(double v) { return !std::isfinite(v) ? "a non-finite" : (v < 0.0 ? "a negative" : nullptr); }

std::string volume_text(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

/// One rank's copy of a cross-rank bridge, as sent to the owner of the other end.
struct BridgeCopy {
    GlobalId to, from;  // owned by the receiver, by the sender
    double share_first, share_second;
    std::int32_t rank;  // the sender
    std::uint8_t touching, wet, formed_dry, pad;
};

BridgeCopy copy_of(GlobalId to, GlobalId from, const ContactHistory& h, int sender)
{
    BridgeCopy c{};
    c.to = to;
    c.from = from;
    c.share_first = h.share_first;
    c.share_second = h.share_second;
    c.rank = sender;
    c.touching = h.touching;
    c.wet = h.wet;
    c.formed_dry = h.formed_dry;
    return c;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool identical(const BridgeCopy& a, const BridgeCopy& b)
{
    return same_bits(a.share_first, b.share_first) && same_bits(a.share_second, b.share_second) &&
           a.touching == b.touching && a.wet == b.wet && a.formed_dry == b.formed_dry;
}

std::string describe(const BridgeCopy& c)
{
    return "rank " + std::to_string(c.rank) + ": shares " + volume_text(c.share_first) + " + " + volume_text(c.share_second) +
           (c.wet ? ", wet" : ", dry") + (c.touching ? ", touching" : "") + (c.formed_dry ? ", formed dry" : "");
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
    Finding finding;
    for (std::size_t i = 0; i < store.num_owned(); ++i)
        if (const char* f = bad_field(store, i))
            finding.offer({store.gid[i], 0}, [&] {
                return at_step(step) + "particle " + std::to_string(store.gid[i]) + " has a non-finite " + f;
            });
    if (auto failure = finding.agree(comm)) return failure;
    const ParticleCensus now = take_census(store, comm);
    if (now.count != expected.count)
        return at_step(step) + std::to_string(now.count) + " particles, expected " + std::to_string(expected.count) +
               " (particles lost or duplicated)";
    if (!(now == expected))
        return at_step(step) + "particle id checksum changed (a particle was duplicated and another lost)";
    return std::nullopt;
}

std::optional<std::string> audit_bridges(const ParticleStore& store, const NeighborList& list,
                                         const PairHistories& history, const WallContactStore& walls,
                                         const Halo& halo, std::int64_t step, MPI_Comm comm)
{
    const int me = rank(comm);
    const std::string where = " (rank " + std::to_string(me) + ")";

    // 1. films and shares of owned particles: keys (id, 0) for a film, (id, max - 1 - wall) for a wall
    //    bridge, (lower id, higher id) for a particle-particle bridge
    Finding finding;
    for (std::size_t i = 0; i < store.num_owned(); ++i) {
        const GlobalId id = store.gid[i];
        if (const char* bad = bad_volume(store.film[i]))
            finding.offer({id, 0}, [&] {
                return at_step(step) + "particle " + std::to_string(id) + " has " + bad + " film volume (" +
                       volume_text(store.film[i]) + " m^3)" + where;
            });
    }
    for (std::size_t k = 0; k < walls.candidates().size(); ++k) {
        const ContactHistory& h = walls.histories()[k];
        const GlobalId id = store.gid[walls.candidates()[k].particle];
        const std::uint32_t w = walls.candidates()[k].wall;
        if (const char* bad = h.wet ? bad_volume(h.share_first) : nullptr)
            finding.offer({id, Finding::k_none - 1 - w}, [&] {
                return at_step(step) + "particle " + std::to_string(id) + " has " + bad + " share (" +
                       volume_text(h.share_first) + " m^3) of its bridge with wall " + std::to_string(w) + where;
            });
    }
    for (std::size_t p = 0; p < list.num_pairs(); ++p) {
        const ContactHistory& h = history[p];
        if (!h.wet) continue;
        const std::uint32_t ends[2] = {list.first[p], list.second[p]};
        const double shares[2] = {h.share_first, h.share_second};
        for (int k = 0; k < 2; ++k) {
            const char* bad = bad_volume(shares[k]);
            if (bad == nullptr || store.is_ghost(ends[k])) continue;
            finding.offer({store.gid[ends[0]], store.gid[ends[1]]}, [&] {
                return at_step(step) + "particle " + std::to_string(store.gid[ends[k]]) + " has " + bad + " share (" +
                       volume_text(shares[k]) + " m^3) of its bridge with particle " +
                       std::to_string(store.gid[ends[1 - k]]) + where;
            });
        }
    }
    if (auto failure = finding.agree(comm)) return failure;

    // 2. each copy of a cross-rank bridge to the owner of the other end, compared there
    std::vector<std::vector<BridgeCopy>> out(halo.ghost_source_ranks().size());
    for (std::size_t p = list.num_local_pairs(); p < list.num_pairs(); ++p) {
        if (!history[p].wet) continue;
        const std::uint32_t a = list.first[p], b = list.second[p];
        const std::uint32_t ghost = store.is_ghost(a) ? a : b, owned = ghost == a ? b : a;
        out[halo.ghost_source_index(ghost)].push_back(copy_of(store.gid[ghost], store.gid[owned], history[p], me));
    }
    const std::vector<BridgeCopy> in = halo.send_to_ghost_owners(out);
    std::unordered_map<GlobalId, std::uint32_t> owned_index;
    if (!in.empty())
        for (std::size_t i = 0; i < store.num_owned(); ++i) owned_index[store.gid[i]] = static_cast<std::uint32_t>(i);
    for (const BridgeCopy& theirs : in) {
        const Finding::Key key{std::min(theirs.to, theirs.from), std::max(theirs.to, theirs.from)};
        if (!finding.beats(key)) continue;
        const std::string pair = "bridge between particles " + std::to_string(key.first) + " and " +
                                 std::to_string(key.second);
        const auto it = owned_index.find(theirs.to);
        const Incidence* e = it == owned_index.end() ? nullptr : list.find_incidence(store, it->second, theirs.from);
        if (e == nullptr) {
            finding.offer(key, [&] {
                return at_step(step) + "the " + pair + " on rank " + std::to_string(theirs.rank) + " has no copy on rank " +
                       std::to_string(me);
            });
            continue;
        }
        const BridgeCopy mine = copy_of(theirs.to, theirs.from, history[e->pair], me);
        if (identical(mine, theirs)) continue;
        const BridgeCopy& low = mine.rank < theirs.rank ? mine : theirs;
        const BridgeCopy& high = mine.rank < theirs.rank ? theirs : mine;
        finding.offer(key, [&] {
            return at_step(step) + "the copies of the " + pair + " on ranks " + std::to_string(low.rank) + " and " +
                   std::to_string(high.rank) + " differ (" + describe(low) + "; " + describe(high) + ")";
        });
    }
    return finding.agree(comm);
}

}  // namespace wetdem::parallel
