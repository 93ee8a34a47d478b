// Energy conservation in the demo Cornell box: every photon's flux ends absorbed, escaped (the box
// is open at z = +1) or truncated; Russian roulette only moves flux between photons, so its net
// balance is zero in expectation. The emitted total equals the light's power exactly, also in a
// pass cut short.
#include "core/units.h"
#include "scene/demo_scenes.h"
#include "support/trace_fixture.h"

#include <atomic>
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

// A pass cut short (a camera change) keeps its first eighth of photons, the same paths as in the
// full pass, and scales their flux so that the pass still emits the light's power.
TEST(Energy, APassCutShortStandsForTheWholePass) {
    test::TracedScene traced(test::loadBuilt(makeCornellBox(CornellLight::Area), "cornell"), 2);
    constexpr uint64_t kPhotons = 64 * 1024; // 64 blocks of 1,024
    SegmentBatch full, cut;
    traced.tracer.trace(3, kPhotons, full);
    const std::atomic<bool> cutShort{true};
    traced.tracer.trace(3, kPhotons, cut, &cutShort);
    EXPECT_EQ(full.photonCount, kPhotons);
    ASSERT_EQ(cut.photonCount, kPhotons / 8);
    const double power = kCornellFlux / kLumensPerWatt;
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(cut.energy.emitted[c] / power, 1.0, 1e-4) << "channel " << c;
    }
    const PhotonBlock &a = full.blocks[0], &b = cut.blocks[0];
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    for (size_t v = 0; v < a.vertices.size(); ++v) {
        EXPECT_EQ(a.vertices[v].position.x, b.vertices[v].position.x);
        EXPECT_NEAR(b.vertices[v].flux.y, 8 * a.vertices[v].flux.y, 1e-6f * a.vertices[v].flux.y);
    }
    EXPECT_TRUE(cut.blocks[8].vertices.empty()) << "blocks after the first eighth are skipped";
}

} // namespace
} // namespace ls
