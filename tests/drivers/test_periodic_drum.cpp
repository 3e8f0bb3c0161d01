// The axially periodic drum (issue #16 item 4, drum.periodic_axis = true): no end plates, the
// domain periodic in y over exactly [-width/2, width/2), lattice sites and CSV beads inside that
// period; a period may hold fewer than 3 cells (a box's period of 2 cells runs) but not less than
// 4 largest radii; a liquid bridge across the seam pulls with the Willett force of the
// minimum-image separation (and behaves bit for bit as the same pair away from the seam); the
// MercuryDPM demo set-up (drivers/cases/drum_periodic_wet.toml) conserves its liquid and its
// beads while they cross the seam, and ends bit-identical on any number of ranks.
#include "drivers/measures.hpp"
#include "drivers/scenario.hpp"
#include "drivers/simulation.hpp"
#include "io/case_file.hpp"
#include "io/errors.hpp"
#include "parallel/comm.hpp"
#include "physics/liquid_bridge.hpp"
#include "tests/io/temp_dir.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

using namespace wetdem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
using testing::bead;
using testing::k_bead_volume;

namespace {

const char* const k_demo_case = WETDEM_SOURCE_DIR "/drivers/cases/drum_periodic_wet.toml";

io::SimulationSpec demo_spec() { return io::load_case(k_demo_case, {}); }

/// A wet periodic drum without gravity for hand-placed beads of the paper (r = 1.25 mm): radius
/// 20 mm, period 8 mm (one cell of the grid along y: the reach is 4.2 mm).
io::SimulationSpec seam_spec()
{
    io::SimulationSpec spec;
    spec.scenario = io::Scenario::Drum;
    spec.drum.radius = 0.02;
    spec.drum.width = 0.008;
    spec.drum.periodic_axis = true;
    spec.drum.rpm = 0.0;
    spec.gravity = Vec3::Zero();
    spec.init.source = io::ParticleSource::Csv;  // particles are passed explicitly
    spec.liquid.enabled = true;
    return spec;
}

/// Force on particle `id` from its owner after the last step. Collective.
Vec3 force_of(const drivers::Simulation& sim, GlobalId id)
{
    const ParticleStore& s = sim.particles();
    std::vector<double> f{0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < s.num_owned(); ++i)
        if (s.gid[i] == id)
            for (int k = 0; k < 3; ++k) f[static_cast<std::size_t>(k)] = s.force[i][k];
    parallel::allreduce(f, parallel::Op::Sum, sim.comm());
    return Vec3(f[0], f[1], f[2]);
}

/// Positions of particles 1 and 2 (gathered on rank 0, broadcast).
std::pair<Vec3, Vec3> two_positions(const drivers::Simulation& sim)
{
    const testing::RunState state = testing::gather_state(sim);
    std::vector<double> x(6, 0.0);
    if (parallel::rank(sim.comm()) == 0)
        for (int k = 0; k < 3; ++k) {
            x[static_cast<std::size_t>(k)] = state.particles[0].x[k];
            x[static_cast<std::size_t>(3 + k)] = state.particles[1].x[k];
        }
    parallel::broadcast(x, 0, sim.comm());
    return {Vec3(x[0], x[1], x[2]), Vec3(x[3], x[4], x[5])};
}

}  // namespace

TEST_CASE("An axially periodic drum has the shell only, a period of exactly the width and beads inside it", "[drivers]")
{
    const io::SimulationSpec spec = demo_spec();
    REQUIRE(spec.drum.periodic_axis);
    const double half_w = 0.5 * spec.drum.width;

    const auto walls = drivers::make_walls(spec);
    REQUIRE(walls.size() == 1);
    CHECK(walls[0].shape == physics::WallShape::cylinder_inside);
    const drivers::Domain domain = drivers::make_domain(spec);
    CHECK(domain.periodic == std::array<bool, 3>{{false, true, false}});
    CHECK(domain.lo.y() == -half_w);
    CHECK(domain.hi.y() == half_w);

    // the lattice: 319 beads in two layers s/2 from the seam, inside the period, in [1.5, 2.5] mm
    const auto particles = drivers::make_initial_particles(spec);
    REQUIRE(particles.size() == 319);
    std::set<double> layers;
    for (const auto& p : particles) {
        CHECK(p.x.y() >= -half_w);
        CHECK(p.x.y() < half_w);
        CHECK(p.radius >= 1.5e-3);
        CHECK(p.radius <= 2.5e-3);
        layers.insert(p.x.y());
    }
    CHECK(layers == std::set<double>{-0.5 * half_w, 0.5 * half_w});

    // the grid: one cell along the 10 mm period (the reach is 7.2 mm), periodic in y only
    const drivers::Simulation sim(spec, particles, MPI_COMM_SELF);
    CHECK(sim.grid().periodic() == std::array<bool, 3>{{false, true, false}});
    CHECK(sim.grid().dims()[1] == 1);
    CHECK(sim.grid().lo().y() == -half_w);

    // with end plates (the same case otherwise) the drum keeps its three walls and no period
    io::SimulationSpec plates = spec;
    plates.drum.periodic_axis = false;
    CHECK(drivers::make_walls(plates).size() == 3);
    CHECK(drivers::make_domain(plates).periodic == std::array<bool, 3>{{false, false, false}});
}

TEST_CASE("A period shorter than 4 largest radii, and a CSV bead outside the period, are refused", "[drivers]")
{
    io::SimulationSpec narrow = demo_spec();
    narrow.drum.width = 0.0099;  // 4 x 2.5 mm = 10 mm
    narrow.init.count = 100;     // one lattice layer along y
    // refused by the overlap check of the insertion (its largest bead) or by the grid (r_max)
    CHECK_THROWS_WITH(drivers::Simulation(narrow, MPI_COMM_SELF),
                      Contains("drum.width = 0.0099 m, the period of drum.periodic_axis = true, is too short") &&
                          Contains("4 x the largest particle radius"));

    const test::TempDir dir;
    io::SimulationSpec spec = seam_spec();
    spec.init.csv_file = dir.write("beads.csv", "id,x,y,z,vx,vy,vz,wx,wy,wz,radius\n"
                                                "1,0,0.0039,0,0,0,0,0,0,0,1.25e-3\n"
                                                "2,0,0.004,0,0,0,0,0,0,0,1.25e-3\n");
    CHECK_THROWS_WITH(drivers::make_initial_particles(spec),
                      Contains("particle 2 ") && Contains("outside the walls or the period"));
    // with end plates the first bead, 1.15 mm into the plate, is the one refused
    spec.drum.periodic_axis = false;
    CHECK_THROWS_WITH(drivers::make_initial_particles(spec), Contains("particle 1 ") && !Contains("period"));
}

TEST_CASE("A periodic direction may hold fewer than 3 cells, but not less than 4 largest radii", "[drivers]")
{
    // a box periodic in x over 6 mm: 2 cells of 2 r + skin = 3 mm (3 were required before), and
    // 4 r = 5 mm fits
    auto spec = testing::glass_box_spec(20, Vec3(0.006, 0.02, 0.02), {true, false, false});
    drivers::Simulation sim(spec, MPI_COMM_SELF);
    CHECK(sim.grid().dims()[0] == 2);
    for (int k = 0; k < 200; ++k) sim.advance();
    CHECK_FALSE(sim.audit().has_value());
    CHECK(sim.current_census().count == 20);
    spec.box.hi.x() = 0.0049;
    CHECK_THROWS_WITH(drivers::Simulation(spec, MPI_COMM_SELF),
                      Contains("the box (box.lo, box.hi, box.periodic) is 0.0049 m long along its periodic direction x") &&
                          Contains("4 x the largest particle radius"));
}

TEST_CASE("A bridge across the periodic seam pulls with the Willett force of the minimum-image separation",
          "[drivers][liquid][mpi]")
{
    constexpr double r = 1.25e-3, gap = 0.2e-3;
    const double a = 0.03 * k_bead_volume, b = 0.07 * k_bead_volume;
    const io::SimulationSpec spec = seam_spec();
    const double w = spec.drum.width;
    // the same head-on pair along y, meeting at the seam y = +-w/2 and, as a twin, at y = 0
    const double y = 0.5 * w - r - 0.5 * gap;
    drivers::Simulation seam(spec, {bead(1, Vec3(0, y, 0), Vec3(0, 0.5, 0), a), bead(2, Vec3(0, -y, 0), Vec3(0, -0.5, 0), b)},
                             MPI_COMM_WORLD);
    drivers::Simulation twin(spec,
                             {bead(1, Vec3(0, y - 0.5 * w, 0), Vec3(0, 0.5, 0), a),
                              bead(2, Vec3(0, 0.5 * w - y, 0), Vec3(0, -0.5, 0), b)},
                             MPI_COMM_WORLD);
    const physics::LiquidBridgeParams& liquid = *seam.liquid_params();
    const double R = physics::bridge_radius(r, r);

    long stretched = 0, ruptured_at = -1;
    double worst_force = 0.0, worst_separation = 0.0, previous_volume = 0.0;
    for (long k = 1; k <= 4000 && ruptured_at < 0; ++k) {
        seam.advance();
        twin.advance();
        const double volume = testing::bridge_volume(seam, 1, 2);
        CHECK(volume == testing::bridge_volume(twin, 1, 2));  // bit for bit: the same films
        const auto [x1, x2] = two_positions(seam);
        const auto [t1, t2] = two_positions(twin);
        const Vec3 d = seam.grid().minimum_image(x2 - x1);
        CHECK(std::abs(x2.y() - x1.y()) > 0.5 * w);  // the raw positions lie on both sides of the seam
        const double separation = d.norm() - 2.0 * r;
        worst_separation = std::max(worst_separation, std::abs(separation - ((t2 - t1).norm() - 2.0 * r)));
        if (previous_volume > 0.0 && volume <= 0.0) ruptured_at = k;
        // stretched, and the same bridge before and after the liquid events: F = the Willett force of S
        if (separation > 0.0 && volume > 0.0 && volume == previous_volume) {
            ++stretched;
            const Vec3 f = force_of(seam, 1);
            CHECK(f.y() > 0.0);  // towards bead 2's image beyond the seam at +w/2
            const double expected = physics::capillary_force(liquid, R, volume, separation);
            worst_force = std::max(worst_force, std::abs(f.norm() - expected) / expected);
            CHECK(std::abs(f.x()) + std::abs(f.z()) <= 1e-12 * f.norm());
        }
        previous_volume = volume;
    }
    CHECK(stretched > 100);
    CHECK(ruptured_at > 0);
    CHECK(worst_force < 1e-9);
    CHECK(worst_separation < 1e-12);  // m: the twin away from the seam is the same pair
    // rupture returned half of the bridge to each bead: the seam lost no liquid
    CHECK_THAT(testing::film_of(seam, 1) + testing::film_of(seam, 2), WithinRel(a + b, 1e-14));
    CHECK(testing::film_of(seam, 1) == testing::film_of(twin, 1));
    CHECK(testing::bridge_volume(twin, 1, 2) <= 0.0);  // the twin ruptured at the same step
}

TEST_CASE("The wet periodic drum of the MercuryDPM demo keeps its liquid and its beads while they cross the seam",
          "[drivers][liquid][mpi]")
{
    const io::SimulationSpec spec = demo_spec();
    const double w = spec.drum.width;
    drivers::Simulation sim(spec, MPI_COMM_WORLD);
    const auto census = sim.initial_census();
    const bool root = parallel::rank(MPI_COMM_WORLD) == 0;
    std::vector<double> y_before;
    std::vector<long> counts{0, 0};  // seam crossings of bead centres, bridged pairs across the seam (rank 0)
    bool audits_clean = true;
    for (long k = 1; k <= 1500; ++k) {
        sim.advance();
        if (k % 100 == 0) audits_clean = audits_clean && !sim.audit().has_value();
        const testing::RunState state = testing::gather_state(sim);
        if (!root) continue;
        for (std::size_t i = 0; i < state.particles.size(); ++i) {
            const double yi = state.particles[i].x.y();
            if (!y_before.empty() && std::abs(yi - y_before[i]) > 0.5 * w) ++counts[0];
        }
        y_before.clear();
        for (const auto& p : state.particles) y_before.push_back(p.x.y());
        for (const auto& c : state.contacts) {
            if (!c.history.wet) continue;
            const double y1 = state.particles[c.first - 1].x.y(), y2 = state.particles[c.second - 1].x.y();
            counts[1] += std::abs(y2 - y1) > 0.5 * w;
        }
    }
    parallel::broadcast(counts, 0, MPI_COMM_WORLD);
    INFO("seam crossings " << counts[0] << ", bridged pair-steps across the seam " << counts[1]);
    CHECK(counts[0] > 20);
    CHECK(counts[1] > 1000);
    CHECK(audits_clean);
    CHECK(std::abs(drivers::liquid_drift(sim)) < 1e-12);
    CHECK(drivers::total_liquid(sim).bridges > 0.1 * drivers::total_liquid(sim).total());
    const auto now = sim.current_census();
    CHECK(now.count == census.count);
    CHECK(now.id_checksum == census.id_checksum);
    CHECK(now.count == 319);
}

TEST_CASE("The wet periodic drum ends bit-identical on any number of ranks, re-balanced or not", "[drivers][liquid][mpi]")
{
    const io::SimulationSpec spec = demo_spec();
    for (const long rebalance_at : {-1L, 700L}) {
        INFO("re-balance at step " << rebalance_at);
        const auto [particle_diff, contact_diff, contacts] = testing::compare_with_one_rank(spec, 1500, rebalance_at);
        CHECK(particle_diff == -1);
        CHECK(contact_diff == -1);
        CHECK(contacts > 100);
    }
}
