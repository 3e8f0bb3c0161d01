#pragma once
// State carried by one contact from step to step. The core stores and moves these as bytes; the
// meaning of each member is defined by the contact laws in physics/ and the liquid model.
#include "core/vec3.hpp"

#include <type_traits>

namespace wetdem {

struct ContactHistory {
    Vec3 tangential_spring = Vec3::Zero();  ///< accumulated tangential displacement xi_t, m
    Vec3 rolling_spring = Vec3::Zero();     ///< accumulated relative rolling angle xi_r, rad
    bool touching = false;                  ///< overlapping at the end of the last step
};
// Moved between ranks as raw bytes: Eigen vectors are three packed doubles.
static_assert(sizeof(Vec3) == 3 * sizeof(double) && std::is_standard_layout_v<ContactHistory>);

/// History of the contact between a particle and one wall (walls are numbered in case order).
using WallHistory = ContactHistory;
constexpr int k_max_walls = 6;

}  // namespace wetdem
