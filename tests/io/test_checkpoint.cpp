// Checkpoint/restart (issue #4): a run stopped half way, written to a checkpoint file and resumed
// from it continues bit for bit like the run that never stopped, on the same and on a different
// number of ranks, live contacts and liquid bridges included; bad files are refused on every
// rank with one clear message; the rotation keeps the newest two; the stop flag reaches every rank.
#include "drivers/measures.hpp"
#include "drivers/simulation.hpp"
#include "io/case_file.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_common.hpp"
#include "parallel/comm.hpp"
#include "tests/io/temp_dir.hpp"
#include "tests/support/sim_state.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>

using namespace wetdem;
using Catch::Matchers::Contains;

namespace {

constexpr long k_steps = 600;  // 2 x 300 steps of the wet sheared box (several rebuilds and migrations)

struct Counts {
    long touching = 0, bridges = 0;
};

/// Touching contacts and liquid bridges over all ranks, each once.
Counts live_counts(const drivers::Simulation& sim)
{
    const io::CheckpointState s = io::detached(sim.checkpoint_state());  // its contacts as records
    std::vector<long> c{0, 0};
    for (const auto& r : s.contacts) {
        c[0] += r.history.touching;
        c[1] += r.history.wet;
    }
    parallel::allreduce(c, parallel::Op::Sum, sim.comm());
    return {c[0], c[1]};
}

bool same_bits(const void* a, const void* b, std::size_t n) { return std::memcmp(a, b, n) == 0; }
bool same(const Vec3& a, const Vec3& b) { return same_bits(a.data(), b.data(), 3 * sizeof(double)); }
bool same(const ContactHistory& a, const ContactHistory& b)
{
    return same(a.tangential_spring, b.tangential_spring) && same(a.rolling_spring, b.rolling_spring) &&
           same_bits(&a.share_first, &b.share_first, sizeof(double)) && same_bits(&a.share_second, &b.share_second, sizeof(double)) &&
           a.touching == b.touching && a.wet == b.wet && a.formed_dry == b.formed_dry;
}

/// Every value of two checkpoints read with the same number of ranks (same slabs), bit for bit;
/// returns a description of the first difference, "" when there is none.
std::string compare_checkpoints(const io::CheckpointState& a, const io::CheckpointState& b)
{
    if (a.step != b.step || a.total_particles != b.total_particles || a.total_contacts != b.total_contacts) return "counts or step";
    if (!same_bits(&a.liquid_initial, &b.liquid_initial, sizeof(double))) return "liquid_initial";
    const auto& p = a.particles;
    const auto& q = b.particles;
    if (p.size() != q.size() || a.contacts.size() != b.contacts.size()) return "slab sizes";
    for (std::size_t i = 0; i < p.size(); ++i) {
        const std::string at = "particle " + std::to_string(p.gid[i]) + ": ";
        if (p.gid[i] != q.gid[i]) return at + "id";
        if (!same(p.x[i], q.x[i]) || !same(p.v[i], q.v[i]) || !same(p.omega[i], q.omega[i])) return at + "x, v or omega";
        if (!same(p.force[i], q.force[i]) || !same(p.torque[i], q.torque[i])) return at + "force or torque";
        if (!same(p.x_at_build[i], q.x_at_build[i])) return at + "x_at_build";
        if (!same_bits(&p.film[i], &q.film[i], sizeof(double)) || p.radius[i] != q.radius[i] || p.mass[i] != q.mass[i] ||
            p.inertia[i] != q.inertia[i])
            return at + "film, radius, mass or inertia";
    }
    if (a.wall_contacts.size() != b.wall_contacts.size()) return "wall contacts of the slab";
    for (std::size_t k = 0; k < a.wall_contacts.size(); ++k) {
        const WallHistoryRecord &x = a.wall_contacts[k], &y = b.wall_contacts[k];
        if (x.particle != y.particle || x.wall != y.wall || !same(x.history, y.history))
            return "particle " + std::to_string(x.particle) + ": wall history " + std::to_string(x.wall);
    }
    for (std::size_t k = 0; k < a.contacts.size(); ++k)
        if (a.contacts[k].first != b.contacts[k].first || a.contacts[k].second != b.contacts[k].second ||
            !same(a.contacts[k].history, b.contacts[k].history))
            return "contact " + std::to_string(a.contacts[k].first) + "-" + std::to_string(a.contacts[k].second);
    return "";
}

/// The first rank to see a difference makes every rank see it.
std::string agree_on(std::string mine, MPI_Comm comm)
{
    const int me = parallel::rank(comm), n = parallel::size(comm);
    const int first = parallel::allreduce(mine.empty() ? n : me, parallel::Op::Min, comm);
    if (first == n) return "";
    parallel::broadcast(mine, first, comm);
    return mine;
}

/// A sub-communicator of the first `n` ranks of comm (MPI_COMM_NULL on the others).
MPI_Comm first_ranks(MPI_Comm comm, int n)
{
    MPI_Comm sub = MPI_COMM_NULL;
    const int me = parallel::rank(comm);
    MPI_Comm_split(comm, me < n ? 0 : MPI_UNDEFINED, me, &sub);
    return sub;
}

io::CheckpointState with_case(io::CheckpointState s, const io::SimulationSpec& spec)
{
    s.case_text = spec.case_text;
    return s;
}

}  // namespace

TEST_CASE("A restart continues bit for bit, live contacts and liquid bridges included", "[io][mpi]")
{
    const MPI_Comm comm = MPI_COMM_WORLD;
    const auto dir = test::TempDir::shared(comm);
    const auto spec = testing::sheared_box_spec(true);
    const auto particles = testing::sheared_particles(spec);

    // the run that never stops, with its checkpoint at the end
    drivers::Simulation straight(spec, particles, comm);
    for (long k = 0; k < k_steps; ++k) straight.advance();
    const testing::RunState reference = testing::gather_state(straight);
    io::write_checkpoint(dir.file("straight_end.h5"), straight.checkpoint_state(), comm);

    // half of it, a checkpoint file, a new simulation from the file, the other half
    {
        drivers::Simulation first_half(spec, particles, comm);
        for (long k = 0; k < k_steps / 2; ++k) first_half.advance();
        const Counts live = live_counts(first_half);
        CHECK(live.touching > 0);  // the checkpoint catches springs ...
        CHECK(live.bridges > 0);   // ... and bridges in the middle of their life
        io::write_checkpoint(dir.file("half.h5"), first_half.checkpoint_state(), comm);
    }
    const io::CheckpointState half = io::read_checkpoint(dir.file("half.h5"), comm);
    CHECK(half.step == k_steps / 2);
    CHECK(half.total_particles == 560);
    drivers::Simulation resumed(spec, half, comm);
    CHECK(resumed.step() == k_steps / 2);
    for (long k = k_steps / 2; k < k_steps; ++k) resumed.advance();
    const testing::RunState state = testing::gather_state(resumed);
    io::write_checkpoint(dir.file("resumed_end.h5"), resumed.checkpoint_state(), comm);

    if (parallel::rank(comm) == 0) {
        REQUIRE(state.particles.size() == reference.particles.size());
        CHECK(testing::first_particle_difference(state, reference) == -1);
        CHECK(testing::first_contact_difference(state, reference) == -1);
        CHECK(state.contacts.size() == reference.contacts.size());
    }
    CHECK(std::abs(liquid_drift(resumed)) < 1e-12);
    CHECK(liquid_drift(resumed) == liquid_drift(straight));

    // the checkpoint contents too
    const io::CheckpointState a = io::read_checkpoint(dir.file("straight_end.h5"), comm);
    const io::CheckpointState b = io::read_checkpoint(dir.file("resumed_end.h5"), comm);
    CHECK(agree_on(compare_checkpoints(a, b), comm) == "");
}

TEST_CASE("A checkpoint written on 2 ranks resumes on all ranks of the test (3: 2 -> 3) bit for bit", "[io][mpi]")
{
    const MPI_Comm world = MPI_COMM_WORLD;
    const int n_world = parallel::size(world);
    const auto dir = test::TempDir::shared(world);
    const auto spec = testing::sheared_box_spec(true);
    const auto particles = testing::sheared_particles(spec);

    // the first half on (at most) 2 ranks
    MPI_Comm writers = first_ranks(world, std::min(2, n_world));
    if (writers != MPI_COMM_NULL) {
        drivers::Simulation first_half(spec, particles, writers);
        for (long k = 0; k < k_steps / 2; ++k) first_half.advance();
        io::write_checkpoint(dir.file("half.h5"), first_half.checkpoint_state(), writers);
        MPI_Comm_free(&writers);
    }
    MPI_Barrier(world);

    // the second half on every rank, against the whole run on every rank
    const io::CheckpointState half = io::read_checkpoint(dir.file("half.h5"), world);
    CHECK(half.written_by_ranks == std::min(2, n_world));
    drivers::Simulation resumed(spec, half, world);
    for (long k = k_steps / 2; k < k_steps; ++k) resumed.advance();
    const testing::RunState state = testing::gather_state(resumed);
    const double drift = liquid_drift(resumed);

    drivers::Simulation straight(spec, particles, world);
    for (long k = 0; k < k_steps; ++k) straight.advance();
    const testing::RunState reference = testing::gather_state(straight);
    // gather_state sorts by id; the same number and the same ids mean the same particles
    if (parallel::rank(world) == 0) {
        REQUIRE(state.particles.size() == 560);
        REQUIRE(reference.particles.size() == 560);
        bool same_ids = true;
        for (std::size_t k = 0; k < 560; ++k) same_ids = same_ids && state.particles[k].gid == reference.particles[k].gid;
        CHECK(same_ids);
        CHECK(testing::first_particle_difference(state, reference) == -1);  // bit for bit: the physics is
        CHECK(testing::first_contact_difference(state, reference) == -1);   // decomposition-independent
    }
    CHECK(std::abs(drift) < 1e-12);
}

TEST_CASE("Bad files given as checkpoints are refused on every rank with one clear line", "[io][mpi]")
{
    const MPI_Comm comm = MPI_COMM_WORLD;
    const int rank = parallel::rank(comm);
    const auto dir = test::TempDir::shared(comm);
    auto spec = testing::sheared_box_spec(false);
    spec.case_text = "# a case\n";
    drivers::Simulation sim(spec, testing::sheared_particles(spec), comm);
    sim.advance();
    const std::string good = dir.file("good.h5");
    io::write_checkpoint(good, with_case(sim.checkpoint_state(), spec), comm);
    CHECK_NOTHROW(io::read_checkpoint(good, comm));

    // the bad files, made by rank 0
    const std::string truncated = dir.file("truncated.h5"), foreign = dir.file("foreign.h5"), text = dir.file("notes.txt");
    const std::string version = dir.file("version.h5"), damaged = dir.file("damaged.h5"), missing = dir.file("missing.h5");
    if (rank == 0) {
        namespace fs = std::filesystem;
        const std::string bytes = test::read_text_file(good);
        std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
        std::ofstream(text, std::ios::binary) << "id,x,y,z\n1,0,0,0\n";
        io::h5::H5Status st;
        {
            io::h5::Handle f = io::h5::create_serial_file(foreign, st);
            io::h5::write_attribute(f.get(), "creator", std::string("someone else"), st);
        }
        fs::copy_file(good, version);
        {
            io::h5::Handle f = io::h5::open_serial_file(version, true, st);
            io::h5::write_attribute(f.get(), "format_version", std::int64_t{99}, st);
        }
        // one changed byte in the middle of the largest dataset's data: only the checksum can tell
        std::string flipped = bytes;
        const std::size_t at = bytes.size() / 3;
        flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
        std::ofstream(damaged, std::ios::binary) << flipped;
        fs::copy_file(good, missing);
        {
            io::h5::Handle f = io::h5::open_serial_file(missing, true, st);
            H5Ldelete(f.get(), "contacts/flags", H5P_DEFAULT);
        }
        CHECK(st.ok());
    }
    MPI_Barrier(comm);

    auto message_of = [&](const std::string& path) {
        try {
            (void)io::read_checkpoint(path, comm);
        } catch (const io::CaseError& e) {
            return std::string(e.what());
        }
        return std::string("(accepted)");
    };
    CHECK_THAT(message_of(truncated), Contains("checkpoint '" + truncated + "'") && Contains("truncated or damaged"));
    CHECK_THAT(message_of(foreign), Contains("not one written by wetdem"));
    CHECK_THAT(message_of(text), Contains("not an HDF5 file"));
    CHECK_THAT(message_of(version), Contains("format version 99") && Contains("reads version 1"));
    CHECK_THAT(message_of(damaged), Contains("damaged"));
    CHECK_THAT(message_of(missing), Contains("contacts/flags"));
    CHECK_THAT(message_of(dir.file("absent.h5")), Contains("no such file"));
    // every message is one line
    for (const std::string& path : {truncated, foreign, text, version, damaged, missing})
        CHECK(message_of(path).find('\n') == std::string::npos);
}

TEST_CASE("Checkpoints with self-consistent checksums but values that make no sense are refused, the culprit named",
          "[io][mpi]")
{
    // write_checkpoint() checksums whatever state it is given: each edit below passes the checksums
    // and only the checks of the values can refuse it (the classes found by tests/fuzz/fuzz_inputs.py)
    const MPI_Comm comm = MPI_COMM_WORLD;
    const int rank = parallel::rank(comm);
    const auto dir = test::TempDir::shared(comm);
    auto spec = testing::sheared_box_spec(true);
    spec.case_text = "# a case\n";
    drivers::Simulation sim(spec, testing::sheared_particles(spec), comm);
    for (int k = 0; k < 20; ++k) sim.advance();
    const io::CheckpointState good = with_case(io::detached(sim.checkpoint_state()), spec);
    const bool has_contacts = parallel::allreduce(static_cast<long>(good.contacts.size()), parallel::Op::Sum, comm) > 0;
    REQUIRE(has_contacts);
    const int edit_rank = parallel::allreduce(good.particles.size() >= 2 ? rank : parallel::size(comm), parallel::Op::Min, comm);
    const int contact_rank = parallel::allreduce(good.contacts.empty() ? parallel::size(comm) : rank, parallel::Op::Min, comm);

    auto message_after = [&](const std::string& name, auto&& edit) {
        io::CheckpointState s = good;
        edit(s);
        const std::string path = dir.file(name + ".h5");
        io::write_checkpoint(path, s, comm);
        try {
            (void)io::read_checkpoint(path, comm);
        } catch (const io::CaseError& e) {
            return std::string(e.what());
        }
        return std::string("(accepted)");
    };
    const std::string first_id = std::to_string(parallel::allreduce(
        rank == edit_rank ? static_cast<unsigned long long>(good.particles.gid[0]) : 0ULL, parallel::Op::Max, comm));
    CHECK_THAT(message_after("nan_velocity", [&](io::CheckpointState& s) {
                   if (rank == edit_rank) s.particles.v[0][1] = std::nan("");
               }),
               Contains("particle " + first_id + " ") && Contains("a non-finite velocity"));
    CHECK_THAT(message_after("negative_film", [&](io::CheckpointState& s) {
                   if (rank == edit_rank) s.particles.film[0] = -1e-12;
               }),
               Contains("particle " + first_id + " ") && Contains("film = -1e-12, not >= 0"));
    CHECK_THAT(message_after("duplicate_id", [&](io::CheckpointState& s) {
                   if (rank == edit_rank) s.particles.gid[1] = s.particles.gid[0];
               }),
               Contains("particle ids are not strictly ascending"));
    CHECK_THAT(message_after("repeated_contact", [&](io::CheckpointState& s) {
                   if (rank == contact_rank) s.contacts.push_back(s.contacts.front());
               }),
               Contains("not in ascending order"));
    CHECK_THAT(message_after("negative_share", [&](io::CheckpointState& s) {
                   if (rank == contact_rank) s.contacts.front().history.share_first = -1.0;
               }),
               Contains("bridge share that is negative or not finite"));
    CHECK_THAT(message_after("negative_step", [](io::CheckpointState& s) { s.step = -3; }), Contains("'step' is negative"));
    CHECK_THAT(message_after("nan_liquid", [](io::CheckpointState& s) { s.liquid_initial = std::nan(""); }),
               Contains("'liquid_initial'"));
    CHECK_THAT(message_after("unchanged", [](io::CheckpointState&) {}), Contains("(accepted)"));
}

TEST_CASE("The checkpoint series keeps the newest two and never a half-written file", "[io][mpi]")
{
    const MPI_Comm comm = MPI_COMM_WORLD;
    const auto dir = test::TempDir::shared(comm);
    const auto spec = testing::sheared_box_spec(false);
    drivers::Simulation sim(spec, testing::sheared_particles(spec), comm);
    io::CheckpointSeries series(comm, dir.path());
    std::vector<std::string> paths;
    for (int k = 0; k < 3; ++k) {
        sim.advance();
        paths.push_back(series.write(sim.checkpoint_state()));
    }
    MPI_Barrier(comm);
    namespace fs = std::filesystem;
    CHECK(paths[2] == dir.file("checkpoint_0000000003.h5"));
    CHECK_FALSE(fs::exists(paths[0]));
    CHECK(fs::exists(paths[1]));
    CHECK(fs::exists(paths[2]));
    CHECK_FALSE(fs::exists(paths[2] + ".tmp"));

    // a restart adopts the older files of its run, and leaves those past its step alone
    io::CheckpointSeries resumed(comm, dir.path(), 1, 2);  // keep 1, resumed at step 2
    sim.advance();
    sim.advance();
    const std::string newest = resumed.write(sim.checkpoint_state());  // step 5
    MPI_Barrier(comm);
    CHECK(newest == dir.file("checkpoint_0000000005.h5"));
    CHECK_FALSE(fs::exists(paths[1]));  // step 2 <= the resume step: adopted, then rotated out
    CHECK(fs::exists(paths[2]));        // step 3 > the resume step: not this run's, left alone
    CHECK(fs::exists(newest));
}

TEST_CASE("A checkpoint carries every history member", "[io]")
{
    // a member added to ContactHistory must be added to the checkpoint (its fields follow
    // core/particle_fields.hpp, see tests/core/test_particle_store.cpp)
    CHECK(sizeof(ContactHistory) == 8 * sizeof(double) + 8);  // 2 Vec3, 2 shares, 3 flags + padding
}

TEST_CASE("A stop flag raised on one rank stops every rank after the same step", "[io][mpi]")
{
    const MPI_Comm comm = MPI_COMM_WORLD;
    const auto spec = testing::sheared_box_spec(false);
    drivers::Simulation sim(spec, testing::sheared_particles(spec), comm);
    volatile std::sig_atomic_t flag = 0;
    sim.watch_stop_flag(&flag);
    sim.advance();
    CHECK(sim.stop_signal() == 0);
    if (parallel::rank(comm) == parallel::size(comm) - 1) flag = SIGTERM;
    sim.advance();
    CHECK(sim.stop_signal() == SIGTERM);
    sim.watch_stop_flag(nullptr);
    sim.advance();
    CHECK(sim.stop_signal() == 0);
}

TEST_CASE("The case of a checkpoint comes back with its overrides, and --set on top", "[io]")
{
    io::CheckpointState state;
    // a CSV-sourced case whose CSV file is not where the checkpoint is read: not needed any more
    state.case_text = "scenario = \"drum\"\n[init]\nsource = \"csv\"\ncsv_file = \"gone.csv\"\n[drum]\nrpm = 30.0\n"
                      "# --set drum.rpm=35\n";
    state.case_dir = "/nowhere";
    state.overrides = {"drum.rpm=35", "time.dt=2e-6"};
    const io::SimulationSpec spec = io::case_from_checkpoint(state, "ck.h5", {"output.checkpoint_interval=500"});
    CHECK(spec.drum.rpm == 35.0);
    CHECK(spec.time.dt == 2e-6);
    CHECK(spec.output.checkpoint_interval == 500);
    CHECK(spec.case_dir == "/nowhere");
    CHECK(spec.case_text == state.case_text + "# --set output.checkpoint_interval=500\n");

    CHECK_THROWS_WITH(io::case_from_checkpoint(state, "ck.h5", {"drum.rmp=3"}), Contains("drum.rmp") && Contains("--set"));
    state.case_text += "[bogus]\nkey = 1\n";
    CHECK_THROWS_WITH(io::case_from_checkpoint(state, "ck.h5", {}), Contains("checkpoint 'ck.h5' (its case text)") && Contains("bogus"));
}

TEST_CASE("At a restart only the keys of the allow-list may change; the others are refused naming the key", "[io]")
{
    io::CheckpointState state;
    state.case_text = "scenario = \"drum\"\n[liquid]\nenabled = true\n";
    state.overrides = {"liquid.beta=0.3"};  // the run's own --set lines are its case, not a change
    // every safe key is accepted (with a value valid for it)
    const std::vector<std::string> safe = {"time.end_time=3",        "time.output_interval=0.02", "output.progress_interval=1",
                                           "output.snapshot_interval=0", "output.checkpoint_interval=100",
                                           "observables.map_interval=0.01", "observables.angle_window=0.5",
                                           "parallel.audit_interval=10", "parallel.rebalance_threshold=1.5",
                                           "parallel.force_rebalance_step=7"};
    CHECK(safe.size() == io::restart_safe_keys().size());
    const io::SimulationSpec spec = io::case_from_checkpoint(state, "ck.h5", safe);
    CHECK(spec.time.end_time == 3.0);
    CHECK(spec.parallel.audit_interval == 10);
    CHECK(spec.liquid.beta == 0.3);
    // keys that made the saved state: each refused, naming it
    for (const char* o : {"liquid.beta=0.5", "liquid.surface_tension=0.02", "particle.radius=1e-3",
                                 "particle.youngs_modulus=1e7", "wall.friction=0.1", "drum.radius=0.05", "drum.rpm=45",
                                 "time.dt=1e-6", "contact.model=hertz_mindlin", "init.seed=3", "neighbor.skin=1e-3",
                                 "observables.map_window=0.1", "observables.bin_size=1e-3", "gravity=[0,0,-1]",
                                 "box.wall_velocity.zhi=[1,0,0]", "time={end_time=3.0}"}) {
        const std::string key = io::override_key(o);
        INFO(o);
        CHECK_THROWS_WITH(io::case_from_checkpoint(state, "ck.h5", {"time.end_time=3", o}),
                          Contains("--set " + key + " cannot change at a restart") && Contains("time.end_time, "));
    }
    // an unknown key is still reported as unknown (with its hint), a bad value as a bad value
    CHECK_THROWS_WITH(io::case_from_checkpoint(state, "ck.h5", {"time.end_tme=3"}), Contains("unknown key 'time.end_tme'"));
    CHECK_THROWS_WITH(io::case_from_checkpoint(state, "ck.h5", {"time.end_time=-1"}), Contains("'time.end_time' must be >= 0"));
}

TEST_CASE("A long case text (beyond HDF5's 64 KiB compact attributes) survives a checkpoint", "[io][mpi]")
{
    const MPI_Comm comm = MPI_COMM_WORLD;
    const auto dir = test::TempDir::shared(comm);
    auto spec = testing::sheared_box_spec(false);
    drivers::Simulation sim(spec, testing::sheared_particles(spec), comm);
    io::CheckpointState state = sim.checkpoint_state();
    state.case_text.clear();
    for (int k = 0; k < 4000; ++k) state.case_text += "# line " + std::to_string(k) + " of a long, well commented case\n";
    REQUIRE(state.case_text.size() > 100000);
    state.overrides = {"drum.rpm=35", "time.dt=2e-6"};
    io::write_checkpoint(dir.file("long.h5"), state, comm);
    const io::CheckpointState back = io::read_checkpoint(dir.file("long.h5"), comm);
    CHECK(back.case_text == state.case_text);
    CHECK(back.overrides == state.overrides);
    CHECK(back.walls == 2);  // the sheared box: walls at z lo and z hi
}
