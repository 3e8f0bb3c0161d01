#pragma once
// One wetdem run on a communicator: particles, decomposition, neighbour list, contact history,
// walls and the time step of DESIGN.md §2:
//   kick half -> drift -> wrap -> [rebuild if a particle moved > skin/2 anywhere, else halo update]
//   -> [mesh walls binned again when they or the particles moved past the binning margin]
//   -> forces (gravity, pairs in partner-id order, walls in wall order, then mesh walls in
//      mesh and triangle order) -> kick half
// The same code runs on 1 and on N ranks; the state after every step is independent of the
// number of ranks (issue #7). The time step is in simulation.cpp, the restart from a checkpoint
// and the checkpoint state in simulation_checkpoint.cpp; what the run measures of itself
// (energy, contacts, liquid, histogram, snapshot contact rows) in drivers/measures.hpp, through
// the read-only accessors below.
#include "core/cell_grid.hpp"
#include "core/contact_history.hpp"
#include "core/contact_store.hpp"
#include "core/neighbor_list.hpp"
#include "core/particle_store.hpp"
#include "core/phase_timer.hpp"
#include "core/wall_contact_store.hpp"
#include "drivers/contact_model.hpp"
#include "drivers/scenario.hpp"
#include "io/case_spec.hpp"
#include "io/checkpoint.hpp"
#include "io/csv_particles.hpp"
#include "io/snapshot.hpp"
#include "parallel/audit.hpp"
#include "parallel/halo.hpp"
#include "physics/liquid_migration.hpp"
#include "physics/mesh_wall_bridges.hpp"
#include "physics/mesh_wall_forces.hpp"
#include "physics/pair_forces.hpp"
#include "physics/wall_bridges.hpp"
#include "physics/wall_forces.hpp"
#include "physics/walls.hpp"

#include <mpi.h>

#include <csignal>
#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace wetdem::drivers {

/// Particles that changed owner rank over a run (drivers::Simulation::total_migrations).
struct RunCounts {
    std::int64_t migrations = 0;            ///< all of them
    std::int64_t rebalance_migrations = 0;  ///< sent by re-partitioning rebuilds
};

class Simulation {
public:
    /// Builds the run from its case: every rank creates all initial particles and keeps those of
    /// its cells. Collective. \throws io::CaseError on bad input (identically on all ranks).
    Simulation(const io::SimulationSpec& spec, MPI_Comm comm);

    /// As above, from an explicit particle list (tests, CSV restarts); freed once the particles
    /// are in the store.
    Simulation(const io::SimulationSpec& spec, std::vector<io::ParticleRecord> particles, MPI_Comm comm);

    /// Resumes a run from a checkpoint (io::read_checkpoint: each rank holds any slab of the
    /// particles and of the contacts). The forces of the last step come from the checkpoint, so
    /// the next advance() continues exactly as the run that wrote it would have, on any number of
    /// ranks. Collective.
    Simulation(const io::SimulationSpec& spec, const io::CheckpointState& state, MPI_Comm comm);

    /// One time step. Collective.
    void advance();

    /// While watched, every step's collective rebuild test also takes the maximum of *flag over
    /// the ranks (no extra collective); stop_signal() then reports it on every rank at once.
    /// Pass nullptr to stop watching. The flag is typically set by a signal handler.
    void watch_stop_flag(const volatile std::sig_atomic_t* flag) noexcept { stop_flag_ = flag; }
    /// Largest watched flag value over all ranks seen by the last advance() (0: none).
    [[nodiscard]] int stop_signal() const noexcept { return stop_signal_; }

    /// Re-partitions the domain at the next step, whatever the imbalance (tests, benchmarks).
    void request_rebalance() noexcept { rebalance_requested_ = true; }
    /// Rebuilds the lists (without re-partitioning) at the next step, for particles moved by
    /// hand between steps: that step does not refuse them as having moved beyond the skin.
    /// Call it on every rank (the rebuild is collective).
    void request_rebuild() noexcept { rebuild_requested_ = true; }

    /// Count, id checksum and finiteness checks; in a wet run also films and bridge shares >= 0
    /// and both copies of every cross-rank bridge bit-equal (parallel::audit_bridges), then the
    /// liquid drift. Collective; the message is the same on all ranks.
    [[nodiscard]] std::optional<std::string> audit();

    [[nodiscard]] std::int64_t step() const noexcept { return step_; }
    [[nodiscard]] double time() const noexcept { return static_cast<double>(step_) * dt_; }
    [[nodiscard]] double dt() const noexcept { return dt_; }
    [[nodiscard]] const ParticleStore& particles() const noexcept { return store_; }
    [[nodiscard]] ParticleStore& particles() noexcept { return store_; }
    [[nodiscard]] const CellGrid& grid() const noexcept { return grid_; }
    [[nodiscard]] const std::vector<int>& cell_owner() const noexcept { return cell_owner_; }
    [[nodiscard]] MPI_Comm comm() const noexcept { return comm_; }
    [[nodiscard]] const io::SimulationSpec& spec() const noexcept { return spec_; }
    [[nodiscard]] const PhaseTimer& timer() const noexcept { return timer_; }
    [[nodiscard]] PhaseTimer& timer() noexcept { return timer_; }
    /// max / mean over the ranks of the work of the owned particles (parallel/work_model.hpp), at
    /// the last rebuild test.
    [[nodiscard]] double imbalance() const noexcept { return imbalance_; }
    /// The same, now (the list and contacts of the last step). Collective.
    [[nodiscard]] double measure_imbalance() const;
    [[nodiscard]] std::int64_t rebuilds() const noexcept { return rebuilds_; }
    [[nodiscard]] std::int64_t rebalances() const noexcept { return rebalances_; }
    /// Particles this rank has sent to other ranks since this Simulation was made (the
    /// redistribution of a checkpoint's slabs at a restart is not counted: a slab is no owner).
    [[nodiscard]] std::int64_t migrations() const noexcept { return migrations_; }
    /// Of those, the ones sent by rebuilds that re-partitioned (re-balancing).
    [[nodiscard]] std::int64_t rebalance_migrations() const noexcept { return rebalance_migrations_; }
    /// Run totals over all ranks, restarts included (the checkpoint carries the earlier part):
    /// particles that changed owner rank, and how many of them by re-balancing. Collective.
    [[nodiscard]] RunCounts total_migrations() const;
    /// Audits passed so far in the whole run, restarts included.
    [[nodiscard]] std::int64_t audits_passed() const noexcept { return audits_passed_; }
    /// Count and id checksum of the particles at the start of the whole run (a restart takes
    /// them from the checkpoint, so a particle lost across it still fails the audit).
    [[nodiscard]] const parallel::ParticleCensus& initial_census() const noexcept { return census_; }
    /// The same of the particles now. Collective.
    [[nodiscard]] parallel::ParticleCensus current_census() const;
    [[nodiscard]] std::size_t halo_bytes_per_step() const noexcept { return halo_.bytes_per_update(); }
    /// The analytic walls, in case order.
    [[nodiscard]] const std::vector<physics::Wall>& walls() const noexcept { return walls_; }
    /// The histories of the owned particles' contacts with the analytic walls (those that may
    /// touch or hold a bridge), by particle, then wall.
    [[nodiscard]] const WallContactStore& wall_contacts() const noexcept { return wall_contacts_; }
    /// The mesh walls ([[mesh]] tables), in case order; mesh_pose(m.motion, time()) places them.
    [[nodiscard]] const std::vector<physics::MeshWall>& meshes() const noexcept { return meshes_; }
    /// The contact slots (histories, mesh wall bridges) of the owned particles near a mesh.
    [[nodiscard]] const physics::MeshContacts& mesh_contacts() const noexcept { return mesh_contacts_; }
    /// Drum rotation angle since it started to turn, rad (0 for a box).
    [[nodiscard]] double wall_angle() const noexcept { return drivers::drum_angle(spec_, time()); }
    /// Angular velocity of the drum at time t (zero while settling), rad/s.
    [[nodiscard]] Vec3 drum_angular_velocity(double t) const noexcept { return drivers::drum_angular_velocity(spec_, t); }

    /// Total liquid at the start of the run, m^3.
    [[nodiscard]] double initial_liquid() const noexcept { return liquid_initial_; }
    /// (tally.total() - at start) / at start, from a tally of total_liquid() (drivers/measures.hpp);
    /// 0 for a dry run.
    [[nodiscard]] double liquid_drift(const physics::LiquidTally& now) const noexcept;
    /// Audits stop the run when |liquid drift| exceeds this.
    static constexpr double k_max_liquid_drift = 1e-12;
    [[nodiscard]] bool wet() const noexcept { return liquid_.has_value(); }
    [[nodiscard]] const std::optional<physics::LiquidBridgeParams>& liquid_params() const noexcept { return liquid_; }
    /// The bridge parameters per species pair (physics/species_pairs.hpp; one entry, liquid_params(),
    /// without [[species]] tables). \pre wet()
    [[nodiscard]] const physics::SpeciesPairTable<physics::LiquidBridgeParams>& liquid_pair_params() const noexcept
    {
        return liquid_pairs_;
    }

    // ---- read-only views of the state, for drivers/measures.hpp and the observer ----
    [[nodiscard]] const NeighborList& neighbor_list() const noexcept { return list_; }
    /// The history of every listed pair, by pair.
    [[nodiscard]] const ContactStore& contact_store() const noexcept { return contacts_; }
    /// The pair results of the last step (empty before the first step of a restart).
    [[nodiscard]] const physics::PairResults& pair_results() const noexcept { return pair_results_; }

    /// For tests only (corrupting a copy to see the audit catch it): every pair this rank lists
    /// that holds a history (every touching or bridged one), with that writable history; valid
    /// until the next step.
    [[nodiscard]] std::vector<std::pair<PairKey, ContactHistory*>> listed_pairs_for_test();

    /// What a checkpoint holds of this rank: owned particles (with force, torque and positions
    /// at the last list build), every contact that is touching or bridged whose lower-gid
    /// particle is owned (each once over the ranks), the engaged wall contacts, step, initial liquid, drum angle and speed,
    /// the run's migration and audit counts and its initial census. The case fields are left to
    /// the caller. Collective (the migration totals).
    [[nodiscard]] io::CheckpointState checkpoint_state() const;

private:
    void set_up_grid(double r_max);
    void set_up_species();
    void set_up_meshes(double r_max);
    /// Bins the mesh walls for the store's owned particles now, with these slots.
    void bin_meshes(std::vector<physics::MeshSlotRecord> carried);
    /// The mesh slots of the owned particles that stay (dest[i] this rank) and of those that
    /// arrive from other ranks (collective when there are meshes). \pre the store is as binned.
    [[nodiscard]] std::vector<physics::MeshSlotRecord> send_mesh_slots(const std::vector<int>& dest);
    void initialise(std::vector<io::ParticleRecord> particles);
    void restore(const io::CheckpointState& state);
    void restore_mesh_contacts(const io::CheckpointState& state);
    void rebuild(bool repartition);
    /// The histories that arrived with a migrated particle: its contacts with particles, then walls.
    void adopt_records(const std::tuple<std::vector<HistoryRecord>, std::vector<WallHistoryRecord>>& arrived);
    void arrange_after_migration();
    void compute_forces();
    void liquid_events();
    void reconcile_bridges();
    [[nodiscard]] double max_displacement_squared();  // also reduces the stop flag
    /// Throws CaseError when a particle moved further than the skin since the last build (collective).
    void refuse_runaway(double moved2);
    /// The work imbalance is past parallel.rebalance_threshold, and past what the last re-cut gave.
    [[nodiscard]] bool rebalance_due() const;

    io::SimulationSpec spec_;
    MPI_Comm comm_;
    double dt_;
    std::int64_t step_ = 0;
    ContactModel model_;
    CellGrid grid_;
    double margin_ = 0.0;  // neighbour-list margin beyond contact: the skin (bridged pairs are added)
    std::vector<int> cell_owner_;
    ParticleStore store_;
    parallel::Halo halo_;
    NeighborList list_;
    ContactStore contacts_;  // the history of every listed pair, and its hand-over at rebuilds
    physics::PairResults pair_results_;
    physics::StateBatch wall_batch_;  // scratch of add_wall_forces
    std::optional<physics::LiquidBridgeParams> liquid_;
    physics::BridgeParamsTable liquid_pairs_;  // per species pair (wet runs)
    std::optional<physics::WallBridgeParams> wall_bridges_;  // analytic walls (liquid.wall_bridges) or meshes take bridges
    std::vector<physics::WallBridgeParams> wall_bridges_species_;  // per species (one: *wall_bridges_)
    std::vector<physics::BridgeEvent> events_;
    physics::LiquidStep liquid_step_;
    std::unordered_map<GlobalId, std::uint32_t> owned_index_;
    double liquid_initial_ = 0.0;
    std::vector<physics::Wall> walls_;
    WallContactStore wall_contacts_;  // the (particle, wall) pairs that may touch or are bridged, from the last rebuild
    std::vector<physics::MeshWall> meshes_;
    physics::MeshContacts mesh_contacts_;
    std::vector<physics::MeshSlotRecord> carried_mesh_slots_;  // of the owned particles, during a rebuild
    double mesh_bin_moved_ = 0.0;  // largest displacement since the last list build at the last mesh binning, m
    parallel::ParticleCensus census_;
    PhaseTimer timer_;
    double imbalance_ = 1.0;
    double imbalance_after_cut_ = 1.0;  // right after the last re-cut (1 before any)
    bool rebalance_requested_ = false;
    bool rebuild_requested_ = false;
    const volatile std::sig_atomic_t* stop_flag_ = nullptr;
    int stop_signal_ = 0;
    std::int64_t rebuilds_ = 0, rebalances_ = 0, migrations_ = 0, rebalance_migrations_ = 0;
    RunCounts migrations_before_;  // of the run before the checkpoint this one resumed
    std::int64_t audits_passed_ = 0;
};

}  // namespace wetdem::drivers
