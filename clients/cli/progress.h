// Progress reporting for long runs: a one-line bar with percentage, rate and ETA on a terminal,
// and a plain line every few seconds otherwise (logs of render-farm jobs).
#pragma once

#include <chrono>
#include <string>

namespace ls::cli {

class Progress {
public:
    explicit Progress(std::string label);
    // fraction in [0, 1]; detail is shown after the bar (e.g. "iteration 12/64, 1.9 M photons/s").
    void update(double fraction, const std::string& detail);
    void finish();

private:
    std::string label_;
    bool terminal_;
    std::chrono::steady_clock::time_point start_;
    std::chrono::steady_clock::time_point lastPrint_;
};

// "1.23 s", "4 min 05 s" etc.
std::string formatDuration(double seconds);

} // namespace ls::cli
