// Catch2 v2 runner for MPI: every rank runs every test case; rank 0 reports, any other rank
// prints its own report (to stderr, prefixed) only when it failed; the exit code is the
// maximum over ranks, and "[catch-mpi] FAILED on k of n ranks" is printed when any failed.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <mpi.h>

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

int main(int argc, char* argv[])
{
    MPI_Init(&argc, &argv);
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    std::ostringstream captured;
    std::streambuf* original = nullptr;
    if (rank != 0 && !std::getenv("CATCH_MPI_ALL_RANKS")) original = std::cout.rdbuf(captured.rdbuf());

    Catch::Session session;
    session.configData().useColour = Catch::UseColour::No;
    int rc = session.applyCommandLine(argc, argv);
    const auto& config = session.configData();
    const bool listing = config.listTests || config.listTestNamesOnly || config.listTags || config.listReporters;
    if (rc == 0) rc = session.run();
    if (original) std::cout.rdbuf(original);
    if (listing) {
        MPI_Finalize();
        return rc;
    }
    if (original && rc != 0) {
        std::istringstream lines(captured.str());
        for (std::string line; std::getline(lines, line);) std::cerr << "[rank " << rank << "] " << line << '\n';
    }
    int global_rc = 0, failed = rc != 0, failed_ranks = 0;
    MPI_Allreduce(&rc, &global_rc, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    MPI_Reduce(&failed, &failed_ranks, 1, MPI_INT, MPI_SUM, 0, MPI_COMM_WORLD);
    if (rank == 0 && failed_ranks)
        std::cout << "[catch-mpi] FAILED on " << failed_ranks << " of " << size << " ranks\n";
    MPI_Finalize();
    return global_rc;
}
