// The grid of tapered frames; see frame_taper.h.
#include "server/frame_taper.h"

#include <algorithm>
#include <cmath>

namespace ls::server {

namespace {

constexpr double kFullRateHz = 30; // below a third of a second, 0.1 x age < 1 / 30 s
constexpr double kGrowth = 1.1;    // step k+1 is 10 % longer than step k
constexpr double kSteadyAge = 10;  // s: from here on one step per second
constexpr double kTaperStart = 1.0 / 3.0;

uint64_t stepOfAge(double age) {
    if (age < kTaperStart) {
        return uint64_t(std::floor(age * kFullRateHz));
    }
    const uint64_t fullRateSteps = uint64_t(kTaperStart * kFullRateHz);
    const auto taperedSteps = [](double a) {
        return uint64_t(std::floor(std::log(a / kTaperStart) / std::log(kGrowth)));
    };
    if (age < kSteadyAge) {
        return fullRateSteps + taperedSteps(age);
    }
    return fullRateSteps + taperedSteps(kSteadyAge) + 1 + uint64_t(std::floor(age - kSteadyAge));
}

} // namespace

uint64_t taperStep(uint64_t sceneVersion, double ageSeconds) {
    const double age = std::isfinite(ageSeconds) ? std::max(0.0, ageSeconds) : 0.0;
    return (sceneVersion << 32) | (stepOfAge(age) & 0xffffffffu);
}

} // namespace ls::server
