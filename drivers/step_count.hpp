#pragma once
// Simulated times as whole time steps: round(t / dt), clamped to k_max_steps so that a huge time
// (an interval of 1e300 s, a dt of 1e-300 s) never overflows the conversion to an integer
// (std::llround of a value beyond 9.2e18 is undefined). The end of a run is refused above it
// (drivers/run_setup.cpp); an interval that long simply never comes.
#include <cmath>
#include <cstdint>

namespace wetdem::drivers {

inline constexpr std::int64_t k_max_steps = std::int64_t{1} << 62;

/// round(t / dt) clamped to [0, k_max_steps]; NaN gives 0.
[[nodiscard]] inline std::int64_t steps_of(double t, double dt) noexcept
{
    const double steps = std::round(t / dt);
    if (!(steps > 0.0)) return 0;
    return steps >= static_cast<double>(k_max_steps) ? k_max_steps : static_cast<std::int64_t>(steps);
}

}  // namespace wetdem::drivers
