#include "io/progress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <utility>

namespace wetdem::io {

std::string format_duration(double seconds)
{
    if (!std::isfinite(seconds) || seconds < 0.0) return "--";
    const double s = std::round(seconds);
    char buf[48];
    if (s < 60.0) std::snprintf(buf, sizeof buf, "%.0fs", s);
    else if (s < 3600.0) std::snprintf(buf, sizeof buf, "%.0fm%02.0fs", std::floor(s / 60.0), std::fmod(s, 60.0));
    else if (s < 86400.0)
        std::snprintf(buf, sizeof buf, "%.0fh%02.0fm", std::floor(s / 3600.0), std::floor(std::fmod(s, 3600.0) / 60.0));
    else if (s < 1e9)
        std::snprintf(buf, sizeof buf, "%.0fd%02.0fh", std::floor(s / 86400.0), std::floor(std::fmod(s, 86400.0) / 3600.0));
    else return "--";
    return buf;
}

ProgressLine::ProgressLine(int rank, double interval, std::ostream& out, Clock clock)
    : active_(rank == 0), interval_(interval), out_(&out), clock_(std::move(clock))
{
    if (!clock_) {
        clock_ = [] {
            using namespace std::chrono;
            return duration<double>(steady_clock::now().time_since_epoch()).count();
        };
    }
}

bool ProgressLine::update(const ProgressSample& sample)
{
    if (!active_) return false;
    const double now = clock_();
    if (!started_) {
        started_ = true;
        last_wall_ = now;
        last_time_ = sample.time;
        last_step_ = sample.step;
        if (interval_ > 0.0) return false;
    }
    const double elapsed = now - last_wall_;
    if (interval_ > 0.0 && elapsed < interval_) return false;

    const double steps_per_second = elapsed > 0.0 ? static_cast<double>(sample.step - last_step_) / elapsed : 0.0;
    const double sim_rate = elapsed > 0.0 ? (sample.time - last_time_) / elapsed : 0.0;
    *out_ << format(sample, steps_per_second, sim_rate) << '\n' << std::flush;
    last_wall_ = now;
    last_time_ = sample.time;
    last_step_ = sample.step;
    return true;
}

std::string ProgressLine::format(const ProgressSample& s, double steps_per_second, double sim_seconds_per_second)
{
    // enough decimals to see the time advance when the end time is short
    int decimals = 3;
    if (s.end_time > 0.0 && s.end_time < 1.0) decimals += static_cast<int>(std::ceil(-std::log10(s.end_time)));
    if (decimals > 9) decimals = 9;
    const double eta = sim_seconds_per_second > 0.0 ? std::max(0.0, s.end_time - s.time) / sim_seconds_per_second : -1.0;
    char buf[256];
    std::snprintf(buf, sizeof buf, "t = %.*f / %.*f s  step %lld  %.0f steps/s  ETA %s  imbalance %.2f  liquid drift %.1e",
                  decimals, s.time, decimals, s.end_time, static_cast<long long>(s.step), steps_per_second,
                  format_duration(eta).c_str(), s.imbalance, s.liquid_drift);
    return buf;
}

}  // namespace wetdem::io
