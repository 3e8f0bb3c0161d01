// A checkpoint with one flipped byte anywhere in the data of any of its datasets is refused by
// the checksums, never loaded (issue #13 point 5): for every dataset of a wet run's checkpoint,
// one copy of the file with one bit changed at a seeded random byte of that dataset's data.
#include "drivers/simulation.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_common.hpp"
#include "parallel/comm.hpp"
#include "tests/io/temp_dir.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using namespace wetdem;
using Catch::Matchers::Contains;

namespace {

struct DatasetBytes {
    std::string name;   // path inside the file, e.g. "particles/film"
    haddr_t offset;     // file offset of its (contiguous) data
    hsize_t size;       // bytes of data
};

herr_t note_dataset(hid_t root, const char* name, const H5O_info_t* info, void* out)
{
    if (info->type != H5O_TYPE_DATASET) return 0;
    const hid_t d = H5Dopen2(root, name, H5P_DEFAULT);
    auto* list = static_cast<std::vector<DatasetBytes>*>(out);
    list->push_back({name, H5Dget_offset(d), H5Dget_storage_size(d)});
    H5Dclose(d);
    return 0;
}

/// Every dataset of the file with where its data lie (rank-local, serial open).
std::vector<DatasetBytes> datasets_of(const std::string& path)
{
    std::vector<DatasetBytes> list;
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    H5Ovisit(f, H5_INDEX_NAME, H5_ITER_NATIVE, note_dataset, &list);
    H5Fclose(f);
    return list;
}

}  // namespace

TEST_CASE("A checkpoint with a flipped byte in any dataset is refused by its checksum", "[io][mpi]")
{
    const MPI_Comm comm = MPI_COMM_WORLD;
    const int rank = parallel::rank(comm);
    const auto dir = test::TempDir::shared(comm);
    auto spec = testing::sheared_box_spec(true);
    spec.case_text = "# a case\n";
    drivers::Simulation sim(spec, testing::sheared_particles(spec), comm);
    for (int k = 0; k < 20; ++k) sim.advance();  // bridges and springs, so every dataset has data
    io::CheckpointState state = sim.checkpoint_state();
    state.case_text = spec.case_text;
    const std::string good = dir.file("good.h5");
    io::write_checkpoint(good, state, comm);
    REQUIRE_NOTHROW(io::read_checkpoint(good, comm));

    const std::vector<DatasetBytes> datasets = datasets_of(good);  // every rank reads the same file
    REQUIRE(datasets.size() >= 20);
    const std::string bytes = test::read_text_file(good);
    std::mt19937_64 random(13);  // the seed: a failure names the byte, and the same byte next time
    int refused = 0, with_data = 0;
    for (const DatasetBytes& d : datasets) {
        if (d.size == 0 || d.offset == HADDR_UNDEF) continue;  // an empty dataset has no bytes to flip
        ++with_data;
        const std::uint64_t at = d.offset + random() % d.size;
        const int bit = static_cast<int>(random() % 8);
        const std::string damaged = dir.file("damaged.h5");
        if (rank == 0) {
            std::string flipped = bytes;
            flipped[at] = static_cast<char>(flipped[at] ^ (1 << bit));
            std::ofstream(damaged, std::ios::binary | std::ios::trunc) << flipped;
        }
        MPI_Barrier(comm);
        std::string message = "(accepted)";
        try {
            (void)io::read_checkpoint(damaged, comm);
        } catch (const io::CaseError& e) {
            message = e.what();
        }
        INFO("dataset " << d.name << ", byte " << at << ", bit " << bit);
        CHECK_THAT(message, Contains("'" + d.name + "'") && Contains("checksum"));
        refused += message != "(accepted)";
        MPI_Barrier(comm);
    }
    CHECK(with_data >= 20);
    CHECK(refused == with_data);
}
