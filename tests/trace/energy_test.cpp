// Energy conservation in the demo Cornell box: every photon's flux ends absorbed, escaped (the box
// is open at z = +1) or truncated; Russian roulette only moves flux between photons, so its net
// balance is zero in expectation. The emitted total equals the light's power exactly.
#include "core/units.h"
#include "scene/demo_scenes.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

TEST(Energy, AbsorbedPlusEscapedEqualsEmittedInTheCornellBox) {
    TraceSettings settings;
    settings.maxDepth = 64;
    test::TracedScene traced(test::loadBuilt(makeCornellBox(CornellLight::Area), "cornell"), 2,
                             settings);
    const EnergyTally e = traced.traceSegments(4, 500'000, [](const Segment&) {});
    const double power = kCornellFlux / kLumensPerWatt; // W per channel, 4 passes of one power each
    for (int c = 0; c < 3; ++c) {
        const double emitted = e.emitted[c];
        EXPECT_NEAR(emitted / (4 * power), 1.0, 1e-4) << "channel " << c;
        const double bookkept = e.absorbed[c] + e.escaped[c] + e.truncated[c] + e.roulette[c];
        EXPECT_NEAR(bookkept / emitted, 1.0, 1e-6) << "channel " << c;
        EXPECT_NEAR((e.absorbed[c] + e.escaped[c]) / emitted, 1.0, 0.005) << "channel " << c;
        EXPECT_LT(e.truncated[c] / emitted, 1e-4) << "channel " << c;
        EXPECT_GT(e.escaped[c] / emitted, 0.05) << "the open side lets light out";
    }
}

} // namespace
} // namespace ls
