#pragma once
// The wetdem application: command line -> case -> simulation loop with audits, series rows,
// progress line -> final.csv and summary.json. Errors in the input end the run on every rank
// with one line printed by rank 0 and a non-zero exit code.
#include <mpi.h>

namespace wetdem::drivers {

/// Runs `wetdem CASE.toml [options]`; returns the process exit code. Collective over comm.
int run_wetdem(int argc, char** argv, MPI_Comm comm);

}  // namespace wetdem::drivers
