#pragma once
// State carried by one contact from step to step. The core stores and moves these as bytes; the
// meaning of each member is defined by the contact laws and the liquid model in physics/.
//
// A liquid bridge holds two shares of liquid, one per particle (DESIGN.md §3): only the rank
// owning a particle writes that particle's share; the bridge volume is share_first +
// share_second (first = the lower global id), added in that order everywhere.
#include "core/vec3.hpp"

#include <type_traits>

namespace wetdem {

struct ContactHistory {
    Vec3 tangential_spring = Vec3::Zero();  ///< accumulated tangential displacement xi_t, m
    Vec3 rolling_spring = Vec3::Zero();     ///< accumulated relative rolling angle xi_r, rad
    double share_first = 0.0;               ///< bridge liquid of the lower-gid particle (wall: the particle's), m^3
    double share_second = 0.0;              ///< bridge liquid of the higher-gid particle (wall: 0), m^3
    // The state of the pair: three flags (checkpoint bits 0, 1, 2), each with one meaning.
    bool touching = false;                  ///< overlapping at the end of the last step (the springs may be non-zero)
    bool wet = false;                       ///< a liquid bridge exists
    bool formed_dry = false;                ///< the contact began without liquid: it stays dry until it opens

    [[nodiscard]] double bridge_volume() const noexcept { return share_first + share_second; }
    /// Touching, bridged or formed dry (the last only while touching): the pair has a state that
    /// is kept across rebuilds, migrated, checkpointed and read by the pair loop. A pair that is
    /// not engaged has the clear history of a pair that has never touched.
    [[nodiscard]] bool engaged() const noexcept { return touching || wet || formed_dry; }
};
// Moved between ranks as raw bytes: Eigen vectors are three packed doubles.
static_assert(sizeof(Vec3) == 3 * sizeof(double) && std::is_standard_layout_v<ContactHistory>);

/// History of the contact between a particle and one wall (walls are numbered in case order;
/// core/wall_contact_store.hpp keeps them).
using WallHistory = ContactHistory;

}  // namespace wetdem
