// The vectorised loops (physics/contact_batch.hpp, physics/bridge_batch.hpp) against the same
// laws evaluated one contact at a time (evaluate_contact): bit for bit, for both contact laws,
// over random contacts that stick, slide, roll at the limit, carry zero springs, and bridges
// apart, touching, ruptured or empty. A
// compiler or flag that changed the vectorised arithmetic (FMA contraction, reassociation) would
// make the pair loop's results depend on how many contacts a rank holds.
#include "core/keyed_random.hpp"
#include "physics/bridge_batch.hpp"
#include "physics/contact_batch.hpp"
#include "physics/hertz_mindlin.hpp"
#include "physics/linear_spring_dashpot.hpp"
#include "physics_fixtures.hpp"

#include <catch2/catch.hpp>

#include <cstring>

using namespace wetdem;
using namespace wetdem::physics;
using namespace wetdem::physics::testing;

namespace {

constexpr std::size_t k_contacts = 1001;  // not a multiple of any vector width

bool same_bits(const Vec3& a, const Lane3<double>& b)
{
    const double x[3] = {a.x(), a.y(), a.z()}, y[3] = {b.x, b.y, b.z};
    return std::memcmp(x, y, sizeof x) == 0;
}
bool same_bits(const Lane3<double>& a, const Lane3<double>& b) { return same_bits(to_vec3(a), b); }

// The law's parameters for a particle pair and for a particle-wall pair.
HertzMindlin::Params pair_params(HertzMindlin, const Material& a, const Material& b, PairKind kind)
{
    return make_params(a, b, kind);
}
LinearSpringDashpot::Params pair_params(LinearSpringDashpot, const Material& a, const Material& b, PairKind kind)
{
    return make_params(a, b, kind == PairKind::particle_wall ? sphere_mass() : 0.5 * sphere_mass(), kind);
}

// Uniform in [lo, hi), from the keyed generator (contact k, stream s).
double uniform(std::size_t k, std::uint64_t s, double lo, double hi)
{
    return lo + (hi - lo) * 0.5 * (keyed_uniform(7, k, s) + 1.0);
}
Vec3 vec(std::size_t k, std::uint64_t s, double scale)
{
    return scale * Vec3(uniform(k, s, -1, 1), uniform(k, s + 1, -1, 1), uniform(k, s + 2, -1, 1));
}

// Random pair contacts of `material` staged in `batch` and evaluated one by one; the batch then
// evaluated at once. Returns the mismatching bits (results and springs) and counts the sliding ones.
template <class Law>
int pair_batch_mismatches(const Material& material, ContactBatch& batch, int& sliding)
{
    const typename Law::Params params = pair_params(Law{}, material, material, PairKind::particle_particle);
    batch.clear(k_contacts);
    std::vector<ContactHistory> single(k_contacts);
    std::vector<ContactForce> expected(k_contacts);
    sliding = 0;
    for (std::size_t k = 0; k < k_contacts; ++k) {
        const double r_i = uniform(k, 0, 1e-3, 1.5e-3), r_j = uniform(k, 1, 1e-3, 1.5e-3);
        const double overlap = uniform(k, 2, 1e-7, 2e-5);
        const Vec3 d = (r_i + r_j - overlap) * vec(k, 3, 1.0).normalized();
        const Vec3 v_i = vec(k, 6, 0.5), v_j = vec(k, 9, 0.5), w_i = vec(k, 12, 50.0), w_j = vec(k, 15, 50.0);
        ContactHistory h;
        if (k % 5 != 0) {  // every fifth contact starts with zero springs
            h.tangential_spring = vec(k, 18, k % 3 == 0 ? 1e-4 : 1e-7);  // some far beyond the Coulomb limit
            h.rolling_spring = vec(k, 21, 1e-3);
        }
        const double m_i = sphere_mass(r_i), m_j = sphere_mass(r_j);
        const std::size_t slot = batch.push(static_cast<std::uint32_t>(k));
        batch.put(column::d{}, slot, to_lane(d));
        batch.stage(slot, to_lane(Vec3(v_i - v_j)), to_lane(w_i), to_lane(w_j), r_i, r_j, m_i, m_j,
                    to_lane(h.tangential_spring), to_lane(h.rolling_spring));
        single[k] = h;
        const PairState s =
            sphere_pair_state(to_lane(d), to_lane(Vec3(v_i - v_j)), to_lane(w_i), to_lane(w_j), r_i, r_j, m_i, m_j);
        expected[k] = evaluate_contact<Law>(s, params, k_dt, single[k]);
        const Vec3 f_t = to_vec3(expected[k].force_on_i - expected[k].normal_force * s.normal);
        sliding += f_t.norm() >= (1.0 - 1e-12) * params.friction * expected[k].normal_force;
    }
    evaluate_contacts<Law>(batch, SameParams<typename Law::Params>{params}, k_dt);
    int mismatches = 0;
    for (std::size_t k = 0; k < k_contacts; ++k) {
        mismatches += !same_bits(expected[k].force_on_i, batch.get(column::force_on_i{}, k));
        mismatches += !same_bits(expected[k].torque_on_i, batch.get(column::torque_on_i{}, k));
        mismatches += !same_bits(expected[k].torque_on_j, batch.get(column::torque_on_j{}, k));
        mismatches += !same_bits(single[k].tangential_spring, batch.get(column::tangential_spring{}, k));
        mismatches += !same_bits(single[k].rolling_spring, batch.get(column::rolling_spring{}, k));
    }
    return mismatches;
}

// The same for random wall contacts (particle `particle`, wall `wall`) staged in a StateBatch.
template <class Law>
int wall_batch_mismatches(const Material& particle, const Material& wall, StateBatch& batch)
{
    const typename Law::Params params = pair_params(Law{}, particle, wall, PairKind::particle_wall);
    batch.clear(k_contacts);
    std::vector<ContactHistory> single(k_contacts);
    std::vector<ContactForce> expected(k_contacts);
    for (std::size_t k = 0; k < k_contacts; ++k) {
        PairState s;
        s.normal = to_lane(Vec3(vec(k, 0, 1.0).normalized()));
        s.overlap = uniform(k, 3, 1e-7, 2e-5);
        s.v_contact = to_lane(vec(k, 4, 0.5));
        s.omega_rel = to_lane(vec(k, 7, 50.0));
        s.r_eff = uniform(k, 10, 1e-3, 1.5e-3);
        s.m_eff = sphere_mass(s.r_eff);
        s.branch_i = s.r_eff - s.overlap;
        s.branch_j = 0.0;
        ContactHistory h;
        if (k % 4 != 0) h.tangential_spring = vec(k, 11, k % 3 == 0 ? 1e-4 : 1e-7);
        if (k % 6 == 1) h.rolling_spring = vec(k, 14, 1e-3);
        batch.add(static_cast<std::uint32_t>(k), s, to_lane(h.tangential_spring), to_lane(h.rolling_spring));
        single[k] = h;
        expected[k] = evaluate_contact<Law>(s, params, k_dt, single[k]);
    }
    evaluate_states<Law>(batch, SameParams<typename Law::Params>{params}, k_dt);
    int mismatches = 0;
    for (std::size_t k = 0; k < k_contacts; ++k) {
        mismatches += !same_bits(expected[k].force_on_i, batch.get(column::force_on_i{}, k));
        mismatches += !same_bits(expected[k].torque_on_i, batch.get(column::torque_on_i{}, k));
        mismatches += !same_bits(single[k].tangential_spring, batch.get(column::tangential_spring{}, k));
        mismatches += !same_bits(single[k].rolling_spring, batch.get(column::rolling_spring{}, k));
    }
    return mismatches;
}

Material constant_torque(Material m)
{
    m.rolling_model = RollingModel::constant_torque;
    return m;
}

}  // namespace

TEMPLATE_TEST_CASE("The vectorised contact loop gives the bits of single contacts", "[physics][batch]", HertzMindlin,
                   LinearSpringDashpot)
{
    ContactBatch batch;
    int sliding = 0;
    CHECK(pair_batch_mismatches<TestType>(glass(0.9, 0.3, 0.05), batch, sliding) == 0);
    CHECK(sliding > 100);  // both branches of the Coulomb limit are exercised
    CHECK(sliding < 900);
}

TEMPLATE_TEST_CASE("The vectorised wall-contact loop gives the bits of single contacts", "[physics][batch]",
                   HertzMindlin, LinearSpringDashpot)
{
    StateBatch batch;
    CHECK(wall_batch_mismatches<TestType>(glass(0.9), glass(0.8, 0.4, 0.02), batch) == 0);
}

TEMPLATE_TEST_CASE("With the constant-torque rolling law the vectorised pair and wall loops give the bits of single "
                   "contacts",
                   "[physics][batch][rolling]", HertzMindlin, LinearSpringDashpot)
{
    // the rolling springs staged non-zero must come out zero: the constant torque keeps none
    auto all_zero = [](const auto& b) {
        for (std::size_t k = 0; k < b.size(); ++k)
            if (!same_bits(Vec3::Zero(), b.get(column::rolling_spring{}, k))) return false;
        return true;
    };
    SECTION("particle pairs")
    {
        ContactBatch batch;
        int sliding = 0;
        CHECK(pair_batch_mismatches<TestType>(constant_torque(glass(0.9, 0.3, 0.05)), batch, sliding) == 0);
        CHECK(sliding > 100);
        CHECK(sliding < 900);
        CHECK(all_zero(batch));
    }
    SECTION("particle-wall contacts, the law the wall's")
    {
        StateBatch batch;
        CHECK(wall_batch_mismatches<TestType>(glass(0.9), constant_torque(glass(0.8, 0.4, 0.02)), batch) == 0);
        CHECK(all_zero(batch));
    }
}

namespace {

// Random bridges (apart, touching, ruptured, empty) staged in `batch` and evaluated at once,
// against the force of each bridge on its own: -(f / |d|) d, or -((f + F_v) / |d|) d with a
// viscosity. Returns the mismatches and counts the ruptured and the touching bridges.
int bridge_batch_mismatches(const LiquidBridgeParams& liquid, BridgeBatch& batch, int& ruptured, int& touching)
{
    batch.clear(k_contacts);
    for (std::size_t k = 0; k < k_contacts; ++k) {
        const double r_i = uniform(k, 0, 1e-3, 1.5e-3), r_j = uniform(k, 1, 1e-3, 1.5e-3);
        const double volume = k % 7 == 0 ? 0.0 : uniform(k, 2, 1e-13, 1e-10);
        const double separation = uniform(k, 3, -1e-5, 1.2e-3);
        batch.add(static_cast<std::uint32_t>(k), to_lane(Vec3((r_i + r_j + separation) * vec(k, 4, 1.0).normalized())),
                  to_lane(vec(k, 7, 0.3)), r_i, r_j, volume);
    }
    evaluate_bridges(batch, liquid);
    int mismatches = 0;
    for (std::size_t k = 0; k < k_contacts; ++k) {
        const Vec3 d = to_vec3(batch.get(column::d{}, k)), dv = to_vec3(batch.get(column::dv{}, k));
        const double r_i = batch.get(column::radius_i{}, k), r_j = batch.get(column::radius_j{}, k);
        const double volume = batch.get(column::bridge_volume{}, k);
        const double dist = std::sqrt(d.squaredNorm()), separation = dist - (r_i + r_j);
        const bool ruptures = bridge_ruptures(liquid, volume, separation);
        ruptured += ruptures;
        touching += separation <= 0.0;
        mismatches += (batch.get(column::ruptures{}, k) != 0.0) != ruptures;
        const double f = capillary_force(liquid, bridge_radius(r_i, r_j), volume, separation);
        const double f_v = viscous_bridge_force(liquid.viscous, viscous_radius(r_i, r_j), volume, separation,
                                                dot(to_lane(dv), to_lane(d)) / dist);
        const Vec3 expected = has_viscous_force(liquid) ? Vec3(-(((f + f_v) / dist) * d)) : Vec3(-((f / dist) * d));
        mismatches += !same_bits(expected, batch.get(column::force_on_first{}, k));
    }
    return mismatches;
}

}  // namespace

TEST_CASE("The vectorised bridge loop gives the bits of single capillary forces, with and without viscosity",
          "[physics][batch][liquid]")
{
    const double viscosity = GENERATE(0.0, 0.05);
    const LiquidBridgeParams liquid =
        make_liquid_bridge_params(0.0206, 0.3, 0.6, 0.0, 0.0, 0.5, ViscousBridgeParams{viscosity, 2e-6});
    BridgeBatch batch;
    int ruptured = 0, touching = 0;
    CHECK(bridge_batch_mismatches(liquid, batch, ruptured, touching) == 0);
    CHECK(ruptured > 50);
    CHECK(touching > 0);
}
