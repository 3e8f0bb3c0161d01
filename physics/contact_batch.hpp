#pragma once
// The touching particle pairs of one step, stored column by column (structure of arrays), so
// that the contact law runs over all of them in one loop the compiler vectorises: the law's
// evaluate_lane (plain numbers, branch-free, physics/hertz_mindlin.hpp) is the loop body.
//
//   stage:    the pair loop writes each touching pair's d = x_i - x_j and tag, then v_i - v_j,
//             omega_i, omega_j, radii, masses and its two springs (stage)
//   evaluate: evaluate_contacts<Law> writes force_on_i, torque_on_i, torque_on_j and the
//             updated springs into their columns, every contact on its own (no sums across
//             contacts), so the bits are those of one contact evaluated alone
//   unstage:  the pair loop copies results and springs back to the pair's slots
//
#include "core/column_store.hpp"
#include "core/lanes.hpp"
#include "physics/contact_law.hpp"
#include "physics/rolling_resistance.hpp"

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace wetdem::physics {

/// Columns of a touching pair: first columns of each 3-vector (x; y and z follow), then scalars.
struct ContactColumn {
    enum : std::size_t {
        d = 0, dv = 3, omega_i = 6, omega_j = 9, tangential_spring = 12, rolling_spring = 15,
        force_on_i = 18, torque_on_i = 21, torque_on_j = 24,
        radius_i = 27, radius_j, mass_i, mass_j, count
    };
    static constexpr bool two_bodies = true;  ///< torque_on_j is a column
};

/// The touching pairs of a step; tag = the list pair.
class ContactBatch : public ColumnStore<ContactColumn::count> {
public:
    using C = ContactColumn;
    /// Sets every column of contact k but d (the pair loop stages d and the tag first).
    void stage(std::size_t k, const Lane3<double>& dv_ij, const Lane3<double>& w_i, const Lane3<double>& w_j,
               double r_i, double r_j, double m_i, double m_j, const Lane3<double>& xi_t,
               const Lane3<double>& xi_r) noexcept
    {
        put(C::dv, k, dv_ij);
        put(C::omega_i, k, w_i);
        put(C::omega_j, k, w_j);
        put(C::tangential_spring, k, xi_t);
        put(C::rolling_spring, k, xi_r);
        at(C::radius_i, k) = r_i;
        at(C::radius_j, k) = r_j;
        at(C::mass_i, k) = m_i;
        at(C::mass_j, k) = m_j;
    }
};

/// True for laws with a static template <RollingModel> evaluate_lane(LanePairState, Params, dt,
/// xi_t, xi_r).
template <class Law, class = void>
struct has_lane_evaluation : std::false_type {};
template <class Law>
struct has_lane_evaluation<Law, std::void_t<decltype(&Law::template evaluate_lane<RollingModel::epsd2>)>>
    : std::true_type {};

/// The loop of evaluate_lane_law for one rolling law.
template <class Law, class Columns, RollingModel Rolling, class Store, class StateOf>
void evaluate_lane_loop(Store& b, const typename Law::Params& params, double dt, StateOf state) noexcept
{
    using C = Columns;
    const std::size_t n = b.size();
    const ColumnView col = b.view();
    // Every column is read and written at index k only: no dependence between iterations.
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
        const LanePairState s = state(col, k);
        Lane3<double> xi_t = col.get(C::tangential_spring, k), xi_r = col.get(C::rolling_spring, k);
        const LaneContactForce f = Law::template evaluate_lane<Rolling>(s, params, dt, xi_t, xi_r);
        col.put(C::tangential_spring, k, xi_t);
        col.put(C::rolling_spring, k, xi_r);
        col.put(C::force_on_i, k, f.force_on_i);
        col.put(C::torque_on_i, k, f.torque_on_i);
        if constexpr (C::two_bodies) col.put(C::torque_on_j, k, f.torque_on_j);
    }
}

/// The law over every item of a column store whose Columns name tangential_spring,
/// rolling_spring, force_on_i and torque_on_i (and torque_on_j when Columns::two_bodies):
/// state(col, k) gives item k's LanePairState. One loop, vectorised; the rolling law of the
/// parameters is chosen once, outside it.
template <class Law, class Columns, class Store, class StateOf>
void evaluate_lane_law(Store& b, const typename Law::Params& params, double dt, StateOf state) noexcept
{
    static_assert(has_lane_evaluation<Law>::value, "the vectorised loops need Law::evaluate_lane");
    with_rolling_model(params.rolling_model, [&](auto rolling) {
        evaluate_lane_loop<Law, Columns, decltype(rolling)::value>(b, params, dt, state);
    });
}

/// The evaluate pass over every contact of the batch (see the header).
template <class Law>
void evaluate_contacts(ContactBatch& b, const typename Law::Params& params, double dt) noexcept
{
    using C = ContactColumn;
    evaluate_lane_law<Law, C>(b, params, dt, [](const ColumnView& col, std::size_t k) {
        return sphere_pair_state(col.get(C::d, k), col.get(C::dv, k), col.get(C::omega_i, k), col.get(C::omega_j, k),
                                 col(C::radius_i, k), col(C::radius_j, k), col(C::mass_i, k), col(C::mass_j, k));
    });
}

/// Columns of a contact given by its PairState (walls: j is the wall).
struct StateColumn {
    enum : std::size_t {
        normal = 0, v_contact = 3, omega_rel = 6, tangential_spring = 9, rolling_spring = 12,
        force_on_i = 15, torque_on_i = 18,
        overlap = 21, r_eff, m_eff, branch_i, branch_j, count
    };
    static constexpr bool two_bodies = false;
};

/// Contacts staged by their PairState, e.g. the touching (particle, wall) pairs of a step; the
/// tag is the caller's (the wall candidate).
class StateBatch : public ColumnStore<StateColumn::count> {
public:
    using C = StateColumn;
    void add(std::uint32_t t, const PairState& s, const Vec3& xi_t, const Vec3& xi_r) noexcept
    {
        const std::size_t k = push(t);
        put(C::normal, k, to_lane(s.normal));
        put(C::v_contact, k, to_lane(s.v_contact));
        put(C::omega_rel, k, to_lane(s.omega_rel));
        put(C::tangential_spring, k, to_lane(xi_t));
        put(C::rolling_spring, k, to_lane(xi_r));
        at(C::overlap, k) = s.overlap;
        at(C::r_eff, k) = s.r_eff;
        at(C::m_eff, k) = s.m_eff;
        at(C::branch_i, k) = s.branch_i;
        at(C::branch_j, k) = s.branch_j;
    }
};

/// The law over every contact of a StateBatch: force_on_i, torque_on_i and the springs.
template <class Law>
void evaluate_states(StateBatch& b, const typename Law::Params& params, double dt) noexcept
{
    using C = StateColumn;
    evaluate_lane_law<Law, C>(b, params, dt, [](const ColumnView& col, std::size_t k) {
        return LanePairState{col.get(C::normal, k),    col(C::overlap, k), col.get(C::v_contact, k),
                             col.get(C::omega_rel, k), col(C::r_eff, k),   col(C::m_eff, k),
                             col(C::branch_i, k),      col(C::branch_j, k)};
    });
}

}  // namespace wetdem::physics
