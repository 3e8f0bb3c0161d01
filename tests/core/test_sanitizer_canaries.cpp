// Canaries of the sanitizer stage (scripts/sanitize): one deliberate bug of each kind the stage
// must catch. Hidden ([.]), compiled only into an ASan build (-DWETDEM_SANITIZE=ON), and run by
// scripts/sanitize one at a time, which requires each to end in the sanitizer report named in
// its tag, with this file in the report's stack. That proves the options reach the ranks, that
// a report fails the run, and that .ci/lsan.supp hides no leak of wetdem's, not even one
// allocated inside an MPI call.
#include <catch2/catch.hpp>
#include <mpi.h>

#if defined(__SANITIZE_ADDRESS__)

#include <cstdint>
#include <limits>
#include <vector>

namespace {

// volatile keeps the compiler from proving the bugs away.
volatile std::size_t canary_index = 8;
volatile int canary_int_max = std::numeric_limits<int>::max();
void* volatile canary_sink = nullptr;

[[gnu::noinline]] void lose_a_block() { canary_sink = new std::uint64_t[8]; canary_sink = nullptr; }

} // namespace

TEST_CASE("Sanitizer canary: a heap block never freed", "[.][sanitizer_canary][canary_leak]")
{
    lose_a_block();
    CHECK(canary_sink == nullptr);
}

TEST_CASE("Sanitizer canary: a communicator never freed", "[.][sanitizer_canary][canary_mpi_leak]")
{
    MPI_Comm copy = MPI_COMM_NULL;
    MPI_Comm_dup(MPI_COMM_WORLD, &copy);
    CHECK(copy != MPI_COMM_NULL);
}

TEST_CASE("Sanitizer canary: a read past the end of a vector", "[.][sanitizer_canary][canary_overflow]")
{
    std::vector<double> v(canary_index, 1.0);
    const double past_end = v.data()[canary_index];
    CHECK(past_end == 1.0);
}

TEST_CASE("Sanitizer canary: a signed integer overflow", "[.][sanitizer_canary][canary_ub]")
{
    const int big = canary_int_max;
    const int wrapped = big + 1;
    CHECK(wrapped < big);
}

#endif
