#pragma once
// Checkpoints: one HDF5 file holding everything a run needs to go on exactly where it stopped,
// written collectively (MPI-IO) in global id order, so the file does not depend on the number of
// ranks that wrote it and a run may resume on any number of ranks.
//
// Layout (units SI; every dataset has a "checksum" attribute that the reader verifies):
//   /  attributes: creator = "wetdem", kind = "checkpoint", format_version, step, time, dt,
//      liquid_initial (m^3, for the drift audit), wall_angle (rad), wall_angular_velocity
//      (rad/s, 3), case_text, case_dir, case_overrides (the --set strings, one a line, and
//      time.end_time=T for an --end-time T),
//      particles, contacts (counts), ranks (that wrote it), walls (W, of the case),
//      random_state, units, wetdem_version, git_commit (of the binary that wrote it),
//      run_commits (every binary that advanced the run, one commit a line, oldest first),
//      migrations, rebalance_migrations, audits_passed (run counters so far), initial_particles,
//      initial_id_checksum (census at the run's start); these five are optional (older files)
//   /particles/<name>: one dataset per field of core/particle_fields.hpp with the in_checkpoint
//      policy, named as there, with its unit: id (N) uint64 ascending; position velocity
//      angular_velocity force torque x_at_build (N, 3); radius mass inertia film (N); species (N)
//      uint8 only in a run with [[species]] tables; and the history of every particle with every
//      wall of the case (dense, though a run keeps only the engaged ones, core/wall_contact_store.hpp:
//      every other one is clear, all zeros): wall_history/{tangential_spring, rolling_spring}
//      (N, W, 3), {share_first, share_second} (N, W), flags (N, W) uint8
//   /contacts/ids (M, 2) uint64 (lower id first, sorted), tangential_spring rolling_spring
//      (M, 3), share_first share_second (M), flags (M) uint8
//   flags: bit 0 touching, bit 1 wet, bit 2 formed_dry (ContactHistory).
//   With [[mesh]] walls only: attributes meshes (count) and mesh_contacts (K);
//   /mesh_contacts/ids (K, 4) uint64 (particle id, slot index, mesh, triangle; sorted by particle,
//      then slot), tangential_spring rolling_spring (K, 3), share_first share_second (K), flags (K)
//   /observables/map_sums (K) int64, attribute samples: the fixed-point sums of the cross-section
//      maps so far (drivers/observer.hpp), summed over the ranks; absent when the run has no maps.
//   /observables/angle_of_repose (R, 2): (time s, angle deg) of every series row so far, for the
//      window mean of the summary (a restart may write to another directory).
// force and torque are stored because the first half-kick after a restart uses the forces of
// the last step; recomputing them would advance the tangential springs a second time.
// x_at_build (positions at the last neighbour-list build) makes the restarted run rebuild at
// the same steps as the uninterrupted one.
#include "core/contact_history.hpp"
#include "core/contact_store.hpp"
#include "core/neighbor_list.hpp"
#include "core/particle_store.hpp"
#include "core/wall_contact_store.hpp"
#include "io/case_spec.hpp"
#include "io/errors.hpp"

#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

namespace wetdem::io {

inline constexpr std::int64_t k_checkpoint_format_version = 1;
/// Particles of one rank, owned only (write: its owned particles in any order; read: a slab of
/// the id order): the fields of core/particle_fields.hpp with the in_checkpoint policy.
using CheckpointParticles = ParticleStore;

/// A live contact (touching or bridged) and its full history; first < second.
struct ContactRecord {
    GlobalId first = 0, second = 0;
    ContactHistory history;
};

/// The history of one particle's contact with a mesh wall (physics/mesh_wall_forces.hpp MeshSlot):
/// the particle, the slot's place among the particle's slots, the mesh, the triangle it was on.
struct MeshContactRecord {
    GlobalId particle = 0;
    std::uint32_t index = 0, mesh = 0, triangle = 0;
    ContactHistory history;
};

struct CheckpointState {
    std::int64_t step = 0;
    double time = 0.0;                ///< s (= step dt)
    double dt = 0.0;                  ///< s
    double liquid_initial = 0.0;      ///< total liquid at the start of the whole run, m^3
    double wall_angle = 0.0;          ///< drum angle, rad (derived from time and the case; for readers)
    Vec3 wall_angular_velocity = Vec3::Zero();  ///< rad/s (likewise)
    std::string case_text;            ///< SimulationSpec::case_text
    std::string case_dir;             ///< SimulationSpec::case_dir
    std::vector<std::string> overrides;  ///< --set strings of the run (and of earlier restarts)
    /// Commits (build_commit_label) of the binaries that advanced the run so far, oldest first;
    /// absent in checkpoints written before provenance was recorded (then empty).
    std::vector<std::string> run_commits;
    int walls = 0;                    ///< walls of the case: wall histories are stored for these only
    /// The case has [[species]] tables: /particles/species (uint8, the species index) is written;
    /// read: whether the file has it (without it every particle is species 0).
    bool with_species = false;
    CheckpointParticles particles;
    /// Write only: when set, the owned particles of this store are written instead of
    /// `particles` (the live store of a run, so that a checkpoint does not copy it; it must
    /// outlive the write).
    const ParticleStore* live_particles = nullptr;
    std::vector<ContactRecord> contacts;
    /// Write only: when set (with live_list and live_particles, the store the list was built
    /// on), the contacts written are the run's (ContactStore::for_each_engaged_owned) instead of
    /// `contacts`, so that a checkpoint does not copy them; they must outlive the write.
    const ContactStore* live_contacts = nullptr;
    const NeighborList* live_list = nullptr;
    /// The engaged contacts (ContactHistory::engaged) of this rank's particles with the walls
    /// (write: of its owned particles, any order; read: of its slab's particles, by particle then
    /// wall). Every other (particle, wall) history is clear.
    std::vector<WallHistoryRecord> wall_contacts;
    /// Mesh walls of the case (0: none; then the file has no mesh contacts) and the mesh
    /// contacts of this rank's particles (write), or a slab of all of them in (particle, index)
    /// order (read).
    int meshes = 0;
    std::vector<MeshContactRecord> mesh_contacts;
    /// Global sums of the maps sampled so far and their sample count (empty: no maps). Written
    /// from rank 0's copy; read into rank 0 only (every other rank gets zeros of the same size),
    /// so that the sum over the ranks of a restarted run is the global sum again.
    std::vector<std::int64_t> map_sums;
    std::int64_t map_samples = 0;
    /// (time, angle of repose) of the series rows so far, flattened; the same convention (rank 0).
    std::vector<double> angle_series;
    /// Run counters so far, the same on every rank: particles that changed owner rank, those of
    /// them moved by re-balancing, audits passed (0 when a file written before them lacks them).
    std::int64_t migrations = 0, rebalance_migrations = 0, audits_passed = 0;
    /// Count and id checksum of the particles at the start of the whole run (parallel/audit.hpp);
    /// a restart audits against them. initial_particles = 0: absent (an older file).
    std::int64_t initial_particles = 0;
    std::uint64_t initial_id_checksum = 0;
    // filled by read_checkpoint
    std::uint64_t total_particles = 0, total_contacts = 0, total_mesh_contacts = 0;
    std::int64_t written_by_ranks = 0;
};

/// `state` with its own copy of the live store's owned particles in `particles` and of the live
/// contacts in `contacts` (and the live pointers cleared): for a caller that edits them before
/// writing them.
[[nodiscard]] CheckpointState detached(CheckpointState state);

/// Writes `state` collectively to `path` (through `path`.tmp and a rename, so a file under the
/// final name is always complete). \throws OutputError on every rank.
void write_checkpoint(const std::string& path, const CheckpointState& state, MPI_Comm comm);

/// Checks `path` on rank 0 (an HDF5 file, complete, a wetdem checkpoint of a format this code
/// reads, with every dataset present and of the right shape), shares the verdict, then reads it
/// collectively: each rank gets an even slab of the particles and of the contacts, both in id
/// order. \throws CaseError, one line and the same on every rank, when the file is refused.
[[nodiscard]] CheckpointState read_checkpoint(const std::string& path, MPI_Comm comm);

/// The keys a `--set` at a restart may change (README "Snapshots and restart"): they decide only
/// where the run ends, when output is written, when checks run and how the ranks share the work
/// (the state is the same on any decomposition). Every other key made the saved state what it is
/// (materials, radii, liquid model, geometry, dt, contact law, init, neighbour skin, the bins and
/// window of the maps summed so far) and cannot change at a restart: an allow-list, so that a key
/// added later is refused until someone decides it is safe.
[[nodiscard]] const std::vector<std::string>& restart_safe_keys();

/// The case of a checkpoint: its case text loaded again with its overrides, then
/// `extra_overrides` (--set at the restart) on top. case_text and case_dir are the checkpoint's
/// (plus a "# --set" line per extra override).
/// \throws CaseError for a bad override (as load_case) and for one whose key is not in
/// restart_safe_keys(), naming the key.
[[nodiscard]] SimulationSpec case_from_checkpoint(const CheckpointState& state, const std::string& path,
                                                  const std::vector<std::string>& extra_overrides);

/// The checkpoints of a run in its output directory: checkpoint_<step, 10 digits>.h5; the
/// newest `keep` are kept, older ones of this run are deleted after a newer one is complete.
class CheckpointSeries {
public:
    /// `resume_step` >= 0 (a restart): checkpoints already in `dir` with step <= resume_step
    /// count as this run's older ones (those with a larger step, left by a run that went on
    /// past the checkpoint, are never touched).
    CheckpointSeries(MPI_Comm comm, std::string dir, int keep = 2, std::int64_t resume_step = -1);

    /// Writes the checkpoint of state.step and returns its path. Collective. \throws OutputError.
    std::string write(const CheckpointState& state);

    [[nodiscard]] static std::string file_name(std::int64_t step);

private:
    MPI_Comm comm_;
    std::string dir_;
    int keep_;
    std::vector<std::string> written_;  // oldest first
};

}  // namespace wetdem::io
