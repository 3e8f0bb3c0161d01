#include "parallel/comm.hpp"

#include <algorithm>
#include <cstdio>

namespace wetdem::parallel {

int rank(MPI_Comm comm)
{
    int r = 0;
    check_mpi(MPI_Comm_rank(comm, &r), "MPI_Comm_rank");
    return r;
}

int size(MPI_Comm comm)
{
    int s = 1;
    check_mpi(MPI_Comm_size(comm, &s), "MPI_Comm_size");
    return s;
}

void check_mpi(int rc, const char* what)
{
    if (rc == MPI_SUCCESS) return;
    char text[MPI_MAX_ERROR_STRING] = {};
    int len = 0;
    MPI_Error_string(rc, text, &len);
    std::fprintf(stderr, "wetdem: error: %s failed: %s\n", what, text);
    MPI_Abort(MPI_COMM_WORLD, 3);
}

void broadcast(std::string& text, int root, MPI_Comm comm)
{
    std::vector<char> chars(text.begin(), text.end());
    broadcast(chars, root, comm);
    text.assign(chars.begin(), chars.end());
}

std::vector<std::vector<std::byte>> exchange_bytes(const std::vector<std::vector<std::byte>>& send, MPI_Comm comm,
                                                   std::size_t max_message)
{
    const int n = size(comm);
    std::vector<long long> send_count(n), recv_count(n);
    for (int r = 0; r < n; ++r) send_count[r] = static_cast<long long>(send[r].size());
    check_mpi(MPI_Alltoall(send_count.data(), 1, MPI_LONG_LONG, recv_count.data(), 1, MPI_LONG_LONG, comm),
              "MPI_Alltoall");
    std::vector<std::vector<std::byte>> recv(n);
    std::vector<MPI_Request> requests;
    requests.reserve(2 * static_cast<std::size_t>(n));
    constexpr int tag = 7001;
    // each buffer in pieces of at most max_message bytes, posted in order on both sides
    const auto for_each_piece = [max_message](long long count, auto post) {
        for (long long at = 0; at < count; at += static_cast<long long>(max_message))
            post(at, static_cast<int>(std::min<long long>(static_cast<long long>(max_message), count - at)));
    };
    for (int r = 0; r < n; ++r) {
        recv[r].resize(static_cast<std::size_t>(recv_count[r]));
        for_each_piece(recv_count[r], [&](long long at, int piece) {
            requests.emplace_back();
            check_mpi(MPI_Irecv(recv[r].data() + at, piece, MPI_BYTE, r, tag, comm, &requests.back()), "MPI_Irecv");
        });
    }
    for (int r = 0; r < n; ++r)
        for_each_piece(send_count[r], [&](long long at, int piece) {
            requests.emplace_back();
            check_mpi(MPI_Isend(send[r].data() + at, piece, MPI_BYTE, r, tag, comm, &requests.back()), "MPI_Isend");
        });
    check_mpi(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
    return recv;
}

std::vector<std::byte> gather_bytes(const std::vector<std::byte>& mine, int root, MPI_Comm comm)
{
    const int n = size(comm);
    int count = static_cast<int>(mine.size());
    std::vector<int> counts(n), displs(n, 0);
    check_mpi(MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, root, comm), "MPI_Gather");
    std::vector<std::byte> all;
    if (rank(comm) == root) {
        for (int r = 1; r < n; ++r) displs[r] = displs[r - 1] + counts[r - 1];
        all.resize(static_cast<std::size_t>(displs[n - 1] + counts[n - 1]));
    }
    check_mpi(MPI_Gatherv(mine.data(), count, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE, root, comm),
              "MPI_Gatherv");
    return all;
}

}  // namespace wetdem::parallel
