#pragma once
// The output directory of a run.
#include "io/errors.hpp"

#include <string>

namespace wetdem::io {

/// Creates `dir` (and its parents) if needed and checks that a file can be written in it by
/// writing and removing a probe file. Safe to call on every rank at once (each uses its own probe).
/// \throws CaseError, one line naming the directory: empty name, a non-directory in the way,
/// creation failure, or not writable.
void prepare_output_dir(const std::string& dir);

}  // namespace wetdem::io
