#pragma once
// The touching contacts of one step, stored column by column (structure of arrays,
// physics/staged_columns.hpp), so that the contact law runs over all of them in one loop the
// compiler vectorises: the law's evaluate (plain numbers, branch-free, physics/contact_law.hpp)
// is the loop body. Every law and both kinds of contact take this one path.
//
//   stage:    the pair loop writes each touching pair's d = x_i - x_j and tag, then v_i - v_j,
//             omega_i, omega_j, radii, masses and its two springs (ContactBatch::stage); the
//             wall loop writes each touching wall contact's PairState and springs (StateBatch::add)
//   evaluate: evaluate_contacts<Law> / evaluate_states<Law> (with the parameters of every
//             contact, physics/species_pairs.hpp) write force_on_i, torque_on_i
//             (torque_on_j for pairs) and the updated springs into their columns, every contact
//             on its own (no sums across contacts), so the bits are those of one contact
//             evaluated alone (evaluate_contact)
//   unstage:  the loops copy results and springs back to the contacts' slots
//
#include "core/lanes.hpp"
#include "physics/contact_law.hpp"
#include "physics/rolling_resistance.hpp"
#include "physics/species_pairs.hpp"
#include "physics/staged_columns.hpp"

#include <cstddef>
#include <cstdint>

namespace wetdem::physics {

using ContactColumns =
    ColumnList<column::d, column::dv, column::omega_i, column::omega_j, column::tangential_spring,
               column::rolling_spring, column::force_on_i, column::torque_on_i, column::torque_on_j,
               column::radius_i, column::radius_j, column::mass_i, column::mass_j>;

/// The touching pairs of a step; tag = the list pair.
class ContactBatch : public StagedBatch<ContactColumns> {
public:
    /// Sets every column of contact k but d (the pair loop stages d and the tag first).
    void stage(std::size_t k, const Lane3<double>& dv_ij, const Lane3<double>& w_i, const Lane3<double>& w_j,
               double r_i, double r_j, double m_i, double m_j, const Lane3<double>& xi_t,
               const Lane3<double>& xi_r) noexcept
    {
        const StagedView<ContactColumns> col = view();
        col.put(column::dv{}, k, dv_ij);
        col.put(column::omega_i{}, k, w_i);
        col.put(column::omega_j{}, k, w_j);
        col.put(column::tangential_spring{}, k, xi_t);
        col.put(column::rolling_spring{}, k, xi_r);
        col.put(column::radius_i{}, k, r_i);
        col.put(column::radius_j{}, k, r_j);
        col.put(column::mass_i{}, k, m_i);
        col.put(column::mass_j{}, k, m_j);
    }
};

using StateColumns =
    ColumnList<column::normal, column::v_contact, column::omega_rel, column::tangential_spring,
               column::rolling_spring, column::force_on_i, column::torque_on_i, column::overlap, column::r_eff,
               column::m_eff, column::branch_i, column::branch_j>;

/// Contacts staged by their PairState, e.g. the touching (particle, wall) pairs of a step; the
/// tag is the caller's (the wall candidate).
class StateBatch : public StagedBatch<StateColumns> {
public:
    void add(std::uint32_t t, const PairState& s, const Lane3<double>& xi_t, const Lane3<double>& xi_r) noexcept
    {
        const std::size_t k = push(t);
        const StagedView<StateColumns> col = view();
        col.put(column::normal{}, k, s.normal);
        col.put(column::v_contact{}, k, s.v_contact);
        col.put(column::omega_rel{}, k, s.omega_rel);
        col.put(column::tangential_spring{}, k, xi_t);
        col.put(column::rolling_spring{}, k, xi_r);
        col.put(column::overlap{}, k, s.overlap);
        col.put(column::r_eff{}, k, s.r_eff);
        col.put(column::m_eff{}, k, s.m_eff);
        col.put(column::branch_i{}, k, s.branch_i);
        col.put(column::branch_j{}, k, s.branch_j);
    }
};

/// The loop of evaluate_law for one rolling law; params_of(k) gives item k's parameters
/// (physics/species_pairs.hpp: SameParams or TabledParams).
template <class Law, RollingModel Rolling, class Batch, class ParamsOf, class StateOf>
void evaluate_law_loop(Batch& b, ParamsOf params_of, double dt, StateOf state) noexcept
{
    constexpr bool two_bodies = Batch::Columns::template contains<column::torque_on_j>;
    const std::size_t n = b.size();
    const auto col = b.view();
    // Every column is read and written at index k only: no dependence between iterations.
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
        const PairState s = state(col, k);
        Lane3<double> xi_t = col.get(column::tangential_spring{}, k), xi_r = col.get(column::rolling_spring{}, k);
        const ContactForce f = Law::template evaluate<Rolling>(s, params_of(k), dt, xi_t, xi_r);
        col.put(column::tangential_spring{}, k, xi_t);
        col.put(column::rolling_spring{}, k, xi_r);
        col.put(column::force_on_i{}, k, f.force_on_i);
        col.put(column::torque_on_i{}, k, f.torque_on_i);
        if constexpr (two_bodies) col.put(column::torque_on_j{}, k, f.torque_on_j);
    }
}

/// The law over every item of a batch whose columns include tangential_spring, rolling_spring,
/// force_on_i and torque_on_i (and torque_on_j for two bodies): state(col, k) gives item k's
/// PairState, params_of(k) its parameters. One loop, vectorised; the rolling law is chosen once,
/// outside it (every species pair has the same one: io/species_tables.cpp refuses others).
template <class Law, class Batch, class ParamsOf, class StateOf>
void evaluate_law(Batch& b, ParamsOf params_of, double dt, StateOf state) noexcept
{
    static_assert(is_contact_law<Law>::value, "not a contact law");
    with_rolling_model(params_of.any().rolling_model, [&](auto rolling) {
        evaluate_law_loop<Law, decltype(rolling)::value>(b, params_of, dt, state);
    });
}

/// The evaluate pass over every contact of the batch (see the header); params_of(k): contact k's
/// parameters.
template <class Law, class ParamsOf>
void evaluate_contacts(ContactBatch& b, ParamsOf params_of, double dt) noexcept
{
    evaluate_law<Law>(b, params_of, dt, [](const StagedView<ContactColumns>& col, std::size_t k) {
        return sphere_pair_state(col.get(column::d{}, k), col.get(column::dv{}, k), col.get(column::omega_i{}, k),
                                 col.get(column::omega_j{}, k), col.get(column::radius_i{}, k),
                                 col.get(column::radius_j{}, k), col.get(column::mass_i{}, k),
                                 col.get(column::mass_j{}, k));
    });
}

/// The law over every contact of a StateBatch: force_on_i, torque_on_i and the springs;
/// params_of(k): contact k's parameters.
template <class Law, class ParamsOf>
void evaluate_states(StateBatch& b, ParamsOf params_of, double dt) noexcept
{
    evaluate_law<Law>(b, params_of, dt, [](const StagedView<StateColumns>& col, std::size_t k) {
        return PairState{col.get(column::normal{}, k),    col.get(column::overlap{}, k),
                         col.get(column::v_contact{}, k), col.get(column::omega_rel{}, k),
                         col.get(column::r_eff{}, k),     col.get(column::m_eff{}, k),
                         col.get(column::branch_i{}, k),  col.get(column::branch_j{}, k)};
    });
}

}  // namespace wetdem::physics
