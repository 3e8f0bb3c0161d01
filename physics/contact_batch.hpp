#pragma once
// The touching particle pairs of one step, stored column by column (structure of arrays), so
// that the contact law runs over all of them in one loop the compiler vectorises: the law's
// evaluate_lane (plain numbers, branch-free, physics/hertz_mindlin.hpp) is the loop body.
//
//   stage:    the pair loop appends each touching pair's d = x_i - x_j, v_i - v_j, omega_i,
//             omega_j, radii, masses and its two springs (add)
//   evaluate: evaluate_contacts<Law> writes force_on_i, torque_on_i, torque_on_j and the
//             updated springs into their columns, every contact on its own (no sums across
//             contacts), so the bits are those of one contact evaluated alone
//   unstage:  the pair loop copies results and springs back to the pair's slots
//
// Storage grows to the largest number of contacts seen and is then reused: no allocation in a
// step once the run has settled.
#include "core/lanes.hpp"
#include "physics/contact_law.hpp"

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace wetdem::physics {

class ContactBatch {
public:
    /// First columns of each 3-vector (x; y and z follow) and the scalar columns.
    enum Column : std::size_t {
        d = 0, dv = 3, omega_i = 6, omega_j = 9, tangential_spring = 12, rolling_spring = 15,
        force_on_i = 18, torque_on_i = 21, torque_on_j = 24,
        radius_i = 27, radius_j, mass_i, mass_j, num_columns
    };

    /// Empties the batch and makes room for `capacity` contacts.
    void clear(std::size_t capacity)
    {
        pair.clear();
        if (capacity > stride_) {
            stride_ = capacity;
            data_.assign(num_columns * stride_, 0.0);
        }
    }
    [[nodiscard]] std::size_t size() const noexcept { return pair.size(); }

    /// Appends contact of list pair p. \pre size() < the capacity given to clear()
    void add(std::uint32_t p, const Lane3<double>& d_ij, const Lane3<double>& dv_ij, const Lane3<double>& w_i,
             const Lane3<double>& w_j, double r_i, double r_j, double m_i, double m_j, const Lane3<double>& xi_t,
             const Lane3<double>& xi_r) noexcept
    {
        const std::size_t k = pair.size();
        pair.push_back(p);
        put(d, k, d_ij);
        put(dv, k, dv_ij);
        put(omega_i, k, w_i);
        put(omega_j, k, w_j);
        put(tangential_spring, k, xi_t);
        put(rolling_spring, k, xi_r);
        at(radius_i, k) = r_i;
        at(radius_j, k) = r_j;
        at(mass_i, k) = m_i;
        at(mass_j, k) = m_j;
    }

    [[nodiscard]] double& at(std::size_t column, std::size_t k) noexcept { return data_[column * stride_ + k]; }
    [[nodiscard]] double at(std::size_t column, std::size_t k) const noexcept { return data_[column * stride_ + k]; }
    [[nodiscard]] Lane3<double> get(std::size_t column, std::size_t k) const noexcept
    {
        return {at(column, k), at(column + 1, k), at(column + 2, k)};
    }
    void put(std::size_t column, std::size_t k, const Lane3<double>& v) noexcept
    {
        at(column, k) = v.x;
        at(column + 1, k) = v.y;
        at(column + 2, k) = v.z;
    }
    /// Column c starts at data() + c * stride().
    [[nodiscard]] double* data() noexcept { return data_.data(); }
    [[nodiscard]] std::size_t stride() const noexcept { return stride_; }

    std::vector<std::uint32_t> pair;  ///< list pair of each contact

private:
    std::vector<double> data_;
    std::size_t stride_ = 0;
};

/// True for laws with a static evaluate_lane(LanePairState, Params, dt, xi_t, xi_r).
template <class Law, class = void>
struct has_lane_evaluation : std::false_type {};
template <class Law>
struct has_lane_evaluation<Law, std::void_t<decltype(&Law::evaluate_lane)>> : std::true_type {};

/// The evaluate pass over every contact of the batch (see the header).
template <class Law>
void evaluate_contacts(ContactBatch& b, const typename Law::Params& params, double dt) noexcept
{
    static_assert(has_lane_evaluation<Law>::value, "evaluate_contacts needs Law::evaluate_lane");
    using C = ContactBatch;
    const std::size_t n = b.size(), stride = b.stride();
    double* const col = b.data();
    auto load = [col, stride](std::size_t c, std::size_t k) -> Lane3<double> {
        return {col[c * stride + k], col[(c + 1) * stride + k], col[(c + 2) * stride + k]};
    };
    auto store = [col, stride](std::size_t c, std::size_t k, const Lane3<double>& v) {
        col[c * stride + k] = v.x;
        col[(c + 1) * stride + k] = v.y;
        col[(c + 2) * stride + k] = v.z;
    };
    // Every column is read and written at index k only: no dependence between iterations.
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
        const LanePairState s = sphere_pair_state(load(C::d, k), load(C::dv, k), load(C::omega_i, k),
                                                  load(C::omega_j, k), col[C::radius_i * stride + k],
                                                  col[C::radius_j * stride + k], col[C::mass_i * stride + k],
                                                  col[C::mass_j * stride + k]);
        Lane3<double> xi_t = load(C::tangential_spring, k), xi_r = load(C::rolling_spring, k);
        const LaneContactForce f = Law::evaluate_lane(s, params, dt, xi_t, xi_r);
        store(C::tangential_spring, k, xi_t);
        store(C::rolling_spring, k, xi_r);
        store(C::force_on_i, k, f.force_on_i);
        store(C::torque_on_i, k, f.torque_on_i);
        store(C::torque_on_j, k, f.torque_on_j);
    }
}

}  // namespace wetdem::physics
