// KHR_materials_volume attenuation: Beer-Lambert inside a solid. A glass slab of thickness d
// (n = 1.5) under a directional light at normal incidence is a one-dimensional problem: with
// R = 0.04, T = 1 - R and tau = exp(-sigma d), summing the internal reflections, it transmits
// T^2 tau / (1 - R^2 tau^2), reflects R + T^2 R tau^2 / (1 - R^2 tau^2) and absorbs the rest of
// the power that meets it.
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

TEST(VolumeAttenuation, SlabAbsorbsByBeerLambertBetweenItsFaces) {
    constexpr float kThickness = 0.5f;
    GltfBuilder b("absorbing_slab");
    b.addMeshNode("slab", mesh::box({-1, 0, -1}, {1, kThickness, 1}),
                  b.addMaterial(MaterialDesc::glass("glass", 1.5f, kThickness)));
    b.addDirectionalLight("sun", {0, -1, 0}, 1000.0f);
    Scene scene = test::loadBuilt(b, "absorbing slab");
    // attenuationColor (0.5, 0.25, 1) at attenuationDistance d.
    const Rgb tau{0.5f, 0.25f, 1.0f};
    for (int c = 0; c < 3; ++c) {
        scene.materials[0].attenuation[c] = -std::log(tau[c]) / kThickness;
    }
    TraceSettings settings;
    settings.maxDepth = 64;
    test::TracedScene traced(std::move(scene), 2, settings);
    const ObjectId slab = test::objectNamed(traced.scene, "slab");
    double meeting[3] = {};
    const EnergyTally e = traced.traceSegments(2, 200'000, [&](const Segment& s) {
        if (s.interactions() == 0 && s.endObject() == slab) {
            for (int c = 0; c < 3; ++c) {
                meeting[c] += s.flux()[c];
            }
        }
    });
    const double r = 0.04, t = 1 - r;
    for (int c = 0; c < 3; ++c) {
        const double k = tau[c];
        const double transmitted = t * t * k / (1 - r * r * k * k);
        const double reflected = r + t * t * r * k * k / (1 - r * r * k * k);
        const double absorbed = 1 - transmitted - reflected;
        EXPECT_NEAR(e.absorbed[c] / meeting[c], absorbed, 0.01) << "channel " << c;
    }
    EXPECT_LT(e.absorbed[2] / meeting[2], 1e-6) << "attenuationColor 1 absorbs nothing";
}

} // namespace
} // namespace ls
