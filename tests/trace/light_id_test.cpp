// Light ids above 65,535: a photon keeps the id of the light that emitted it (the path vertex
// once stored 16 bits, and light 70,000 read as 4,464).
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

TEST(LightIds, APhotonKeepsAnIdAbove65535) {
    GltfBuilder b("many lights");
    const int floor = b.addMaterial(MaterialDesc::lambert("floor", {0.5f, 0.5f, 0.5f}));
    b.addMeshNode("floor", mesh::quad({-1, 0, 1}, {2, 0, 0}, {0, 0, -2}), floor);
    b.addPointLight("lamp", {0, 1, 0}, 100.0f);
    Scene scene = test::loadBuilt(b, "many lights");
    ASSERT_EQ(scene.lights.size(), 1u);
    // 70,000 dark lights before the lamp, which becomes light 70,000 and the only one to emit.
    Light dark = scene.lights[0];
    dark.name = "dark";
    dark.intensity = {0, 0, 0};
    constexpr LightId kLamp = 70000;
    scene.lights.insert(scene.lights.begin(), kLamp, dark);
    test::TracedScene traced(std::move(scene), 2);
    size_t segments = 0;
    traced.traceSegments(1, 2000, [&](const Segment& s) {
        ++segments;
        ASSERT_EQ(s.light(), kLamp);
    });
    EXPECT_GT(segments, 1000u);
}

} // namespace
} // namespace ls
