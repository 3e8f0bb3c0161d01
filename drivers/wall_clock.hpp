#pragma once
// Wall-clock seconds for the run's own timings (steps per second, output cost, run time).
#include <chrono>

namespace wetdem::drivers {

/// Seconds on a monotonic clock (std::chrono::steady_clock); only differences mean anything.
[[nodiscard]] inline double wall_clock()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace wetdem::drivers
