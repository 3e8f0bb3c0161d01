#pragma once
// The bridged pairs of one step, stored column by column (core/column_store.hpp), so that the
// capillary force (physics/liquid_bridge.hpp) of all of them is computed in one loop the compiler
// vectorises:
//   force_on_first = -(f(R, V_b, S) / |d|) d,   S = |d| - r_i - r_j,   R = 2 r_i r_j / (r_i + r_j)
//   ruptures       = 1 when S exceeds the rupture distance of V_b (then the force is not applied)
// with d = x_i - x_j (m), V_b the bridge volume (m^3), forces in N. Each bridge on its own, so
// the bits are those of one bridge evaluated alone.
#include "core/column_store.hpp"
#include "physics/liquid_bridge.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace wetdem::physics {

struct BridgeColumn {
    enum : std::size_t { d = 0, radius_i = 3, radius_j, volume, force_on_first = 6, ruptures = 9, count };
};

/// The bridged pairs of a step; tag = the list pair.
class BridgeBatch : public ColumnStore<BridgeColumn::count> {
public:
    void add(std::uint32_t p, const Lane3<double>& d_ij, double r_i, double r_j, double volume) noexcept
    {
        const std::size_t k = push(p);
        put(BridgeColumn::d, k, d_ij);
        at(BridgeColumn::radius_i, k) = r_i;
        at(BridgeColumn::radius_j, k) = r_j;
        at(BridgeColumn::volume, k) = volume;
    }
};

/// Fills force_on_first and ruptures of every bridge of the batch (see the header).
inline void evaluate_bridges(BridgeBatch& b, const LiquidBridgeParams& liquid) noexcept
{
    using C = BridgeColumn;
    const std::size_t n = b.size();
    const ColumnView col = b.view();
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
        const Lane3<double> d = col.get(C::d, k);
        const double r_i = col(C::radius_i, k), r_j = col(C::radius_j, k), volume = col(C::volume, k);
        const double dist = std::sqrt(squared_norm(d)), separation = dist - (r_i + r_j);
        const double f = capillary_force(liquid, bridge_radius(r_i, r_j), volume, separation);
        col.put(C::force_on_first, k, -((f / dist) * d));
        col(C::ruptures, k) = select(bridge_ruptures(liquid, volume, separation), 1.0, 0.0);
    }
}

}  // namespace wetdem::physics
