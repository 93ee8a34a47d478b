// Selection on a traced pass of the demo Cornell box: expressions against the segment state they
// describe ("L D", "L", caustic, light and object restrictions on the mirror box).
#include "scene/demo_scenes.h"
#include "select/selection.h"
#include "support/trace_fixture.h"

#include <functional>
#include <gtest/gtest.h>

namespace ls {
namespace {

TEST(CornellSelection, ExpressionsSelectTheSegmentsTheyDescribe) {
    test::TracedScene traced(test::loadBuilt(makeCornellBox(CornellLight::Area, 32, 16), "cornell"),
                             2);
    const Scene& scene = traced.scene;
    const ObjectId mirror = test::objectNamed(scene, "mirror_box");
    const auto storedAt = [mirror](const Segment& s, int k) {
        return k < s.stored() && s.interactions() > k && s.object(k) == mirror;
    };
    struct Check {
        Selection selection;
        std::function<bool(const Segment&)> expected;
        size_t accepted = 0;
    };
    Check checks[] = {
        {Selection::expression("L D", scene),
         [](const Segment& s) {
             return s.interactions() == 1 && s.history().back() == Event::Diffuse;
         }},
        {Selection::expression("L", scene), [direct = Selection::preset(SelectionPreset::Direct)](
                                                const Segment& s) { return direct.accepts(s); }},
        {Selection::expression("L .* [ST]", scene),
         [caustic = Selection::preset(SelectionPreset::Caustic)](const Segment& s) {
             return caustic.accepts(s);
         }},
        {Selection::expression("L<area_light> .*", scene), [](const Segment&) { return true; }},
        {Selection::expression("L .* <mirror_box>", scene),
         [&](const Segment& s) { return storedAt(s, 0); }},
        {Selection::expression("L .* <mirror_box> .", scene),
         [&](const Segment& s) { return storedAt(s, 1); }},
        {Selection::expression("L .* S<mirror_box> . .", scene),
         [&](const Segment& s) { return storedAt(s, 2); }},
        {Selection::expression("L .* <" + std::to_string(mirror) + "> D", scene),
         [&](const Segment& s) { return storedAt(s, 1) && s.history().back() == Event::Diffuse; }},
        // The 4th last interaction is not stored: a restriction there never holds.
        {Selection::expression("L .* <mirror_box> . . .", scene),
         [](const Segment&) { return false; }},
    };
    size_t segments = 0, fourBounces = 0;
    traced.traceSegments(1, 20000, [&](const Segment& s) {
        ++segments;
        fourBounces += s.interactions() >= 4 ? 1 : 0;
        for (Check& check : checks) {
            const bool accepted = check.selection.accepts(s);
            ASSERT_EQ(accepted, check.expected(s))
                << check.selection.description() << " on " << s.history().toString();
            check.accepted += accepted ? 1 : 0;
        }
    });
    EXPECT_GT(segments, 40000u);
    EXPECT_GT(fourBounces, 1000u);
    for (const Check& check : checks) {
        const bool never = check.selection.description() == "L .* <mirror_box> . . .";
        EXPECT_EQ(check.accepted == 0, never) << check.selection.description();
    }
}

} // namespace
} // namespace ls
