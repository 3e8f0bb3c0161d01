#pragma once
// Snapshots: one HDF5 file per output time (snapshot_NNNNNN.h5 in the output directory), written
// collectively by all ranks through MPI-IO, particles in global id order, plus the XDMF file
// snapshots.xmf beside them (rewritten by rank 0 after each snapshot) so that ParaView opens the
// series as points with their fields over time.
//
// File layout (units SI; every dataset has a "units" and a "checksum" attribute):
//   /                      attributes: creator = "wetdem", kind = "snapshot", format_version,
//                          time (s), step, dt (s), wall_angle (rad), units, case_text,
//                          particles, contacts (counts), ranks (that wrote it),
//                          wetdem_version, git_commit (of the binary, core/build_info.hpp)
//   /particles/id          (N)    int64, ascending
//   /particles/position    (N, 3) m            /particles/velocity          (N, 3) m/s
//   /particles/angular_velocity (N, 3) rad/s   /particles/force             (N, 3) N
//   /particles/radius      (N)    m            /particles/film              (N)    m^3
//   /particles/liquid      (N)    m^3, film + half of each of its bridges (+ its wall bridges)
//   /particles/bridges     (N)    int64, its particle-particle liquid bridges
//   /particles/flow_velocity (N, 3) m/s, phi = v - Omega x x (drum frame; Omega = 0 for a box)
//   /particles/flow_speed  (N)    m/s, |phi|
//   /particles/granular_temperature (N) m^2/s^2, 1/2 |phi - phi_av|^2 (physics/granular_temperature.hpp)
//   /particles/vertex      (N)    int64 0..N-1, the XDMF Polyvertex connectivity
//   /contacts/ids          (M, 2) int64, lower id first, sorted; every contact once (touching or bridged)
//   /contacts/overlap      (M)    m, r_i + r_j - distance (negative: a gap spanned by a bridge)
//   /contacts/normal_force (M)    N, the pair force of the last step along the centre line
//                                 (contact + damping + capillary; > 0 repulsive)
//   /contacts/bridge_volume (M)   m^3 (0: dry)
#include "io/hdf5_common.hpp"
#include "io/xdmf.hpp"

#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

namespace wetdem::io {

/// One particle row of a snapshot (any order on input).
struct SnapshotParticle {
    std::uint64_t id = 0;
    double position[3] = {0, 0, 0};
    double velocity[3] = {0, 0, 0};
    double angular_velocity[3] = {0, 0, 0};
    double force[3] = {0, 0, 0};
    double radius = 0.0;
    double film = 0.0;
    double liquid = 0.0;
    double flow_velocity[3] = {0, 0, 0};
    double flow_speed = 0.0;
    double granular_temperature = 0.0;
    std::int64_t bridges = 0;
};

/// One contact row (each contact given by one rank only).
struct SnapshotContact {
    std::uint64_t first = 0, second = 0;
    double overlap = 0.0;
    double normal_force = 0.0;
    double bridge_volume = 0.0;
};

/// Run-level attributes of a snapshot.
struct SnapshotInfo {
    std::int64_t step = 0;
    double time = 0.0;
    double dt = 0.0;
    double wall_angle = 0.0;
    std::string case_text;
};

inline constexpr std::int64_t k_snapshot_format_version = 2;  ///< 2: flow fields and bridges added

/// Writes one snapshot file collectively. Returns the global particle and contact counts.
/// \throws OutputError on every rank when the file cannot be written.
struct SnapshotCounts {
    std::uint64_t particles = 0, contacts = 0;
};
SnapshotCounts write_snapshot(const std::string& path, const std::vector<SnapshotParticle>& particles,
                              const std::vector<SnapshotContact>& contacts, const SnapshotInfo& info, MPI_Comm comm);

/// The snapshots of a run: file names, the HDF5 files and snapshots.xmf.
class SnapshotSeries {
public:
    /// `resume_step` >= 0 (a restart): the XDMF file starts with the snapshots already in `dir`
    /// whose step is <= resume_step (read by rank 0). Collective.
    SnapshotSeries(MPI_Comm comm, std::string dir, std::int64_t resume_step = -1);

    /// Writes snapshot number `index` (file snapshot_<index, 6 digits>.h5) and rewrites
    /// snapshots.xmf. Collective. \throws OutputError on every rank.
    void write(std::int64_t index, const std::vector<SnapshotParticle>& particles,
               const std::vector<SnapshotContact>& contacts, const SnapshotInfo& info);

    [[nodiscard]] const std::vector<XdmfFrame>& frames() const noexcept { return frames_; }
    [[nodiscard]] static std::string file_name(std::int64_t index);
    [[nodiscard]] std::string xdmf_path() const { return dir_ + "/snapshots.xmf"; }

private:
    MPI_Comm comm_;
    std::string dir_;
    std::vector<XdmfFrame> frames_;  // rank 0 only
};

}  // namespace wetdem::io
