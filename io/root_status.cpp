#include "io/root_status.hpp"

#include "parallel/comm.hpp"

#include <vector>

namespace wetdem::io {

void broadcast_root_error(MPI_Comm comm, const std::string& root_error)
{
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    // length first, then the text when there is one
    int length = rank == 0 ? static_cast<int>(root_error.size()) : 0;
    MPI_Bcast(&length, 1, MPI_INT, 0, comm);
    if (length == 0) return;
    std::vector<char> text(root_error.begin(), root_error.end());
    text.resize(static_cast<std::size_t>(length));
    MPI_Bcast(text.data(), length, MPI_CHAR, 0, comm);
    throw OutputError(std::string(text.begin(), text.end()));
}

std::string lowest_rank_error(MPI_Comm comm, const std::string& mine)
{
    const int me = parallel::rank(comm), n = parallel::size(comm);
    const int lowest = parallel::allreduce(mine.empty() ? n : me, parallel::Op::Min, comm);
    if (lowest == n) return "";
    std::string message = me == lowest ? mine : std::string();
    parallel::broadcast(message, lowest, comm);
    return message;
}

}  // namespace wetdem::io
