#pragma once
// The bridged pairs of one step, stored column by column (physics/staged_columns.hpp), so that the
// capillary force (physics/liquid_bridge.hpp) of all of them is computed in one loop the compiler
// vectorises:
//   force_on_first = -(f(R, V_b, S) / |d|) d,   S = |d| - r_i - r_j,   R = 2 r_i r_j / (r_i + r_j)
//   ruptures       = 1 when S exceeds the rupture distance of V_b (then the force is not applied)
// with d = x_i - x_j (m), V_b the bridge volume (m^3), forces in N. With a viscosity > 0 the
// viscous force joins the capillary one, force_on_first = -((f + F_v(R*, V_b, S, v_n)) / |d|) d,
// v_n = (v_i - v_j) . d / |d| (physics/viscous_bridge.hpp); with none the loop is the capillary
// one alone (the bits of a run without the viscous force). Each bridge on its own, so the bits
// are those of one bridge evaluated alone.
#include "physics/liquid_bridge.hpp"
#include "physics/species_pairs.hpp"
#include "physics/staged_columns.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace wetdem::physics {

using BridgeColumns = ColumnList<column::d, column::dv, column::radius_i, column::radius_j, column::bridge_volume,
                                 column::force_on_first, column::ruptures>;

/// The bridged pairs of a step; tag = the list pair.
class BridgeBatch : public StagedBatch<BridgeColumns> {
public:
    /// dv_ij = v_i - v_j is read only with a viscous force (pass zeros without one).
    void add(std::uint32_t p, const Lane3<double>& d_ij, const Lane3<double>& dv_ij, double r_i, double r_j,
             double volume) noexcept
    {
        const std::size_t k = push(p);
        const StagedView<BridgeColumns> col = view();
        col.put(column::d{}, k, d_ij);
        col.put(column::dv{}, k, dv_ij);
        col.put(column::radius_i{}, k, r_i);
        col.put(column::radius_j{}, k, r_j);
        col.put(column::bridge_volume{}, k, volume);
    }
};

/// The loop of evaluate_bridges_with, with or without the viscous force; params_of(k): bridge
/// k's parameters (physics/species_pairs.hpp; the species pair's contact angle).
template <bool Viscous, class ParamsOf>
void evaluate_bridges_loop(BridgeBatch& b, ParamsOf params_of) noexcept
{
    const std::size_t n = b.size();
    const StagedView<BridgeColumns> col = b.view();
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
        const LiquidBridgeParams& liquid = params_of(k);
        const Lane3<double> d = col.get(column::d{}, k);
        const double r_i = col.get(column::radius_i{}, k), r_j = col.get(column::radius_j{}, k);
        const double volume = col.get(column::bridge_volume{}, k);
        const double dist = std::sqrt(squared_norm(d)), separation = dist - (r_i + r_j);
        const double f = capillary_force(liquid, bridge_radius(r_i, r_j), volume, separation);
        if constexpr (Viscous) {
            const double v_n = dot(col.get(column::dv{}, k), d) / dist;
            const double f_v = viscous_bridge_force(liquid.viscous, viscous_radius(r_i, r_j), volume, separation, v_n);
            col.put(column::force_on_first{}, k, -(((f + f_v) / dist) * d));
        } else {
            col.put(column::force_on_first{}, k, -((f / dist) * d));
        }
        col.put(column::ruptures{}, k, select(bridge_ruptures(liquid, volume, separation), 1.0, 0.0));
    }
}

/// Whether the bridges of `liquid` exert a viscous force (then their dv is read).
[[nodiscard]] inline bool has_viscous_force(const LiquidBridgeParams& liquid) noexcept
{
    return liquid.viscous.viscosity > 0.0;
}

/// The bridges' parameters per species pair (physics/species_pairs.hpp), with whether they exert
/// a viscous force: one liquid, so the same for every pair, decided once when the table is built
/// (bridge_params_table) rather than per block of bridges.
struct BridgeParamsTable : SpeciesPairTable<LiquidBridgeParams> {
    bool viscous = false;  ///< has_viscous_force of every entry
};

/// `table` with its viscous flag. \pre !table.values.empty()
[[nodiscard]] inline BridgeParamsTable bridge_params_table(SpeciesPairTable<LiquidBridgeParams> table)
{
    const bool viscous = has_viscous_force(table.first());
    return {std::move(table), viscous};
}

/// Fills force_on_first and ruptures of every bridge of the batch (see the header); params_of(k)
/// as evaluate_bridges_loop's; `viscous`: whether they exert a viscous force (one liquid, so the
/// same for every species pair).
template <class ParamsOf>
void evaluate_bridges_with(BridgeBatch& b, ParamsOf params_of, bool viscous) noexcept
{
    if (viscous)
        evaluate_bridges_loop<true>(b, params_of);
    else
        evaluate_bridges_loop<false>(b, params_of);
}

/// The same with one set of parameters for every bridge.
inline void evaluate_bridges(BridgeBatch& b, const LiquidBridgeParams& liquid) noexcept
{
    evaluate_bridges_with(b, SameParams<LiquidBridgeParams>{liquid}, has_viscous_force(liquid));
}

}  // namespace wetdem::physics
