// The stop-signal handler and its flag (drivers/stop_signals.hpp).
#include "drivers/stop_signals.hpp"

namespace wetdem::drivers {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void record_stop_signal(int signo) { g_stop_signal = signo; }

}  // namespace

StopSignals::StopSignals()
{
    g_stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = record_stop_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    for (std::size_t k = 0; k < std::size(k_signals); ++k) sigaction(k_signals[k], &action, &old_[k]);
}

StopSignals::~StopSignals()
{
    for (std::size_t k = 0; k < std::size(k_signals); ++k) sigaction(k_signals[k], &old_[k], nullptr);
}

const volatile std::sig_atomic_t* StopSignals::flag() noexcept { return &g_stop_signal; }

const char* signal_name(int signo) noexcept
{
    switch (signo) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGUSR1: return "SIGUSR1";
    default: return "a signal";
    }
}

}  // namespace wetdem::drivers
