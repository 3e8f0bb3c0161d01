#pragma once
// Wall-clock time per phase of a step, for --profile. Phases are fixed; adding one means adding
// a name to k_phase_names.
#include <array>
#include <chrono>

namespace wetdem {

enum class Phase { Integrate, Halo, Rebuild, Pairs, Gather, Walls, Liquid, Audit, Output, Count };
constexpr std::array<const char*, static_cast<int>(Phase::Count)> k_phase_names{
    {"integrate", "halo update", "rebuild (migrate, halo, neighbour list)", "pairs", "pair force gather (partner-id order)", "walls", "liquid events and reconciliation", "audits", "output"}};

class PhaseTimer {
public:
    /// Adds the time since the previous mark to `phase`.
    void mark(Phase phase) noexcept
    {
        const auto now = std::chrono::steady_clock::now();
        seconds_[static_cast<int>(phase)] += std::chrono::duration<double>(now - last_).count();
        last_ = now;
    }
    /// Starts a new interval without charging it to any phase.
    void restart() noexcept { last_ = std::chrono::steady_clock::now(); }
    [[nodiscard]] double seconds(Phase phase) const noexcept { return seconds_[static_cast<int>(phase)]; }

private:
    std::array<double, static_cast<int>(Phase::Count)> seconds_{};
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace wetdem
