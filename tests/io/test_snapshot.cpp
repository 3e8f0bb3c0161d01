// Snapshots (issue #4): a collective snapshot holds every particle exactly once in global id
// order with the values the ranks hold, and every live contact once; the id ordering works for
// any spread of keys; every in_snapshot field of the particle registry is a dataset with its unit
// and an XDMF attribute; the XDMF text lists the frames; series.h5 tables grow and resume.
#include "drivers/measures.hpp"
#include "drivers/observer.hpp"
#include "drivers/simulation.hpp"
#include "io/hdf5_common.hpp"
#include "io/hdf5_series.hpp"
#include "io/particle_columns.hpp"
#include "io/snapshot.hpp"
#include "io/snapshot_order.hpp"
#include "io/xdmf.hpp"
#include "parallel/comm.hpp"
#include "tests/io/temp_dir.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

using namespace wetdem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {

/// The whole dataset `name` of a file opened serially, as T (empty when unreadable).
template <class T>
std::vector<T> read_all(hid_t file, const std::string& name, hid_t memory_type)
{
    const std::vector<hsize_t> shape = io::h5::dataset_shape(file, name);
    if (shape.empty()) return {};
    hsize_t n = 1;
    for (const hsize_t d : shape) n *= d;
    std::vector<T> out(n);
    io::h5::Handle d(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (n > 0 && H5Dread(d.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) return {};
    return out;
}

std::size_t count_of(const std::string& text, const std::string& what)
{
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

/// The "units" attribute of dataset `name` (nothing when it has none or cannot be opened).
std::optional<std::string> units_of(hid_t file, const std::string& name)
{
    if (!io::h5::exists(file, name)) return std::nullopt;
    io::h5::Handle d(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
    return io::h5::read_string_attribute(d.get(), "units");
}

/// The names of the datasets of group `name`.
std::vector<std::string> datasets_of(hid_t file, const std::string& name)
{
    io::h5::Handle g(H5Gopen2(file, name.c_str(), H5P_DEFAULT), H5Gclose);
    H5G_info_t info{};
    if (H5Gget_info(g.get(), &info) < 0) return {};
    std::vector<std::string> out;
    for (hsize_t k = 0; k < info.nlinks; ++k) {
        char text[256];
        H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, k, text, sizeof text, H5P_DEFAULT);
        out.emplace_back(text);
    }
    return out;
}

std::size_t count_snapshot_fields()
{
    std::size_t n = 0;
    const ParticleStore no_particles;
    no_particles.for_each_field(in_snapshot, [&n](const FieldInfo& f, const auto&) { n += (f.policies & with_species_only) == 0; });
    return n;  // a run without [[species]] tables writes no species field
}

}  // namespace

TEST_CASE("A collective snapshot holds every particle exactly once, in id order, and each live contact once", "[io][mpi]")
{
    const MPI_Comm comm = MPI_COMM_WORLD;
    const int rank = parallel::rank(comm);
    const auto dir = test::TempDir::shared(comm);
    const auto spec = testing::sheared_box_spec(true);
    drivers::Simulation sim(spec, testing::sheared_particles(spec), comm);
    for (int k = 0; k < 150; ++k) sim.advance();

    io::SnapshotSeries series(comm, dir.path());
    const io::SnapshotInfo info{sim.step(), sim.time(), sim.dt(), sim.wall_angle(), "# the case\n", {}, {}};
    const drivers::Observer observer(sim);
    const io::SnapshotDerived derived = drivers::Observer::snapshot_derived(observer.particle_flow(sim));
    series.write(7, sim.particles(), derived, snapshot_contacts(sim), info);
    CHECK(io::h5::last_write_was_collective());  // MPI-IO collective, not funnelled through one rank
    const testing::RunState state = testing::gather_state(sim);
    const physics::LiquidTally liquid = total_liquid(sim);
    const auto n_alive = parallel::allreduce(static_cast<long>(io::detached(sim.checkpoint_state()).contacts.size()), parallel::Op::Sum, comm);
    const auto n_touching = parallel::allreduce(static_cast<long>(touching_contacts(sim).size()), parallel::Op::Sum, comm);

    if (rank == 0) {
        const std::string path = dir.file("snapshot_000007.h5");
        REQUIRE(std::filesystem::exists(path));
        io::h5::H5Status status;
        io::h5::Handle file = io::h5::open_serial_file(path, false, status);
        REQUIRE(file.valid());
        const hid_t f = file.get();
        CHECK(io::h5::read_string_attribute(f, "creator") == std::optional<std::string>("wetdem"));
        CHECK(io::h5::read_int_attribute(f, "step") == std::optional<std::int64_t>(150));
        CHECK(io::h5::read_int_attribute(f, "ranks") == std::optional<std::int64_t>(parallel::size(comm)));
        CHECK(io::h5::read_string_attribute(f, "case_text") == std::optional<std::string>("# the case\n"));
        CHECK(io::h5::read_uint_attribute(f, "particles") == std::optional<std::uint64_t>(560));

        // every particle once, ascending, with the position its owner holds (bit for bit)
        const auto ids = read_all<std::int64_t>(f, "particles/id", H5T_NATIVE_INT64);
        const auto x = read_all<double>(f, "particles/position", H5T_NATIVE_DOUBLE);
        const auto vertex = read_all<std::int64_t>(f, "particles/vertex", H5T_NATIVE_INT64);
        const auto film = read_all<double>(f, "particles/film", H5T_NATIVE_DOUBLE);
        const auto per_particle = read_all<double>(f, "particles/liquid", H5T_NATIVE_DOUBLE);
        REQUIRE(ids.size() == 560);
        REQUIRE(x.size() == 3 * 560);
        REQUIRE(state.particles.size() == 560);
        long out_of_place = 0, wrong_value = 0;
        for (std::size_t k = 0; k < 560; ++k) {
            out_of_place += static_cast<GlobalId>(ids[k]) != state.particles[k].gid || vertex[k] != static_cast<std::int64_t>(k);
            wrong_value += std::memcmp(&x[3 * k], state.particles[k].x.data(), 3 * sizeof(double)) != 0 ||
                           std::memcmp(&film[k], &state.particles[k].film, sizeof(double)) != 0;
        }
        CHECK(out_of_place == 0);
        CHECK(wrong_value == 0);
        double sum = 0.0;
        for (const double l : per_particle) sum += l;
        CHECK_THAT(sum, WithinRel(liquid.total(), 1e-12));  // film + shares: all the liquid

        // every live contact once: sorted, canonical, as many as the ranks hold
        const auto pairs = read_all<std::int64_t>(f, "contacts/ids", H5T_NATIVE_INT64);
        const auto volume = read_all<double>(f, "contacts/bridge_volume", H5T_NATIVE_DOUBLE);
        const auto overlap = read_all<double>(f, "contacts/overlap", H5T_NATIVE_DOUBLE);
        const auto normal = read_all<double>(f, "contacts/normal_force", H5T_NATIVE_DOUBLE);
        CHECK(static_cast<long>(pairs.size()) == 2 * n_alive);
        REQUIRE(volume.size() == pairs.size() / 2);
        long unordered = 0, bridges = 0, touching = 0, pushing = 0;
        for (std::size_t k = 0; k < volume.size(); ++k) {
            unordered += !(pairs[2 * k] < pairs[2 * k + 1]);
            if (k > 0) unordered += !(std::make_pair(pairs[2 * k - 2], pairs[2 * k - 1]) < std::make_pair(pairs[2 * k], pairs[2 * k + 1]));
            bridges += volume[k] > 0.0;
            touching += overlap[k] > 0.0;
            pushing += overlap[k] > 0.0 && normal[k] != 0.0;
        }
        CHECK(unordered == 0);
        CHECK(bridges == liquid.bridge_count);
        CHECK(bridges > 0);
        CHECK(touching == n_touching);
        CHECK(pushing == touching);

        // the XDMF file lists it
        const std::string xdmf = test::read_text_file(dir.file("snapshots.xmf"));
        CHECK_THAT(xdmf, Contains("snapshot_000007.h5:/particles/position"));
        CHECK_THAT(xdmf, Contains("NumberOfElements=\"560\""));

        // every in_snapshot field of the registry: a dataset of one row per particle with the
        // field's unit (none for ids), and in the XDMF text
        const ParticleStore no_particles;
        no_particles.for_each_field(in_snapshot, [&](const FieldInfo& field, const auto& column) {
            using T = typename std::decay_t<decltype(column)>::value_type;
            const std::string name = std::string("particles/") + field.name;
            if ((field.policies & with_species_only) != 0) {  // only in runs with [[species]] tables
                CHECK(!io::h5::exists(f, name));
                CHECK_THAT(xdmf, !Contains("snapshot_000007.h5:/" + name + "<"));
                return;
            }
            INFO("in_snapshot field " << field.name);
            if constexpr (io::is_plain_field<T>) {
                std::vector<hsize_t> shape{560};
                for (const hsize_t d : io::row_shape(column)) shape.push_back(d);
                CHECK(io::h5::dataset_shape(f, name) == shape);
            }
            const std::string unit = field.unit;
            CHECK(units_of(f, name) == (unit.empty() ? std::nullopt : std::optional<std::string>(unit)));
            CHECK_THAT(xdmf, Contains("snapshot_000007.h5:/" + name + "<"));
        });
        // and every per-particle dataset (but the Polyvertex connectivity) is in the XDMF text
        for (const std::string& name : datasets_of(f, "particles")) {
            INFO("dataset particles/" << name);
            if (name != "vertex") CHECK_THAT(xdmf, Contains("snapshot_000007.h5:/particles/" + name + "<"));
        }
    }
}

TEST_CASE("A KeyOrder moves columns of several values per record into the global order, equal keys by rank and index",
          "[io][mpi]")
{
    const MPI_Comm comm = MPI_COMM_WORLD;
    const int rank = parallel::rank(comm);
    // every rank holds keys 0..39 (major k % 10, minor k / 10) in a scrambled order: each key
    // appears once per rank, so equal keys must come in rank order, then by index
    std::vector<io::OrderKey> keys;
    std::vector<double> values;  // three per record: major, minor, rank
    for (int j = 0; j < 40; ++j) {
        const int k = (j * 17 + 5 * rank) % 40;
        keys.push_back({static_cast<std::uint64_t>(k % 10), static_cast<std::uint64_t>(k / 10)});
        values.insert(values.end(), {static_cast<double>(k % 10), static_cast<double>(k / 10), static_cast<double>(rank)});
    }
    const io::KeyOrder order(keys, comm);
    const std::vector<double> sorted = order.apply(values, 3);
    REQUIRE(sorted.size() == 3 * order.block().count);
    CHECK(static_cast<int>(order.block().total) == 40 * parallel::size(comm));
    CHECK_THROWS_AS(order.apply(values, 2), std::invalid_argument);
    CHECK_THROWS_AS(order.apply(values.data(), values.size() - 3, 3), std::invalid_argument);

    std::vector<std::byte> bytes(sorted.size() * sizeof(double));
    if (!sorted.empty()) std::memcpy(bytes.data(), sorted.data(), bytes.size());
    const auto all = parallel::gather_bytes(bytes, 0, comm);
    if (rank == 0) {
        std::vector<double> global(all.size() / sizeof(double));
        std::memcpy(global.data(), all.data(), all.size());
        REQUIRE(global.size() == 3 * 40 * static_cast<std::size_t>(parallel::size(comm)));
        long out_of_order = 0;
        for (std::size_t r = 1; r < global.size() / 3; ++r) {
            const double* a = &global[3 * (r - 1)];
            const double* b = &global[3 * r];
            out_of_order += !(std::lexicographical_compare(a, a + 3, b, b + 3));  // strictly increasing (major, minor, rank)
        }
        CHECK(out_of_order == 0);
        CHECK(global[0] == 0.0);
        CHECK(global[global.size() - 3] == 9.0);
    }
}

TEST_CASE("Ordering by key gives each rank a contiguous piece of the global order", "[io][mpi]")
{
    const MPI_Comm comm = MPI_COMM_WORLD;
    const int rank = parallel::rank(comm), n_ranks = parallel::size(comm);
    struct Rec {
        std::uint64_t major, minor;
        int from;
    };
    // keys spread unevenly: many small ones, a few huge ones, and repeated majors
    std::vector<Rec> mine;
    for (int k = 0; k < 50 + 13 * rank; ++k)
        mine.push_back({static_cast<std::uint64_t>((k * 7919 + rank * 104729) % 1000), static_cast<std::uint64_t>(rank * 1000 + k), rank});
    mine.push_back({~0ULL - static_cast<std::uint64_t>(rank), 0, rank});
    const long n_total = parallel::allreduce(static_cast<long>(mine.size()), parallel::Op::Sum, comm);

    std::vector<io::OrderKey> keys;
    for (const Rec& r : mine) keys.push_back({r.major, r.minor});
    const io::KeyOrder order(keys, comm);
    const io::h5::RowBlock block = order.block();
    const std::vector<Rec> sorted = order.apply(mine);
    CHECK(block.count == sorted.size());
    CHECK(static_cast<long>(block.total) == n_total);

    std::vector<std::byte> bytes(sorted.size() * sizeof(Rec));
    if (!sorted.empty()) std::memcpy(bytes.data(), sorted.data(), bytes.size());
    const auto all = parallel::gather_bytes(bytes, 0, comm);
    // each rank's first row is the number of rows on the ranks before it
    std::vector<unsigned long long> offsets(static_cast<std::size_t>(n_ranks), 0), counts(static_cast<std::size_t>(n_ranks), 0);
    offsets[static_cast<std::size_t>(rank)] = block.offset;
    counts[static_cast<std::size_t>(rank)] = block.count;
    parallel::allreduce(offsets, parallel::Op::Sum, comm);
    parallel::allreduce(counts, parallel::Op::Sum, comm);
    if (rank == 0) {
        std::vector<Rec> global(all.size() / sizeof(Rec));
        std::memcpy(global.data(), all.data(), all.size());
        CHECK(static_cast<long>(global.size()) == n_total);
        long unsorted = 0;
        for (std::size_t k = 1; k < global.size(); ++k)
            unsorted += !(io::OrderKey{global[k - 1].major, global[k - 1].minor} < io::OrderKey{global[k].major, global[k].minor});
        CHECK(unsorted == 0);
        unsigned long long running = 0;
        for (int r = 0; r < n_ranks; ++r) {
            CHECK(offsets[static_cast<std::size_t>(r)] == running);
            running += counts[static_cast<std::size_t>(r)];
        }
        CHECK(global.back().major == ~0ULL);
    }
}

TEST_CASE("The XDMF text is a temporal collection of Polyvertex grids, one per snapshot", "[io]")
{
    const std::vector<io::XdmfFrame> frames{{"snapshot_000000.h5", 0, 0.0, 12}, {"snapshot_000001.h5", 4000, 0.01, 12}};
    const std::string x = io::xdmf_text(frames);
    CHECK_THAT(x, Contains("<Xdmf Version=\"3.0\">"));
    CHECK_THAT(x, Contains("CollectionType=\"Temporal\""));
    CHECK(count_of(x, "TopologyType=\"Polyvertex\"") == 2);
    CHECK(count_of(x, "<Time Value=") == 2);
    CHECK_THAT(x, Contains("<Time Value=\"0.01\"/>"));
    // the in_snapshot fields but the position (the geometry) and the derived liquid, bridges,
    // flow velocity, flow speed and granular temperature
    CHECK(count_of(x, "Center=\"Node\"") == 2 * (count_snapshot_fields() - 1 + 5));
    CHECK_THAT(x, Contains("snapshot_000001.h5:/particles/granular_temperature"));
    CHECK_THAT(x, Contains("snapshot_000001.h5:/particles/velocity"));

    const test::TempDir dir;
    CHECK(io::write_xdmf(dir.file("s.xmf"), frames).empty());
    CHECK(test::read_text_file(dir.file("s.xmf")) == x);
    CHECK_FALSE(std::filesystem::exists(dir.file("s.xmf.tmp")));
    CHECK_THAT(io::write_xdmf(dir.file("no/such/dir/s.xmf"), frames), Contains("cannot write"));
}

TEST_CASE("series.h5 tables grow by a row at a time and resume after a restart", "[io]")
{
    const test::TempDir dir;
    const std::string path = dir.file("series.h5");
    {
        io::Hdf5Table t(MPI_COMM_SELF, path, "series", {"time", "energy"}, io::Hdf5Table::Mode::NewFile);
        io::Hdf5Table h(MPI_COMM_SELF, path, "hist", {"time", "bin0"}, io::Hdf5Table::Mode::AddTable);
        for (int k = 0; k < 3; ++k) {
            t.write_row({double(k), 10.0 + k});
            h.write_row({double(k), 1.0});
        }
        CHECK(t.rows() == 3);
    }
    {
        // resumed at t = 1: the row of t = 2 (written after the checkpoint) goes
        io::Hdf5Table t(MPI_COMM_SELF, path, "series", {"time", "energy"}, io::Hdf5Table::Mode::Resume, 1.0);
        CHECK(t.rows() == 2);
        t.write_row({2.0, 42.0});
    }
    io::h5::H5Status status;
    io::h5::Handle file = io::h5::open_serial_file(path, false, status);
    REQUIRE(file.valid());
    CHECK(read_all<double>(file.get(), "series/time", H5T_NATIVE_DOUBLE) == std::vector<double>{0.0, 1.0, 2.0});
    CHECK(read_all<double>(file.get(), "series/energy", H5T_NATIVE_DOUBLE) == std::vector<double>{10.0, 11.0, 42.0});
    CHECK(read_all<double>(file.get(), "hist/bin0", H5T_NATIVE_DOUBLE).size() == 3);
    CHECK(io::h5::read_string_attribute(file.get(), "series/time") == std::nullopt);
    io::h5::Handle g = io::h5::open_group(file.get(), "series", status);
    CHECK(io::h5::read_string_attribute(g.get(), "columns") == std::optional<std::string>("time,energy"));
}
