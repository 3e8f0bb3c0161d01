#pragma once
// Named columns of the staged batches (physics/contact_batch.hpp, physics/bridge_batch.hpp).
// A batch lists its columns as types, ColumnList<column::d, column::dv, ...>; each column says
// whether it holds one number or a 3-vector, and its place in the store (core/column_store.hpp)
// follows from the list, so no offset is written by hand. Access is by name and typed:
//   view.get(column::d{}, k) -> Lane3<double>,   view.get(column::radius_i{}, k) -> double.
#include "core/column_store.hpp"
#include "core/lanes.hpp"

#include <cstddef>
#include <type_traits>

namespace wetdem::physics {

namespace column {

/// A column holding Value per item: double (one stored column) or Lane3<double> (three: x, y, z).
template <class Value>
struct Named {
    static_assert(std::is_same_v<Value, double> || std::is_same_v<Value, Lane3<double>>);
    using value_type = Value;
    static constexpr std::size_t width = std::is_same_v<Value, double> ? 1 : 3;
};

using Vector = Named<Lane3<double>>;
using Number = Named<double>;

// sphere pairs
struct d : Vector {};                  ///< x_i - x_j (minimum image), m
struct dv : Vector {};                 ///< v_i - v_j, m/s
struct omega_i : Vector {};            ///< angular velocity of i, rad/s
struct omega_j : Vector {};            ///< angular velocity of j, rad/s
struct radius_i : Number {};           ///< m
struct radius_j : Number {};           ///< m
struct mass_i : Number {};             ///< kg
struct mass_j : Number {};             ///< kg
// contacts given by their PairState (physics/contact_law.hpp)
struct normal : Vector {};             ///< unit, from j (or the wall) to i
struct v_contact : Vector {};          ///< m/s
struct omega_rel : Vector {};          ///< rad/s
struct overlap : Number {};            ///< m
struct r_eff : Number {};              ///< m
struct m_eff : Number {};              ///< kg
struct branch_i : Number {};           ///< m
struct branch_j : Number {};           ///< m
// contact-law springs and results
struct tangential_spring : Vector {};  ///< xi_t, m
struct rolling_spring : Vector {};     ///< xi_r, rad
struct force_on_i : Vector {};         ///< N
struct torque_on_i : Vector {};        ///< N m
struct torque_on_j : Vector {};        ///< N m
// liquid bridges
struct bridge_volume : Number {};      ///< V_b, m^3
struct force_on_first : Vector {};     ///< capillary force on the lower-gid particle, N
struct ruptures : Number {};           ///< 1 when the bridge ruptures this step, else 0

}  // namespace column

/// The columns of a batch, in storage order. \pre no column twice
template <class... Columns>
struct ColumnList {
    static constexpr std::size_t width = (Columns::width + ...);  ///< stored columns

    template <class C>
    static constexpr bool contains = (std::is_same_v<C, Columns> || ...);

    /// First stored column of C: the widths of the columns before it.
    template <class C>
    static constexpr std::size_t offset() noexcept
    {
        static_assert(contains<C>, "the batch has no such column");
        constexpr bool is_c[] = {std::is_same_v<C, Columns>...};
        constexpr std::size_t widths[] = {Columns::width...};
        std::size_t at = 0;
        for (std::size_t i = 0; !is_c[i]; ++i) at += widths[i];
        return at;
    }
};

/// Named access to the columns of List inside a vectorised loop (raw pointer and stride).
template <class List>
struct StagedView {
    ColumnView raw;

    template <class C>
    [[nodiscard]] typename C::value_type get(C, std::size_t k) const noexcept
    {
        constexpr std::size_t c = List::template offset<C>();
        if constexpr (C::width == 1) return raw(c, k);
        else return raw.get(c, k);
    }
    template <class C>
    void put(C, std::size_t k, const typename C::value_type& value) const noexcept
    {
        constexpr std::size_t c = List::template offset<C>();
        if constexpr (C::width == 1) raw(c, k) = value;
        else raw.put(c, k, value);
    }
};

/// A column store laid out by List, read and written by column name; tag as ColumnStore's.
template <class List>
class StagedBatch : private ColumnStore<List::width> {
    using Store = ColumnStore<List::width>;

public:
    using Columns = List;
    using Store::clear;
    using Store::push;
    using Store::size;
    using Store::tag;

    [[nodiscard]] StagedView<List> view() noexcept { return {Store::view()}; }
    template <class C>
    [[nodiscard]] typename C::value_type get(C, std::size_t k) const noexcept
    {
        constexpr std::size_t c = List::template offset<C>();
        if constexpr (C::width == 1) return Store::at(c, k);
        else return Store::get(c, k);
    }
    template <class C>
    void put(C c, std::size_t k, const typename C::value_type& value) noexcept
    {
        view().put(c, k, value);
    }
};

}  // namespace wetdem::physics
