#pragma once
// The per-particle fields, each declared once, on one line of WETDEM_PARTICLE_FIELDS below:
//   type      element type of the column in ParticleStore (std::vector<type> member)
//   member    name of that member
//   name      name of its datasets (checkpoints and snapshots: /particles/<name>) and in messages
//   unit      SI unit of its values ("" for ids)
//   policies  where it travels or is saved (FieldPolicy bits):
//               on_ghost_create  sent when a ghost copy is made (parallel/halo)
//               on_ghost_update  sent to the ghost copies every step without a rebuild (parallel/halo)
//               on_migrate       carried by a particle that changes owner rank (parallel/migration)
//               in_checkpoint    written to and read from checkpoints (io/checkpoint)
//               in_snapshot      written to snapshots and listed in snapshots.xmf (io/snapshot, io/xdmf)
//   csv       its columns in final.csv, comma-separated ("" for none; io/final_csv)
//   check     what a value read from a file must be (FieldCheck; io/checkpoint's value checks)
// Everything that makes, moves or saves particles reads this list, so adding a field to the
// store, the halo, migration, checkpoints, snapshots and final.csv is one line here.
#include "core/vec3.hpp"

#include <cstddef>
#include <cstdint>

namespace wetdem {

/// Largest number of particle species ([[species]] tables); the `species` field holds 0 .. k_max_species - 1.
inline constexpr std::size_t k_max_species = 64;

/// Where a field travels or is saved.
enum FieldPolicy : std::uint32_t {
    on_ghost_create = 1u << 0,
    on_ghost_update = 1u << 1,
    on_migrate = 1u << 2,
    in_checkpoint = 1u << 3,
    in_snapshot = 1u << 4,
    /// written to checkpoints, snapshots and final.csv only by a run with [[species]] tables
    /// (io/species_spec.hpp); a file without it reads as 0 (species 0). A run of one species
    /// writes the files it wrote before species existed, byte for byte.
    with_species_only = 1u << 5,
};

/// What a value read from a file must be (besides finite, which every value must be).
enum class FieldCheck { finite, positive, non_negative, species_index };

// clang-format off
#define WETDEM_PARTICLE_FIELDS(X) \
    /* type             member         name                 unit       policies                                                                       csv          check           */ \
    X(GlobalId,        gid,           "id",                "",        on_ghost_create | on_migrate | in_checkpoint | in_snapshot,                    "id",        finite)             \
    X(Vec3,            x,             "position",          "m",       on_ghost_create | on_ghost_update | on_migrate | in_checkpoint | in_snapshot,  "x,y,z",     finite)             \
    X(Vec3,            v,             "velocity",          "m/s",     on_ghost_create | on_ghost_update | on_migrate | in_checkpoint | in_snapshot,  "vx,vy,vz",  finite)             \
    X(Vec3,            omega,         "angular_velocity",  "rad/s",   on_ghost_create | on_ghost_update | on_migrate | in_checkpoint | in_snapshot,  "wx,wy,wz",  finite)             \
    X(double,          radius,        "radius",            "m",       on_ghost_create | on_migrate | in_checkpoint | in_snapshot,                    "radius",    positive)           \
    X(double,          mass,          "mass",              "kg",      on_ghost_create | on_migrate | in_checkpoint,                                  "",          positive)           \
    X(double,          inertia,       "inertia",           "kg m^2",  on_ghost_create | on_migrate | in_checkpoint,                                  "",          positive)           \
    X(std::uint8_t,    species,       "species",           "",        on_ghost_create | on_migrate | in_checkpoint | in_snapshot | with_species_only, "species", species_index) \
    X(double,          film,          "film",              "m^3",     on_ghost_create | on_ghost_update | on_migrate | in_checkpoint | in_snapshot,  "film",      non_negative)       \
    X(Vec3,            force,         "force",             "N",       in_checkpoint | in_snapshot,                                                   "",          finite)             \
    X(Vec3,            torque,        "torque",            "N m",     in_checkpoint,                                                                 "",          finite)             \
    X(Vec3,            x_at_build,    "x_at_build",        "m",       in_checkpoint,                                                                 "",          finite)
// clang-format on
// The particles' histories with the walls are not fields: they live beside the wall candidates
// (core/wall_contact_store.hpp), migrate as records and are checkpointed from there.
// species is the index of the particle's [[species]] table (0 for a case without them); the pair
// and wall parameters are looked up by it (physics/species_pairs.hpp).
// force and torque are recomputed every step on owned particles; a checkpoint keeps them because
// the first half-kick after a restart uses the forces of the last step. x_at_build is the position
// at the last neighbour-list build (set by the rebuild); a restart rebuilds at the same steps.

/// Bytes of one particle in the fields whose policies include all bits of `policy` (0: every field).
constexpr std::size_t field_bytes(std::uint32_t policy) noexcept
{
    std::size_t bytes = 0;
#define WETDEM_ADD_FIELD_BYTES(type, member, name, unit, policies, csv, check) \
    if ((static_cast<std::uint32_t>(policies) & policy) == policy) bytes += sizeof(type);
    WETDEM_PARTICLE_FIELDS(WETDEM_ADD_FIELD_BYTES)
#undef WETDEM_ADD_FIELD_BYTES
    return bytes;
}

/// The description of one field, as a value (for loops that need its name, unit or policies).
struct FieldInfo {
    const char* name;
    const char* unit;
    std::uint32_t policies;
    const char* csv;
    FieldCheck check;
};

}  // namespace wetdem
