// The observables of a drum run (issue #5) are the same bit for bit on any number of ranks: the
// angle of repose, the granular temperature of every particle (its neighbourhood reaches past
// the halo, through parallel/nearby_copies) and every cross-section map.
#include "drivers/observer.hpp"
#include "io/case_file.hpp"
#include "parallel/comm.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace wetdem;

namespace {

struct IdValue {
    GlobalId id;
    double value;
    bool operator==(const IdValue& o) const { return id == o.id && std::memcmp(&value, &o.value, sizeof value) == 0; }
};

struct Observed {
    double angle = 0.0;
    std::vector<IdValue> temperature;  ///< by gid (rank 0)
    std::vector<IdValue> liquid;       ///< by gid (rank 0)
    physics::CrossSectionMaps maps;
};

/// Gathers (gid, value) of the owned particles on rank 0, sorted by gid.
std::vector<IdValue> gather_by_id(const drivers::Simulation& sim, const std::vector<double>& values)
{
    std::vector<std::byte> mine(sim.particles().num_owned() * sizeof(IdValue));
    for (std::size_t i = 0; i < sim.particles().num_owned(); ++i) {
        const IdValue row{sim.particles().gid[i], values[i]};
        std::memcpy(mine.data() + i * sizeof row, &row, sizeof row);
    }
    const std::vector<std::byte> all = parallel::gather_bytes(mine, 0, sim.comm());
    std::vector<IdValue> rows(all.size() / sizeof(IdValue));
    if (!rows.empty()) std::memcpy(rows.data(), all.data(), all.size());
    std::sort(rows.begin(), rows.end(), [](const IdValue& a, const IdValue& b) { return a.id < b.id; });
    return rows;
}

/// The spun wet drum of the invariance tests, `steps` steps, then its observables; maps of two
/// samples 100 steps apart.
Observed observe_drum(MPI_Comm comm, long steps)
{
    const io::SimulationSpec spec = io::load_case(WETDEM_SOURCE_DIR "/tests/cli/drum_spun_wet.toml", {});
    drivers::Simulation sim(spec, comm);
    drivers::Observer observer(sim);
    for (long k = 0; k < steps; ++k) {
        sim.advance();
        if (k == steps - 101 || k == steps - 1) observer.sample_maps(sim, observer.particle_flow(sim));
    }
    Observed out;
    out.angle = observer.angle_of_repose(sim);
    const drivers::ParticleFlow flow = observer.particle_flow(sim);
    out.temperature = gather_by_id(sim, flow.temperature);
    out.liquid = gather_by_id(sim, flow.liquid.liquid);
    out.maps = observer.averaged_maps(comm);
    return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("The angle of repose, particle temperatures and maps of a drum do not depend on the number of ranks",
          "[drivers][mpi][observables]")
{
    const int rank = parallel::rank(MPI_COMM_WORLD);
    constexpr long steps = 400;
    Observed reference;
    if (rank == 0) reference = observe_drum(MPI_COMM_SELF, steps);
    const Observed run = observe_drum(MPI_COMM_WORLD, steps);

    std::vector<double> verdict(12, 0.0);  // decided on rank 0, checked everywhere
    if (rank == 0) {
        const physics::CrossSectionMaps &a = reference.maps, &b = run.maps;
        const double hottest = std::max_element(run.temperature.begin(), run.temperature.end(),
                                                [](auto& x, auto& y) { return x.value < y.value; })->value;
        double liquid = 0.0;
        for (const IdValue& row : run.liquid) liquid += row.value;
        verdict = {std::memcmp(&reference.angle, &run.angle, sizeof(double)) == 0 ? 1.0 : 0.0,
                   reference.temperature == run.temperature ? 1.0 : 0.0,
                   reference.liquid == run.liquid ? 1.0 : 0.0,
                   same_bits(a.solid_fraction, b.solid_fraction) && same_bits(a.particle_count, b.particle_count) ? 1.0 : 0.0,
                   same_bits(a.flow_speed, b.flow_speed) && same_bits(a.flow_velocity_x, b.flow_velocity_x) &&
                           same_bits(a.flow_velocity_z, b.flow_velocity_z) ? 1.0 : 0.0,
                   same_bits(a.granular_temperature, b.granular_temperature) && same_bits(a.strain_rate, b.strain_rate) ? 1.0 : 0.0,
                   same_bits(a.liquid_per_particle, b.liquid_per_particle) && same_bits(a.liquid_per_volume, b.liquid_per_volume) &&
                           same_bits(a.bridges_per_particle, b.bridges_per_particle) ? 1.0 : 0.0,
                   run.angle,
                   static_cast<double>(run.temperature.size()),
                   static_cast<double>(b.samples),
                   hottest,
                   liquid};
    }
    parallel::broadcast(verdict, 0, MPI_COMM_WORLD);
    CHECK(verdict[0] == 1.0);  // angle
    CHECK(verdict[1] == 1.0);  // temperature of every particle
    CHECK(verdict[2] == 1.0);  // liquid of every particle
    CHECK(verdict[3] == 1.0);  // solid fraction, counts
    CHECK(verdict[4] == 1.0);  // flow fields
    CHECK(verdict[5] == 1.0);  // temperature and strain-rate maps
    CHECK(verdict[6] == 1.0);  // liquid maps
    // and they measure something: a spun bed stands at an angle, its particles move relative to
    // the drum, the maps hold two samples, the liquid per particle adds up to the drum's liquid
    CHECK(verdict[7] > 20.0);
    CHECK(verdict[7] < 60.0);
    CHECK(verdict[8] == 6494.0);
    CHECK(verdict[9] == 2.0);
    CHECK(verdict[10] > 0.0);
    CHECK_THAT(verdict[11], Catch::Matchers::WithinRel(6494 * 0.05 * 4.0 / 3.0 * k_pi * std::pow(1.25e-3, 3), 1e-12));
}
