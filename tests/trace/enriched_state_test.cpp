// The enriched photon state carried by every segment: event history, light id, last three
// objects, positions and fluxes, consistent with the path geometry.
#include "scene/demo_scenes.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

TEST(EventHistory, KeepsTheNewestFourteenEventsAndCountsAll) {
    EventHistory h;
    h.push(Event::Emission);
    h.push(Event::Specular);
    h.push(Event::Diffuse);
    EXPECT_EQ(h.toString(), "LSD");
    EXPECT_EQ(h.back(0), Event::Diffuse);
    EXPECT_EQ(h.back(2), Event::Emission);
    EXPECT_EQ(h.back(3), Event::None);
    for (int i = 0; i < 20; ++i) {
        h.push(Event::Glossy);
    }
    EXPECT_EQ(h.length(), 23);
    EXPECT_EQ(h.stored(), 14);
    EXPECT_EQ(h.toString(), std::string(14, 'G'));
    for (int i = 0; i < 300; ++i) {
        h.push(Event::Diffuse);
    }
    EXPECT_EQ(h.length(), 255) << "the count saturates";
    EXPECT_EQ(h.back(0), Event::Diffuse);
}

TEST(EnrichedState, SegmentsCarryAConsistentHistory) {
    test::TracedScene traced(test::loadBuilt(makeCornellBox(CornellLight::Area, 32, 16), "cornell"),
                             2);
    const ObjectId mirror = test::objectNamed(traced.scene, "mirror_box");
    const LightId light = 0;
    size_t segments = 0, mirrorPaths = 0;
    traced.traceSegments(1, 20000, [&](const Segment& s) {
        ++segments;
        ASSERT_EQ(s.light(), light);
        const EventHistory h = s.history();
        ASSERT_EQ(h.length(), s.interactions() + 1);
        if (h.length() <= EventHistory::kCapacity) {
            ASSERT_EQ(h.toString().front(), 'L');
        }
        ASSERT_EQ(s.stored(), std::min(3, s.interactions() + 1));
        // position(0) is the segment start; the earlier stored vertices are the path before it.
        ASSERT_EQ(s.position(0).x, s.start().x);
        if (s.interactions() >= 1) {
            ASSERT_NE(s.object(0), kNoId);
            if (s.object(0) == mirror) {
                ASSERT_EQ(h.back(), Event::Specular)
                    << "the mirror is a perfect specular reflector";
                ++mirrorPaths;
            }
        } else {
            ASSERT_EQ(s.object(0), traced.scene.lights[0].object) << "emitted by the area light";
        }
        if (s.pathEnd() != kPathEscaped) {
            ASSERT_NE(s.endObject(), kNoId);
        }
    });
    EXPECT_GT(segments, 40000u);
    EXPECT_GT(mirrorPaths, 100u);
}

} // namespace
} // namespace ls
