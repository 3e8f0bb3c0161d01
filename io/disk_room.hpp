#pragma once
// Room for a file before it is written. A parallel HDF5 file that runs out of disk space (or
// into the file-size limit) half way does not fail cleanly: the ranks take different error paths
// inside the library's collective metadata flush and wait for each other for ever. So the large
// collective writers (checkpoints, snapshots) first ask whether the file can fit, and stop
// every rank with one line when it cannot; the previous checkpoint is left untouched.
//
// The estimate passed in is an upper bound of the file's size in bytes (rows x row size plus a
// fixed allowance for HDF5's metadata). Two limits are checked:
//   - the free space of the file system that holds `path` (statvfs: f_bavail x f_frsize, the
//     blocks an unprivileged process may use), plus the size of a file `path` replaces;
//   - the process's file-size limit (getrlimit RLIMIT_FSIZE, the shell's `ulimit -f`).
#include <cstdint>
#include <string>

namespace wetdem::io {

/// Bytes HDF5 needs beyond the datasets' data (superblock, object headers, attributes other
/// than the case text, B-trees), with a wide margin: a snapshot or checkpoint has ~40 objects
/// of ~1-2 KB each.
constexpr std::uint64_t k_hdf5_metadata_allowance = 512u << 10;

/// Why a file of `bytes` bytes cannot be written at `path`; empty when it can. Local: call on
/// every rank (each rank's MPI-IO writes are subject to its own file-size limit).
[[nodiscard]] std::string why_no_room_for(const std::string& path, std::uint64_t bytes);

}  // namespace wetdem::io
