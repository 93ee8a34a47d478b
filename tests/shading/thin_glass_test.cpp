// A thin wall has air on both sides: a closed thin-walled glass sphere (base colour 1) around a
// point light lets all of the light's power out, whatever the angle photons meet it at from
// inside. (With eta = ior on the back side, light beyond 41.8 degrees would be trapped for good:
// reflection inside a sphere keeps the angle of incidence.)
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

TEST(ThinWalledGlass, ClosedSphereAroundALightLetsAllPowerOut) {
    GltfBuilder b("thin_glass_sphere");
    b.addMeshNode("sphere", mesh::uvSphere(1.0f, 96, 48),
                  b.addMaterial(MaterialDesc::glass("thin_glass", 1.5f, 0.0f)));
    // Off centre: from (0.9, 0, 0) the wall is met at up to asin(0.9) = 64 degrees.
    b.addPointLight("point_light", {0.9f, 0, 0}, 10.0f);
    TraceSettings settings;
    settings.maxDepth = 128;
    test::TracedScene traced(test::loadBuilt(b, "thin glass"), 2, settings);
    ASSERT_TRUE(traced.scene.materials[0].thinWalled);
    const EnergyTally e = traced.traceSegments(2, 200'000, [](const Segment&) {});
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(e.escaped[c] / e.emitted[c], 1.0, 0.01) << "channel " << c;
        EXPECT_LT(e.truncated[c] / e.emitted[c], 1e-3) << "channel " << c;
    }
}

} // namespace
} // namespace ls
