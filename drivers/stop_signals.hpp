#pragma once
// Stopping a run cleanly on SIGTERM, SIGINT or SIGUSR1: while a StopSignals lives, the handler
// only records the signal in a flag that the simulation watches (Simulation::watch_stop_flag);
// the run loop then writes a checkpoint and ends at the same step on every rank.
#include <csignal>
#include <iterator>

namespace wetdem::drivers {

/// Installs the handler for the life of a run and puts the previous ones back afterwards. A
/// second signal of the same kind takes its default action (SA_RESETHAND), so an impatient
/// Ctrl-C still ends the program.
class StopSignals {
public:
    StopSignals();
    ~StopSignals();
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

    /// The signal received so far (0: none), set by the handler.
    [[nodiscard]] static const volatile std::sig_atomic_t* flag() noexcept;

private:
    static constexpr int k_signals[] = {SIGTERM, SIGINT, SIGUSR1};
    struct sigaction old_[std::size(k_signals)] {};
};

/// "SIGTERM", "SIGINT", "SIGUSR1"; "a signal" for any other.
[[nodiscard]] const char* signal_name(int signo) noexcept;

}  // namespace wetdem::drivers
