#pragma once
// The progress line printed by rank 0 while a run goes on, e.g.
//   t = 0.512 / 1.500 s  step 204800  12345 steps/s  ETA 3m12s  imbalance 1.03  liquid drift 1.2e-15
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

namespace wetdem::io {

/// "45s", "3m12s", "2h05m", "3d04h"; "--" for a negative or non-finite duration.
std::string format_duration(double seconds);

/// What the caller knows at a step; the progress line only formats it.
struct ProgressSample {
    double time = 0.0;          ///< simulated time, s
    double end_time = 0.0;      ///< simulated end time, s
    std::int64_t step = 0;      ///< steps done
    double imbalance = 1.0;     ///< max / mean work over ranks (computed collectively by the caller)
    double liquid_drift = 0.0;  ///< relative drift of the total liquid volume
};

class ProgressLine {
public:
    using Clock = std::function<double()>;  ///< wall-clock seconds, monotonic

    /// Prints only if `rank` == 0, at most every `interval` wall-clock seconds (<= 0: at every call).
    /// `clock` defaults to std::chrono::steady_clock; tests pass their own.
    ProgressLine(int rank, double interval, std::ostream& out, Clock clock = {});

    /// Prints a line when `interval` has passed since the last line (or since the first call, which
    /// only starts the clock). steps/s and ETA are measured over the time since the last line.
    /// Not collective. Returns whether a line was printed.
    bool update(const ProgressSample& sample);

    /// The text of one line for a rate measured over the last interval (steps/s and simulated s per
    /// wall-clock s); without a trailing newline.
    [[nodiscard]] static std::string format(const ProgressSample& sample, double steps_per_second,
                                            double sim_seconds_per_second);

private:
    bool active_;
    double interval_;
    std::ostream* out_;
    Clock clock_;
    bool started_ = false;
    double last_wall_ = 0.0;
    double last_time_ = 0.0;
    std::int64_t last_step_ = 0;
};

}  // namespace wetdem::io
