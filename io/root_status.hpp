#pragma once
// Collective error reporting for files that only rank 0 writes.
#include "io/errors.hpp"

#include <mpi.h>

#include <string>

namespace wetdem::io {

/// Broadcasts rank 0's error text (empty = success) over `comm`.
/// \pre collective over comm; only rank 0's `root_error` matters.
/// \post returns normally on every rank when it was empty, otherwise throws OutputError(text) on every rank.
void broadcast_root_error(MPI_Comm comm, const std::string& root_error);

}  // namespace wetdem::io
