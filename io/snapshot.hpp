#pragma once
// Snapshots: one HDF5 file per output time (snapshot_NNNNNN.h5 in the output directory), written
// collectively by all ranks through MPI-IO, particles in global id order, plus the XDMF file
// snapshots.xmf beside them (rewritten by rank 0 after each snapshot) so that ParaView opens the
// series as points with their fields over time.
//
// File layout (units SI; every dataset has a "checksum" attribute and, unless it holds ids or
// counts, a "units" attribute):
//   /                      attributes: creator = "wetdem", kind = "snapshot", format_version,
//                          time (s), step, dt (s), wall_angle (rad), units, case_text,
//                          particles, contacts (counts), ranks (that wrote it),
//                          wetdem_version, git_commit (of the binary, core/build_info.hpp)
//   /particles/<name>      every store field whose policies include in_snapshot
//                          (core/particle_fields.hpp), named and with units as declared there:
//                          a vector (N, 3) double, a number (N) double, the id (N) int64. Today:
//   /particles/id          (N)    int64, ascending
//   /particles/position    (N, 3) m            /particles/velocity          (N, 3) m/s
//   /particles/angular_velocity (N, 3) rad/s   /particles/force             (N, 3) N
//   /particles/radius      (N)    m            /particles/film              (N)    m^3
//                          and the values that are not store fields (SnapshotDerived):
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
//   /walls/vertices        (V, 3) m, the walls at that time as triangles (turned with the drum)
//   /walls/triangles       (T, 3) int64, vertex ids       /walls/wall (T) int64, the wall of each
//                          (root attributes wall_vertices = V, wall_triangles = T; no /walls when T = 0)
// snapshots.xmf shows every /particles dataset but vertex and position (the connectivity and
// the geometry) as an attribute of the points; walls.xmf the wall grid over time, with "wall"
// per triangle and "position" per vertex (io/xdmf.cpp).
// A store field joins the snapshots, as a dataset and as an XDMF attribute, by taking in_snapshot
// on its line of core/particle_fields.hpp.
#include "core/particle_store.hpp"
#include "io/hdf5_common.hpp"
#include "io/xdmf.hpp"

#include <mpi.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace wetdem::io {

/// The per-particle values of a snapshot that are not store fields: one per owned particle, in
/// store order (the flow speed is |flow_velocity|).
struct SnapshotDerived {
    std::vector<double> liquid;                ///< m^3, film + half of each of its bridges
    std::vector<Vec3> flow_velocity;           ///< m/s, phi = v - Omega x x
    std::vector<double> granular_temperature;  ///< m^2/s^2
    std::vector<std::int64_t> bridges;         ///< its particle-particle liquid bridges
};

/// One contact row (each contact given by one rank only).
struct SnapshotContact {
    std::uint64_t first = 0, second = 0;
    double overlap = 0.0;
    double normal_force = 0.0;
    double bridge_volume = 0.0;
};

/// The walls as triangles at the snapshot's time (physics/wall_surface.hpp draws them).
struct SnapshotWalls {
    std::vector<Vec3> vertices;                          ///< m
    std::vector<std::array<std::int64_t, 3>> triangles;  ///< vertex ids
    std::vector<std::int64_t> wall;                      ///< per triangle, the wall it belongs to
};

/// Run-level attributes of a snapshot, and its walls.
struct SnapshotInfo {
    std::int64_t step = 0;
    double time = 0.0;
    double dt = 0.0;
    double wall_angle = 0.0;
    std::string case_text;
    bool with_species = false;  ///< the case has [[species]] tables: /particles/species is written
    SnapshotWalls walls;
};

/// 2: flow fields and bridges added; 3: the wall grid (/walls)
inline constexpr std::int64_t k_snapshot_format_version = 3;

/// Writes one snapshot file collectively: the owned particles of `particles` (ghosts are left
/// out) with `derived` (its rows: those particles), and `contacts`. Returns the global particle
/// and contact counts.
/// \throws OutputError on every rank when the file cannot be written; std::invalid_argument when
/// `derived` does not hold one value per owned particle.
struct SnapshotCounts {
    std::uint64_t particles = 0, contacts = 0;
};
SnapshotCounts write_snapshot(const std::string& path, const ParticleStore& particles, const SnapshotDerived& derived,
                              const std::vector<SnapshotContact>& contacts, const SnapshotInfo& info, MPI_Comm comm);

/// The snapshots of a run: file names, the HDF5 files and snapshots.xmf.
class SnapshotSeries {
public:
    /// `resume_step` >= 0 (a restart): the XDMF file starts with the snapshots already in `dir`
    /// whose step is <= resume_step (read by rank 0). Collective.
    SnapshotSeries(MPI_Comm comm, std::string dir, std::int64_t resume_step = -1);

    /// Writes snapshot number `index` (file snapshot_<index, 6 digits>.h5) and rewrites
    /// snapshots.xmf. Collective. \throws OutputError on every rank.
    void write(std::int64_t index, const ParticleStore& particles, const SnapshotDerived& derived,
               const std::vector<SnapshotContact>& contacts, const SnapshotInfo& info);

    [[nodiscard]] const std::vector<XdmfFrame>& frames() const noexcept { return frames_; }
    [[nodiscard]] static std::string file_name(std::int64_t index);
    [[nodiscard]] std::string xdmf_path() const { return dir_ + "/snapshots.xmf"; }
    [[nodiscard]] std::string walls_xdmf_path() const { return dir_ + "/walls.xmf"; }

private:
    MPI_Comm comm_;
    std::string dir_;
    std::vector<XdmfFrame> frames_;  // rank 0 only
};

}  // namespace wetdem::io
