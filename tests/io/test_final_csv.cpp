#include "io/csv_particles.hpp"
#include "io/final_csv.hpp"

#include "tests/io/temp_dir.hpp"

#include <catch2/catch.hpp>

#include <mpi.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>

using namespace wetdem;
using namespace wetdem::io;

namespace {

std::uint64_t bits(double x)
{
    std::uint64_t b = 0;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

/// Global id of particle number g: sparse, and above 2^53 so that a trip through double would lose it.
GlobalId gid_of(int g) { return (GlobalId{1} << 60) + GlobalId(977) * static_cast<GlobalId>(g); }

/// Awkward doubles for particle g: 17 digits, tiny, huge, negative zero, subnormal.
double value_of(int g, int k)
{
    switch (k % 6) {
    case 0: return std::sqrt(2.0 + g) * 1e-3;
    case 1: return -1.0 / (3.0 + g + k);
    case 2: return g % 2 == 0 ? -0.0 : DBL_MAX / (1.0 + g);
    case 3: return 4.9e-324 * (1 + g);
    case 4: return std::nextafter(0.1 * (g + 1), 1.0);
    default: return 1e300 / (7.0 + k) + g;
    }
}

}  // namespace

TEST_CASE("The final CSV holds every rank's particles once, sorted by id, and reads back bit for bit", "[io][mpi]")
{
    int rank = 0;
    int size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    const int total = 3 * size + 2;  // uneven: the lower ranks own one more

    // particle g lives on rank g % size; each rank stores its own in descending order
    ParticleStore store;
    for (int g = total - 1; g >= 0; --g) {
        if (g % size != rank) continue;
        store.add_owned(gid_of(g), Vec3(value_of(g, 0), value_of(g, 1), value_of(g, 2)),
                        Vec3(value_of(g, 3), value_of(g, 4), value_of(g, 5)),
                        Vec3(value_of(g, 6), value_of(g, 7), value_of(g, 8)), 1e-3 + 1e-6 * g, 1.0, 1.0,
                        value_of(g, 10));
    }
    // the liquid column (film + bridge shares) of each owned particle, in store order
    std::vector<double> liquid;
    for (int g = total - 1; g >= 0; --g)
        if (g % size == rank) liquid.push_back(std::abs(value_of(g, 11)));
    // a ghost must not be written
    store.resize_ghosts(1);
    store.gid.back() = 99;

    const test::TempDir dir = test::TempDir::shared(MPI_COMM_WORLD);
    const std::string path = dir.file("final.csv");
    const bool with_liquid = GENERATE(false, true);
    write_final_csv(store, with_liquid ? liquid : std::vector<double>{}, MPI_COMM_WORLD, path);

    if (rank == 0) {
        CHECK(test::read_text_file(path).rfind("id,x,y,z,vx,vy,vz,wx,wy,wz,radius,film,liquid\n", 0) == 0);
        const std::vector<ParticleRecord> back = read_particle_csv(path);
        REQUIRE(back.size() == static_cast<std::size_t>(total));
        for (int g = 0; g < total; ++g) {
            const ParticleRecord& r = back[static_cast<std::size_t>(g)];
            INFO("particle " << g);
            CHECK(r.id == gid_of(g));
            for (int c = 0; c < 3; ++c) {
                CHECK(bits(r.x[c]) == bits(value_of(g, c)));
                CHECK(bits(r.v[c]) == bits(value_of(g, 3 + c)));
                CHECK(bits(r.omega[c]) == bits(value_of(g, 6 + c)));
            }
            CHECK(bits(r.radius) == bits(1e-3 + 1e-6 * g));
            CHECK(r.has_film);
            // read back as the starting film: the liquid column (the film column without one)
            CHECK(bits(r.film) == bits(with_liquid ? std::abs(value_of(g, 11)) : value_of(g, 10)));
        }
    }
}

TEST_CASE("A final CSV that cannot be written fails on every rank", "[io][mpi]")
{
    ParticleStore store;
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    store.add_owned(static_cast<GlobalId>(rank), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 1.0, 1.0, 1.0);
    const test::TempDir dir = test::TempDir::shared(MPI_COMM_WORLD);
    CHECK_THROWS_AS(write_final_csv(store, {}, MPI_COMM_WORLD, dir.file("no/such/dir/final.csv")), OutputError);
}
