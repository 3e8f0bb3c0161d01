#include "core/particle_store.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace wetdem {

namespace {

/// The value of a new slot: zero vectors and numbers, default (empty) histories.
template <class T>
T zero_value()
{
    if constexpr (std::is_same_v<T, Vec3>) return Vec3::Zero();
    else return T{};
}

}  // namespace

void ParticleStore::resize_all(std::size_t n)
{
    for_each_field(0, [n](const FieldInfo&, auto& vec) {
        using T = typename std::decay_t<decltype(vec)>::value_type;
        vec.resize(n, zero_value<T>());
    });
}

std::size_t ParticleStore::add_owned(GlobalId id, const Vec3& pos, const Vec3& vel, const Vec3& w,
                                     double r, double m, double I, double film_volume, std::uint8_t species_index)
{
    if (num_ghost() != 0) throw std::logic_error("ParticleStore::add_owned: ghosts present");
    const std::size_t i = size();
    resize_all(i + 1);
    gid[i] = id;
    x[i] = pos;
    v[i] = vel;
    omega[i] = w;
    radius[i] = r;
    mass[i] = m;
    inertia[i] = I;
    film[i] = film_volume;
    species[i] = species_index;
    num_owned_ = i + 1;
    return i;
}

void ParticleStore::resize_owned(std::size_t n)
{
    if (num_ghost() != 0) throw std::logic_error("ParticleStore::resize_owned: ghosts present");
    resize_all(n);
    num_owned_ = n;
}

void ParticleStore::clear_ghosts() { resize_all(num_owned_); }

void ParticleStore::resize_ghosts(std::size_t n)
{
    if (num_ghost() != 0) throw std::logic_error("ParticleStore::resize_ghosts: ghosts present");
    resize_all(num_owned_ + n);
}

void ParticleStore::compact_owned(const std::vector<char>& keep)
{
    if (num_ghost() != 0 || keep.size() != num_owned_)
        throw std::logic_error("ParticleStore::compact_owned: bad mask or ghosts present");
    std::size_t k = 0;
    for (std::size_t i = 0; i < num_owned_; ++i) {
        if (!keep[i]) continue;
        if (k != i) for_each_field(0, [i, k](const FieldInfo&, auto& vec) { vec[k] = vec[i]; });
        ++k;
    }
    num_owned_ = k;
    resize_all(k);
}

void ParticleStore::permute_owned(const std::vector<std::size_t>& order)
{
    if (num_ghost() != 0 || order.size() != num_owned_)
        throw std::logic_error("ParticleStore::permute_owned: bad order or ghosts present");
    // In place, cycle by cycle (no copy of a field: at a rebuild the copies' fresh pages cost
    // more than the moves). A cycle s -> order[s] -> order[order[s]] -> ... is listed once, as
    // its slots, then an end mark; each field then moves along every cycle with one temporary.
    constexpr std::uint32_t end_mark = ~std::uint32_t{0};
    const std::size_t n = order.size();
    std::vector<std::uint32_t> cycles;
    std::vector<char> seen(n, 0);
    for (std::size_t start = 0; start < n; ++start) {
        if (seen[start] != 0 || order[start] == start) continue;
        std::size_t k = start;
        do {
            if (order[k] >= n || seen[k] != 0) throw std::logic_error("ParticleStore::permute_owned: order is not a permutation");
            seen[k] = 1;
            cycles.push_back(static_cast<std::uint32_t>(k));
            k = order[k];
        } while (k != start);
        cycles.push_back(end_mark);
    }
    for_each_field(0, [&cycles](const FieldInfo&, auto& vec) {
        for (std::size_t c = 0; c < cycles.size(); ++c) {  // one cycle: new vec[slot] = old vec[next slot]
            const auto first = vec[cycles[c]];
            for (; cycles[c + 1] != end_mark; ++c) vec[cycles[c]] = vec[cycles[c + 1]];
            vec[cycles[c]] = first;
            ++c;  // past the end mark
        }
    });
}

void ParticleStore::pack(std::size_t i, std::uint32_t policy, std::vector<std::byte>& buf) const
{
    for_each_field(policy, [i, &buf](const FieldInfo&, const auto& vec) {
        const std::size_t at = buf.size();
        buf.resize(at + sizeof(vec[i]));
        std::memcpy(buf.data() + at, static_cast<const void*>(&vec[i]), sizeof(vec[i]));
    });
}

std::size_t ParticleStore::unpack(std::size_t i, std::uint32_t policy, const std::byte* buf, std::size_t offset)
{
    for_each_field(policy, [i, buf, &offset](const FieldInfo&, auto& vec) {
        std::memcpy(static_cast<void*>(&vec[i]), buf + offset, sizeof(vec[i]));
        offset += sizeof(vec[i]);
    });
    return offset;
}

void ParticleStore::pack_columns(const std::vector<std::uint32_t>& indices, std::uint32_t policy,
                                 std::vector<std::byte>& buf) const
{
    buf.resize(indices.size() * bytes_per_particle(policy));
    std::byte* out = buf.data();
    for_each_field(policy, [&indices, &out](const FieldInfo&, const auto& vec) {
        constexpr std::size_t bytes = sizeof(vec[0]);
        for (const std::uint32_t i : indices) {
            std::memcpy(out, static_cast<const void*>(&vec[i]), bytes);
            out += bytes;
        }
    });
}

std::size_t ParticleStore::unpack_columns(std::size_t first, std::size_t n, std::uint32_t policy, const std::byte* buf)
{
    std::size_t offset = 0;
    for_each_field(policy, [first, n, buf, &offset](const FieldInfo&, auto& vec) {
        std::memcpy(static_cast<void*>(&vec[first]), buf + offset, n * sizeof(vec[0]));
        offset += n * sizeof(vec[0]);
    });
    return offset;
}

std::size_t ParticleStore::unpack_new_owned(std::uint32_t policy, const std::byte* buf, std::size_t offset)
{
    if (num_ghost() != 0) throw std::logic_error("ParticleStore::unpack_new_owned: ghosts present");
    const std::size_t i = size();
    resize_all(i + 1);
    num_owned_ = i + 1;
    return unpack(i, policy, buf, offset);
}

}  // namespace wetdem
