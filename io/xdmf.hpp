#pragma once
// The XDMF (version 3) description of a snapshot series: a temporal collection of Polyvertex
// grids, one per snapshot file, each with the particle fields as node attributes; and, in a
// second file, the walls as a temporal collection of triangle grids. The heavy data stay in the
// HDF5 files; the XML only points into them (paths relative to the XML file). Two files, not two
// collections in one, because readers of time series (meshio's) take one collection per file.
#include <cstdint>
#include <string>
#include <vector>

namespace wetdem::io {

/// One snapshot of the series.
struct XdmfFrame {
    std::string file;            ///< HDF5 file name, relative to the directory of the XDMF file
    std::int64_t step = 0;
    double time = 0.0;           ///< s
    std::uint64_t particles = 0; ///< number of points
    bool species = false;        ///< the file has /particles/species (a run with [[species]] tables)
    std::uint64_t wall_vertices = 0;   ///< of its wall grid (/walls; 0: none)
    std::uint64_t wall_triangles = 0;
};

/// The XDMF text of a series (frames in the given order).
[[nodiscard]] std::string xdmf_text(const std::vector<XdmfFrame>& frames);

/// The XDMF text of the frames' wall grids (the frames that have one): a temporal collection of
/// Triangle grids, with "wall" per triangle and "position" per vertex (so readers that take the
/// geometry once, as meshio's time series does, still see the walls move).
[[nodiscard]] std::string walls_xdmf_text(const std::vector<XdmfFrame>& frames);

/// Writes xdmf_text(frames) to `path` through a temporary file and a rename, so a reader never
/// sees a half-written file. Serial. Returns "" on success, else the error text.
[[nodiscard]] std::string write_xdmf(const std::string& path, const std::vector<XdmfFrame>& frames);
/// The same for walls_xdmf_text(frames).
[[nodiscard]] std::string write_walls_xdmf(const std::string& path, const std::vector<XdmfFrame>& frames);

/// Snapshot files in `dir` (names snapshot_<digits>.h5) whose step attribute is <= max_step,
/// sorted by step; unreadable files are skipped. Serial.
[[nodiscard]] std::vector<XdmfFrame> scan_snapshot_frames(const std::string& dir, std::int64_t max_step);

}  // namespace wetdem::io
