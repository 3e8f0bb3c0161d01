// The vectorised loops (physics/contact_batch.hpp, physics/bridge_batch.hpp) against the same
// laws evaluated one contact at a time: bit for bit, over random contacts that stick, slide,
// roll at the limit, carry zero springs, and bridges apart, touching, ruptured or empty. A
// compiler or flag that changed the vectorised arithmetic (FMA contraction, reassociation) would
// make the pair loop's results depend on how many contacts a rank holds.
#include "core/keyed_random.hpp"
#include "physics/bridge_batch.hpp"
#include "physics/contact_batch.hpp"
#include "physics/hertz_mindlin.hpp"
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
int pair_batch_mismatches(const Material& material, ContactBatch& batch, int& sliding)
{
    const HertzMindlin::Params params = make_params(material, material);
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
        batch.put(ContactColumn::d, slot, to_lane(d));
        batch.stage(slot, to_lane(Vec3(v_i - v_j)), to_lane(w_i), to_lane(w_j), r_i, r_j, m_i, m_j,
                    to_lane(h.tangential_spring), to_lane(h.rolling_spring));
        single[k] = h;
        const PairState s = make_sphere_pair_state(d, v_i, v_j, w_i, w_j, r_i, r_j, m_i, m_j, k_dt);
        expected[k] = HertzMindlin::evaluate(s, params, single[k]);
        const Vec3 f_t = expected[k].force_on_i - expected[k].normal_force * s.normal;
        sliding += f_t.norm() >= (1.0 - 1e-12) * params.friction * expected[k].normal_force;
    }
    evaluate_contacts<HertzMindlin>(batch, params, k_dt);
    int mismatches = 0;
    for (std::size_t k = 0; k < k_contacts; ++k) {
        mismatches += !same_bits(expected[k].force_on_i, batch.get(ContactColumn::force_on_i, k));
        mismatches += !same_bits(expected[k].torque_on_i, batch.get(ContactColumn::torque_on_i, k));
        mismatches += !same_bits(expected[k].torque_on_j, batch.get(ContactColumn::torque_on_j, k));
        mismatches += !same_bits(single[k].tangential_spring, batch.get(ContactColumn::tangential_spring, k));
        mismatches += !same_bits(single[k].rolling_spring, batch.get(ContactColumn::rolling_spring, k));
    }
    return mismatches;
}

// The same for random wall contacts (particle `particle`, wall `wall`) staged in a StateBatch.
int wall_batch_mismatches(const Material& particle, const Material& wall, StateBatch& batch)
{
    const HertzMindlin::Params params = make_params(particle, wall, PairKind::particle_wall);
    batch.clear(k_contacts);
    std::vector<ContactHistory> single(k_contacts);
    std::vector<ContactForce> expected(k_contacts);
    for (std::size_t k = 0; k < k_contacts; ++k) {
        PairState s;
        s.normal = vec(k, 0, 1.0).normalized();
        s.overlap = uniform(k, 3, 1e-7, 2e-5);
        s.v_contact = vec(k, 4, 0.5);
        s.omega_rel = vec(k, 7, 50.0);
        s.r_eff = uniform(k, 10, 1e-3, 1.5e-3);
        s.m_eff = sphere_mass(s.r_eff);
        s.branch_i = s.r_eff - s.overlap;
        s.branch_j = 0.0;
        s.dt = k_dt;
        ContactHistory h;
        if (k % 4 != 0) h.tangential_spring = vec(k, 11, k % 3 == 0 ? 1e-4 : 1e-7);
        if (k % 6 == 1) h.rolling_spring = vec(k, 14, 1e-3);
        batch.add(static_cast<std::uint32_t>(k), s, h.tangential_spring, h.rolling_spring);
        single[k] = h;
        expected[k] = HertzMindlin::evaluate(s, params, single[k]);
    }
    evaluate_states<HertzMindlin>(batch, params, k_dt);
    int mismatches = 0;
    for (std::size_t k = 0; k < k_contacts; ++k) {
        mismatches += !same_bits(expected[k].force_on_i, batch.get(StateColumn::force_on_i, k));
        mismatches += !same_bits(expected[k].torque_on_i, batch.get(StateColumn::torque_on_i, k));
        mismatches += !same_bits(single[k].tangential_spring, batch.get(StateColumn::tangential_spring, k));
        mismatches += !same_bits(single[k].rolling_spring, batch.get(StateColumn::rolling_spring, k));
    }
    return mismatches;
}

Material constant_torque(Material m)
{
    m.rolling_model = RollingModel::constant_torque;
    return m;
}

}  // namespace

TEST_CASE("The vectorised contact loop gives the bits of single Hertz-Mindlin contacts", "[physics][batch]")
{
    ContactBatch batch;
    int sliding = 0;
    CHECK(pair_batch_mismatches(glass(0.9, 0.3, 0.05), batch, sliding) == 0);
    CHECK(sliding > 100);  // both branches of the Coulomb limit are exercised
    CHECK(sliding < 900);
}

TEST_CASE("The vectorised wall-contact loop gives the bits of single contacts", "[physics][batch]")
{
    StateBatch batch;
    CHECK(wall_batch_mismatches(glass(0.9), glass(0.8, 0.4, 0.02), batch) == 0);
}

TEST_CASE("With the constant-torque rolling law the vectorised pair and wall loops give the bits of single contacts",
          "[physics][batch][rolling]")
{
    // the rolling springs staged non-zero must come out zero: the constant torque keeps none
    auto all_zero = [](const auto& b, std::size_t column) {
        for (std::size_t k = 0; k < b.size(); ++k)
            if (!same_bits(Vec3::Zero(), b.get(column, k))) return false;
        return true;
    };
    SECTION("particle pairs")
    {
        ContactBatch batch;
        int sliding = 0;
        CHECK(pair_batch_mismatches(constant_torque(glass(0.9, 0.3, 0.05)), batch, sliding) == 0);
        CHECK(sliding > 100);
        CHECK(sliding < 900);
        CHECK(all_zero(batch, ContactColumn::rolling_spring));
    }
    SECTION("particle-wall contacts, the law the wall's")
    {
        StateBatch batch;
        CHECK(wall_batch_mismatches(glass(0.9), constant_torque(glass(0.8, 0.4, 0.02)), batch) == 0);
        CHECK(all_zero(batch, StateColumn::rolling_spring));
    }
}

TEST_CASE("The vectorised bridge loop gives the bits of single capillary forces", "[physics][batch][liquid]")
{
    const LiquidBridgeParams liquid = make_liquid_bridge_params(0.0206, 0.3, 0.6, 0.0, 0.0, 0.5);
    BridgeBatch batch;
    batch.clear(k_contacts);
    int ruptured = 0, touching = 0;
    for (std::size_t k = 0; k < k_contacts; ++k) {
        const double r_i = uniform(k, 0, 1e-3, 1.5e-3), r_j = uniform(k, 1, 1e-3, 1.5e-3);
        const double volume = k % 7 == 0 ? 0.0 : uniform(k, 2, 1e-13, 1e-10);
        const double separation = uniform(k, 3, -1e-5, 1.2e-3);
        batch.add(static_cast<std::uint32_t>(k), to_lane(Vec3((r_i + r_j + separation) * vec(k, 4, 1.0).normalized())),
                  r_i, r_j, volume);
    }
    evaluate_bridges(batch, liquid);
    int mismatches = 0;
    for (std::size_t k = 0; k < k_contacts; ++k) {
        const Vec3 d = to_vec3(batch.get(BridgeColumn::d, k));
        const double r_i = batch.at(BridgeColumn::radius_i, k), r_j = batch.at(BridgeColumn::radius_j, k);
        const double volume = batch.at(BridgeColumn::volume, k);
        const double dist = std::sqrt(d.squaredNorm()), separation = dist - (r_i + r_j);
        const bool ruptures = bridge_ruptures(liquid, volume, separation);
        ruptured += ruptures;
        touching += separation <= 0.0;
        mismatches += (batch.at(BridgeColumn::ruptures, k) != 0.0) != ruptures;
        const Vec3 f = -((capillary_force(liquid, bridge_radius(r_i, r_j), volume, separation) / dist) * d);
        mismatches += !same_bits(f, batch.get(BridgeColumn::force_on_first, k));
    }
    CHECK(ruptured > 50);
    CHECK(touching > 0);
    CHECK(mismatches == 0);
}
