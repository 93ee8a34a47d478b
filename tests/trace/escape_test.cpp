// Tools outside the scene's bounds see the light that leaves it: a lamp over a small plate, and
// probes far outside the box around the two. A sphere probe of radius r at distance d from a point
// light of intensity I gathers the flux I pi r^2 / (683 d^2) (W, for r << d), whether or not the
// photons' last segment has left the scene by then.
#include "core/units.h"
#include "inspect/probe.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

TEST(PhotonEscape, ProbesFarOutsideTheSceneBoundsSeeTheLamp) {
    constexpr float kIntensity = 100.0f; // cd
    constexpr Vec3 kLamp{0, 1, 0};
    GltfBuilder b("lamp and plate");
    const int grey = b.addMaterial(MaterialDesc::lambert("grey", {0.5f, 0.5f, 0.5f}));
    b.addMeshNode("plate", mesh::quad({-0.25f, 0, 0.25f}, {0.5f, 0, 0}, {0, 0, -0.5f}), grey);
    b.addPointLight("lamp", kLamp, kIntensity);
    test::TracedScene traced(test::loadBuilt(b, "lamp and plate"), 2);
    // The box around plate and lamp is 0.5 x 1 x 0.5 m; two probes lie 20 m and 300 m away, one
    // straddles the box's side at z = 0.25.
    struct Case {
        Vec3 centre;
        float radius;
    };
    const Case cases[] = {{{20, 1, 0}, 2.0f}, {{0, 301, 0}, 30.0f}, {{0, 1, 0.4f}, 0.2f}};
    std::vector<Probe> probes;
    for (const Case& c : cases) {
        probes.emplace_back(SphereProbe{c.centre, c.radius},
                            Selection::preset(SelectionPreset::Direct), 8);
    }
    SegmentBatch batch;
    for (int p = 0; p < 8; ++p) {
        traced.tracer.trace(uint32_t(p), 250000, batch);
        for (Probe& probe : probes) {
            probe.consume(batch, traced.pool);
        }
    }
    for (size_t i = 0; i < probes.size(); ++i) {
        const float d = length(cases[i].centre - kLamp), r = cases[i].radius;
        // The exact solid angle of the sphere, 2 pi (1 - sqrt(1 - r^2/d^2)), is pi r^2/d^2 to
        // within 0.3 % for the far probes; each probe catches 2,000 photons a pass or more
        // (under 1 % standard error over the 8 passes).
        const double solidAngle = 2 * kPi * (1 - std::sqrt(1 - double(r * r) / double(d * d)));
        const double expected = kIntensity / kLumensPerWatt * solidAngle;
        if (r < 0.2f * d) {
            EXPECT_NEAR(solidAngle / (kPi * r * r / (d * d)), 1.0, 0.003);
        }
        EXPECT_NEAR(probes[i].totalFlux().y / expected, 1.0, 0.04) << "probe " << i;
    }
}

} // namespace
} // namespace ls
