#include <catch2/catch.hpp>
#include <mpi.h>

// Hidden: run only by the ctest entry that checks the runner notices a failure on one rank.
TEST_CASE("A check that fails on rank 1 only fails the run", "[.][fail_rank1]")
{
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    CHECK(rank != 1);
}
