// parallel::exchange_bytes: every rank's buffer reaches its rank, whole and in order, also when it
// goes as many small messages (max_message of a few bytes stands in for the 1 GiB pieces of a
// buffer beyond MPI's int counts).
#include "parallel/comm.hpp"

#include <catch2/catch.hpp>

#include <cstddef>
#include <vector>

namespace {

using namespace wetdem;

/// The bytes rank `from` sends to rank `to`: a length and contents that name both.
std::vector<std::byte> message(int from, int to)
{
    std::vector<std::byte> bytes(static_cast<std::size_t>(7 * from + 3 * to + (from == to ? 0 : 5)));
    for (std::size_t k = 0; k < bytes.size(); ++k) bytes[k] = static_cast<std::byte>((31 * from + 17 * to + k) % 251);
    return bytes;
}

}  // namespace

TEST_CASE("exchange_bytes delivers every buffer whole and in order, in one message or in many pieces", "[parallel][mpi]")
{
    const MPI_Comm comm = MPI_COMM_WORLD;
    const int me = parallel::rank(comm), n = parallel::size(comm);
    std::vector<std::vector<std::byte>> send;
    for (int r = 0; r < n; ++r) send.push_back(message(me, r));
    for (const std::size_t max_message : {parallel::k_max_message_bytes, std::size_t{4}, std::size_t{1}}) {
        const auto recv = parallel::exchange_bytes(send, comm, max_message);
        REQUIRE(static_cast<int>(recv.size()) == n);
        long wrong = 0;
        for (int r = 0; r < n; ++r) wrong += recv[static_cast<std::size_t>(r)] != message(r, me);
        CHECK(wrong == 0);
        const long wrong_anywhere = parallel::allreduce(wrong, parallel::Op::Sum, comm);
        CHECK(wrong_anywhere == 0);
    }
}
