#pragma once
// Thin MPI helpers: rank/size, one templated reduction mapping C++ types and operations to MPI
// in exactly one place, and a sparse exchange of byte buffers. MPI return codes are checked
// here (and only in parallel/): a failure aborts with the call named.
#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace wetdem::parallel {

enum class Op { Sum, Min, Max };

[[nodiscard]] int rank(MPI_Comm comm);
[[nodiscard]] int size(MPI_Comm comm);

/// Aborts every rank with a message naming the failed MPI call, when rc != MPI_SUCCESS.
void check_mpi(int rc, const char* what);

template <class T>
MPI_Datatype mpi_type()
{
    if constexpr (std::is_same_v<T, double>) return MPI_DOUBLE;
    else if constexpr (std::is_same_v<T, float>) return MPI_FLOAT;
    else if constexpr (std::is_same_v<T, int>) return MPI_INT;
    else if constexpr (std::is_same_v<T, long> || std::is_same_v<T, long long>) return MPI_INT64_T;
    else if constexpr (std::is_same_v<T, unsigned long> || std::is_same_v<T, unsigned long long>) return MPI_UINT64_T;
    else if constexpr (std::is_same_v<T, char>) return MPI_CHAR;
    else static_assert(sizeof(T) == 0, "mpi_type: unsupported type");
}

inline MPI_Op mpi_op(Op op) { return op == Op::Sum ? MPI_SUM : (op == Op::Min ? MPI_MIN : MPI_MAX); }

/// Reduces `values` element-wise over all ranks, in place.
template <class T>
void allreduce(std::vector<T>& values, Op op, MPI_Comm comm)
{
    check_mpi(MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), mpi_type<T>(), mpi_op(op), comm),
              "MPI_Allreduce");
}

template <class T>
[[nodiscard]] T allreduce(T value, Op op, MPI_Comm comm)
{
    check_mpi(MPI_Allreduce(MPI_IN_PLACE, &value, 1, mpi_type<T>(), mpi_op(op), comm), "MPI_Allreduce");
    return value;
}

/// Broadcasts `values` from root; other ranks' vectors are resized to match.
template <class T>
void broadcast(std::vector<T>& values, int root, MPI_Comm comm)
{
    auto n = static_cast<long long>(values.size());
    check_mpi(MPI_Bcast(&n, 1, MPI_LONG_LONG, root, comm), "MPI_Bcast");
    values.resize(static_cast<std::size_t>(n));
    check_mpi(MPI_Bcast(values.data(), static_cast<int>(n * sizeof(T)), MPI_BYTE, root, comm), "MPI_Bcast");
}

void broadcast(std::string& text, int root, MPI_Comm comm);

/// Largest message exchange_bytes posts: MPI counts are ints, so a buffer of 2 GiB or more (one
/// field of a checkpoint at ~10^8 particles per rank) goes as several messages of at most this.
inline constexpr std::size_t k_max_message_bytes = std::size_t{1} << 30;

/// Sparse all-to-all of byte buffers: send[r] goes to rank r; returns recv[r] from rank r. A
/// buffer longer than max_message goes as consecutive messages (MPI keeps their order).
/// \pre send.size() == size(comm), max_message > 0. Collective.
[[nodiscard]] std::vector<std::vector<std::byte>> exchange_bytes(const std::vector<std::vector<std::byte>>& send,
                                                                 MPI_Comm comm,
                                                                 std::size_t max_message = k_max_message_bytes);

/// Gathers every rank's bytes on root, in rank order (empty elsewhere). Collective.
[[nodiscard]] std::vector<std::byte> gather_bytes(const std::vector<std::byte>& mine, int root, MPI_Comm comm);

}  // namespace wetdem::parallel
