#pragma once
// Structure-of-arrays particle storage: owned particles first, [0, num_owned()), then ghosts,
// [num_owned(), size()). Each field is declared once in for_each_field() together with the
// communication sets it belongs to, so the byte packers used by parallel/ never list fields.
#include "core/contact_history.hpp"
#include "core/vec3.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace wetdem {

/// One bit per per-particle field; a FieldSet selects the fields a message carries.
enum Field : std::uint32_t {
    f_gid = 1u << 0,
    f_position = 1u << 1,
    f_velocity = 1u << 2,
    f_angular_velocity = 1u << 3,
    f_radius = 1u << 4,
    f_mass = 1u << 5,
    f_inertia = 1u << 6,
    f_film = 1u << 7,
    f_wall_history = 1u << 8,
};
using FieldSet = std::uint32_t;

/// What a ghost needs when it is created, what it needs every step, what a migrating particle carries.
constexpr FieldSet k_ghost_create_fields =
    f_gid | f_position | f_velocity | f_angular_velocity | f_radius | f_mass | f_inertia | f_film;
constexpr FieldSet k_ghost_update_fields = f_position | f_velocity | f_angular_velocity | f_film;
constexpr FieldSet k_migrate_fields = k_ghost_create_fields | f_wall_history;

using WallHistorySet = std::array<WallHistory, k_max_walls>;

class ParticleStore {
public:
    // ---- fields (index i: owned for i < num_owned(), ghost otherwise) ----
    std::vector<GlobalId> gid;
    std::vector<Vec3> x;        ///< position, m
    std::vector<Vec3> v;        ///< velocity, m/s
    std::vector<Vec3> omega;    ///< angular velocity, rad/s
    std::vector<double> radius; ///< m
    std::vector<double> mass;   ///< kg
    std::vector<double> inertia;///< moment of inertia, kg m^2
    std::vector<double> film;   ///< liquid film volume, m^3
    std::vector<WallHistorySet> wall_history;  ///< one history per wall, in wall order
    // not communicated: recomputed every step on owned particles
    std::vector<Vec3> force;    ///< N
    std::vector<Vec3> torque;   ///< N m

    /// Calls fn(bit, vector&) for every communicated field selected by `set`, in a fixed order.
    template <class Fn>
    void for_each_field(FieldSet set, Fn&& fn)
    {
        if (set & f_gid) fn(gid);
        if (set & f_position) fn(x);
        if (set & f_velocity) fn(v);
        if (set & f_angular_velocity) fn(omega);
        if (set & f_radius) fn(radius);
        if (set & f_mass) fn(mass);
        if (set & f_inertia) fn(inertia);
        if (set & f_film) fn(film);
        if (set & f_wall_history) fn(wall_history);
    }

    [[nodiscard]] std::size_t size() const noexcept { return gid.size(); }
    [[nodiscard]] std::size_t num_owned() const noexcept { return num_owned_; }
    [[nodiscard]] std::size_t num_ghost() const noexcept { return gid.size() - num_owned_; }
    [[nodiscard]] bool is_ghost(std::size_t i) const noexcept { return i >= num_owned_; }

    /// Appends an owned particle. \pre there are no ghosts.
    std::size_t add_owned(GlobalId id, const Vec3& pos, const Vec3& vel, const Vec3& w, double r,
                          double m, double I, double film_volume = 0.0);

    /// Removes every ghost. \post size() == num_owned()
    void clear_ghosts();

    /// Resizes to num_owned() + n ghosts (ghost slots then filled by unpack). \pre none yet
    void resize_ghosts(std::size_t n);

    /// Keeps owned particle i iff keep[i]; order of the kept is preserved. \pre no ghosts
    void compact_owned(const std::vector<char>& keep);

    /// Reorders owned particles: new slot k holds old particle order[k]. \pre no ghosts
    void permute_owned(const std::vector<std::size_t>& order);

    /// Bytes one particle occupies for a field set.
    [[nodiscard]] std::size_t bytes_per_particle(FieldSet set);

    /// Appends particle i's fields to buf (in for_each_field order).
    void pack(std::size_t i, FieldSet set, std::vector<std::byte>& buf);

    /// Reads one particle's fields from buf at offset into slot i; returns the new offset.
    std::size_t unpack(std::size_t i, FieldSet set, const std::byte* buf, std::size_t offset);

    /// Appends a new owned particle from packed k_migrate_fields bytes. \pre no ghosts
    std::size_t unpack_new_owned(const std::byte* buf, std::size_t offset);

private:
    void resize_all(std::size_t n);
    std::size_t num_owned_ = 0;
};

}  // namespace wetdem
