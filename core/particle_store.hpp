#pragma once
// Structure-of-arrays particle storage: owned particles first, [0, num_owned()), then ghosts,
// [num_owned(), size()). The fields are those of core/particle_fields.hpp, declared there once
// with the policies they take part in, so the byte packers used by parallel/ and the checkpoint
// never list fields.
#include "core/particle_fields.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace wetdem {

class ParticleStore {
public:
    // ---- fields (index i: owned for i < num_owned(), ghost otherwise) ----
#define WETDEM_DECLARE_FIELD(type, member, name, unit, policies, csv, check) std::vector<type> member;
    WETDEM_PARTICLE_FIELDS(WETDEM_DECLARE_FIELD)
#undef WETDEM_DECLARE_FIELD

    /// Calls fn(const FieldInfo&, vector&) for every field whose policies include all bits of
    /// `policy` (0: every field), in the order of WETDEM_PARTICLE_FIELDS.
    template <class Fn>
    void for_each_field(std::uint32_t policy, Fn&& fn)
    {
#define WETDEM_VISIT_FIELD(type, member, name, unit, policies, csv, check)                      \
    if ((static_cast<std::uint32_t>(policies) & policy) == policy)                            \
        fn(FieldInfo{name, unit, static_cast<std::uint32_t>(policies), csv, FieldCheck::check}, member);
        WETDEM_PARTICLE_FIELDS(WETDEM_VISIT_FIELD)
    }
    template <class Fn>
    void for_each_field(std::uint32_t policy, Fn&& fn) const
    {
        WETDEM_PARTICLE_FIELDS(WETDEM_VISIT_FIELD)
#undef WETDEM_VISIT_FIELD
    }

    [[nodiscard]] std::size_t size() const noexcept { return gid.size(); }
    [[nodiscard]] std::size_t num_owned() const noexcept { return num_owned_; }
    [[nodiscard]] std::size_t num_ghost() const noexcept { return gid.size() - num_owned_; }
    [[nodiscard]] bool is_ghost(std::size_t i) const noexcept { return i >= num_owned_; }

    /// Appends an owned particle (every other field zero). \pre there are no ghosts.
    std::size_t add_owned(GlobalId id, const Vec3& pos, const Vec3& vel, const Vec3& w, double r,
                          double m, double I, double film_volume = 0.0, std::uint8_t species_index = 0);

    /// Makes room for n particles in every column (add_owned then grows none of them: without
    /// it, adding particles one by one leaves each column up to twice as long as it needs).
    void reserve(std::size_t n)
    {
        for_each_field(0, [n](const FieldInfo&, auto& column) { column.reserve(n); });
    }

    /// Makes n owned particles of zero fields (to be filled field by field, e.g. by a reader).
    /// \pre there are no ghosts
    void resize_owned(std::size_t n);

    /// Removes every ghost. \post size() == num_owned()
    void clear_ghosts();

    /// Resizes to num_owned() + n ghosts (ghost slots then filled by unpack). \pre none yet
    void resize_ghosts(std::size_t n);

    /// Keeps owned particle i iff keep[i]; order of the kept is preserved. \pre no ghosts
    void compact_owned(const std::vector<char>& keep);

    /// Reorders owned particles: new slot k holds old particle order[k]. \pre no ghosts
    void permute_owned(const std::vector<std::size_t>& order);

    /// Bytes one particle occupies in the fields of a policy.
    [[nodiscard]] static constexpr std::size_t bytes_per_particle(std::uint32_t policy) noexcept { return field_bytes(policy); }

    /// Appends particle i's fields of a policy to buf (in for_each_field order).
    void pack(std::size_t i, std::uint32_t policy, std::vector<std::byte>& buf) const;

    /// Reads one particle's fields of a policy from buf at offset into slot i; returns the new offset.
    std::size_t unpack(std::size_t i, std::uint32_t policy, const std::byte* buf, std::size_t offset);

    /// Writes the fields of a policy of particles indices[0], indices[1], ... into buf (resized to
    /// fit), field by field: the first field of every particle, then the second, ...
    void pack_columns(const std::vector<std::uint32_t>& indices, std::uint32_t policy, std::vector<std::byte>& buf) const;

    /// Reads n particles' fields of a policy, as pack_columns wrote them, into slots first ..
    /// first + n - 1 (one copy per field); returns the bytes read.
    std::size_t unpack_columns(std::size_t first, std::size_t n, std::uint32_t policy, const std::byte* buf);

    /// Appends a new owned particle from its packed fields of `policy` (the others zero). \pre no ghosts
    std::size_t unpack_new_owned(std::uint32_t policy, const std::byte* buf, std::size_t offset);

private:
    void resize_all(std::size_t n);
    std::size_t num_owned_ = 0;
};

}  // namespace wetdem
