#pragma once
// Collective error reporting: for files that only rank 0 writes, and the first error of any rank.
#include "io/errors.hpp"

#include <mpi.h>

#include <string>

namespace wetdem::io {

/// Broadcasts rank 0's error text (empty = success) over `comm`.
/// \pre collective over comm; only rank 0's `root_error` matters.
/// \post returns normally on every rank when it was empty, otherwise throws OutputError(text) on every rank.
void broadcast_root_error(MPI_Comm comm, const std::string& root_error);

/// The error text of the lowest rank whose `mine` is not empty, on every rank ("" when every
/// rank's is empty). Collective.
[[nodiscard]] std::string lowest_rank_error(MPI_Comm comm, const std::string& mine);

}  // namespace wetdem::io
