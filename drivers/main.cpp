// wetdem: MPI-parallel DEM for partially wet granular matter.
//   mpirun -np N wetdem CASE.toml [--set key=value]... [--out DIR] [--end-time SECONDS]
#include "drivers/run.hpp"

#include <mpi.h>

int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    const int rc = wetdem::drivers::run_wetdem(argc, argv, MPI_COMM_WORLD);
    MPI_Finalize();
    return rc;
}
