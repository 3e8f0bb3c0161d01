// wetdem: MPI-parallel DEM for partially wet granular matter.
//   mpirun -np N wetdem CASE.toml [--set key=value]... [--out DIR] [--end-time SECONDS]
#include "drivers/run.hpp"

#include <mpi.h>

#include <csignal>

int main(int argc, char** argv)
{
    // A write past the file-size limit (ulimit -f) then fails with EFBIG and is reported as one
    // error line like a full disk, instead of SIGXFSZ killing the rank with a core dump.
    std::signal(SIGXFSZ, SIG_IGN);
    MPI_Init(&argc, &argv);
    const int rc = wetdem::drivers::run_wetdem(argc, argv, MPI_COMM_WORLD);
    MPI_Finalize();
    return rc;
}
