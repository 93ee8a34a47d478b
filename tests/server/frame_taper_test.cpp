// The grid of tapered frames (server/frame_taper.h): full rate for a third of a second, steps
// about a tenth of the view's age after that, one a second from 10 s, and a new grid for every
// scene version.
#include "server/frame_taper.h"

#include <cmath>
#include <gtest/gtest.h>
#include <set>

namespace ls::server {
namespace {

// Distinct steps met from `from` to `to` seconds of age, sampled every millisecond.
size_t stepsBetween(double from, double to) {
    std::set<uint64_t> steps;
    for (double age = from; age < to; age += 0.001) {
        steps.insert(taperStep(7, age));
    }
    return steps.size();
}

TEST(FrameTaper, StepsGrowWithTheViewsAgeThenStayAtOneSecond) {
    EXPECT_EQ(stepsBetween(0, 1.0 / 3.0), 10u); // 30 per second
    EXPECT_NEAR(double(stepsBetween(2, 4)), 1 + std::log(2) / std::log(1.1), 1.0);
    EXPECT_EQ(stepsBetween(20, 30), 10u); // one a second
    uint64_t last = 0;
    for (double age = 0; age < 40; age += 0.01) {
        const uint64_t step = taperStep(7, age);
        EXPECT_GE(step, last) << age;
        last = step;
    }
}

TEST(FrameTaper, ANewSceneVersionStartsANewGridAndBadAgesCountAsZero) {
    EXPECT_GT(taperStep(8, 0), taperStep(7, 1e6));
    EXPECT_EQ(taperStep(7, -1), taperStep(7, 0));
    EXPECT_EQ(taperStep(7, std::nan("")), taperStep(7, 0));
}

} // namespace
} // namespace ls::server
