// The environment light against closed forms: the map look-up and rotation, exact power
// bookkeeping, a white furnace under a uniform environment (a sphere probe reads 4 pi L wherever
// it is, since a white diffuse ball reflects exactly the radiance it receives), and a map with
// one bright polar cap whose irradiance on a level disc is that of a disc source,
// E = pi L sin^2(alpha).
#include "core/units.h"
#include "inspect/probe.h"
#include "scene/scene_environment.h"
#include "support/trace_fixture.h"
#include "trace/light_sampler.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

// A scene of `material` geometry: a ball of radius 0.5 at the origin and two small plates at
// opposite corners of [-2, 2]^3 that widen the bounds (the bounding sphere then has radius
// 2 sqrt(3) x 1.01, so probes near the ball lie well inside the photons' disc).
Scene ballScene(const MaterialDesc& material) {
    GltfBuilder b("environment test");
    const int m = b.addMaterial(material);
    b.addMeshNode("ball", mesh::uvSphere(0.5f, 64, 32), m);
    b.addMeshNode("corner_lo", mesh::quad({-2, -2, -2}, {0.01f, 0, 0}, {0, 0, 0.01f}), m);
    b.addMeshNode("corner_hi", mesh::quad({2, 2, 2}, {-0.01f, 0, 0}, {0, 0, -0.01f}), m);
    return test::loadBuilt(b, "environment test");
}

Environment uniform(Rgb nits) {
    Environment e;
    e.map = constantEnvironmentMap(nits);
    return e;
}

TEST(EnvironmentMap, LooksUpTexelsInBlenderAndThreeJsOrientationAndRotates) {
    auto map = std::make_shared<EnvironmentMap>();
    map->width = 4, map->height = 2;
    map->radiance.resize(8);
    for (int i = 0; i < 8; ++i) {
        map->radiance[size_t(i)] = Rgb{float(i), 0, 0};
    }
    Environment e;
    e.map = map;
    // Row 0 is the upper hemisphere; column u = 1/2 + atan2(z, x) / (2 pi).
    EXPECT_EQ(e.texel(normalize(Vec3{1, 0.1f, 0.01f})), 2u) << "+X is the image centre";
    EXPECT_EQ(e.texel(normalize(Vec3{-1, 0.1f, 0.01f})), 3u) << "-X is the right edge";
    EXPECT_EQ(e.texel(normalize(Vec3{-1, 0.1f, -0.01f})), 0u) << "... and the left edge";
    EXPECT_EQ(e.texel(normalize(Vec3{-0.01f, 0.1f, 1})), 3u) << "+Z is three quarters across";
    EXPECT_EQ(e.texel(normalize(Vec3{-0.01f, -0.1f, 1})), 7u) << "below the horizon: row 1";
    // Turning the map by +90 degrees about +Y (+X towards -Z) brings what +X saw to -Z.
    e.rotation = kPi / 2;
    EXPECT_EQ(e.texel(normalize(Vec3{0.01f, 0.1f, -1})), 2u);
    EXPECT_FLOAT_EQ(e.radiance(normalize(Vec3{0.01f, 0.1f, -1})).x, 2.0f);
    e.strength = 3;
    EXPECT_FLOAT_EQ(e.radiance(normalize(Vec3{0.01f, 0.1f, -1})).x, 6.0f);
    // direction() inverts texel(): the middle of every texel maps back to it.
    for (int row = 0; row < 2; ++row) {
        for (int column = 0; column < 4; ++column) {
            const float cosTheta = row == 0 ? 0.5f : -0.5f;
            const Vec3 d = e.direction((float(column) + 0.5f) / 4, cosTheta);
            EXPECT_EQ(e.texel(d), size_t(row * 4 + column)) << row << " " << column;
        }
    }
}

TEST(EnvironmentLight, IsALightNamedEnvironmentWithExactPower) {
    constexpr float kNits = 2.0f;
    Scene scene = ballScene(MaterialDesc::lambert("white", {1, 1, 1}));
    setEnvironment(scene, uniform({kNits, kNits, kNits}));
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_EQ(scene.lights[0].name, "Environment");
    EXPECT_EQ(scene.lights[0].type, LightType::Environment);
    const LightSampler sampler(scene);
    // Power into the bounding sphere: pi R^2 x (4 pi L) / 683.
    const double radius = 0.5 * scene.bounds.diagonal() * 1.01;
    const double expected = kPi * radius * radius * 4 * kPi * kNits / kLumensPerWatt;
    EXPECT_NEAR(sampler.lightPower(0).y / expected, 1.0, 1e-5);
    // Switching it off keeps the light and its id, with no power.
    setEnvironment(scene, Environment{});
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_TRUE(LightSampler(scene).empty());
}

TEST(EnvironmentLight, WhiteFurnaceSphereProbeReadsFourPiL) {
    constexpr float kNits = 2.0f;
    Scene scene = ballScene(MaterialDesc::lambert("white", {1, 1, 1}));
    setEnvironment(scene, uniform({kNits, kNits, kNits}));
    TraceSettings settings;
    settings.maxDepth = 64;
    test::TracedScene traced(std::move(scene), 2, settings);
    // Beside the ball, and above it where the ball hides a large part of the sky: the furnace
    // makes both read the same.
    Probe beside(SphereProbe{{1.0f, 0, 0}, 0.3f}, Selection::preset(SelectionPreset::All), 8);
    Probe above(SphereProbe{{0, 0.9f, 0}, 0.3f}, Selection::preset(SelectionPreset::All), 8);
    Probe direct(SphereProbe{{0, 0.9f, 0}, 0.3f}, Selection::preset(SelectionPreset::Direct), 8);
    SegmentBatch batch;
    constexpr int kPasses = 8;
    EnergyTally energy;
    for (int p = 0; p < kPasses; ++p) {
        traced.tracer.trace(uint32_t(p), 500000, batch);
        beside.consume(batch, traced.pool);
        above.consume(batch, traced.pool);
        direct.consume(batch, traced.pool);
        energy.add(batch.energy);
    }
    // The photons' disc holds pi R^2 / (pi 0.3^2) = 150 probe cross-sections, so 4 M photons
    // give about 27,000 hits per probe: 0.6 % standard error.
    const double expected = 4 * kPi * kNits / kLumensPerWatt;
    EXPECT_NEAR(beside.irradiance().y / expected, 1.0, 0.025);
    EXPECT_NEAR(above.irradiance().y / expected, 1.0, 0.025);
    // Without the light the ball reflects, the probe above sees the sky less the ball's solid
    // angle as seen from its centre, 2 pi (1 - sqrt(1 - (0.5 / 0.9)^2)): clearly less.
    const double ball = 2 * kPi * (1 - std::sqrt(1 - (0.5 / 0.9) * (0.5 / 0.9)));
    EXPECT_LT(direct.irradiance().y / expected, 1 - 0.5 * ball / (4 * kPi));
    EXPECT_NEAR(energy.absorbed[1] / energy.emitted[1], 0.0, 1e-3) << "a white furnace";
}

TEST(EnvironmentLight, BrightPolarCapLightsALevelDiscLikeADiscSource) {
    // A 64 x 32 map, black but for its top row: a cap of half-angle alpha = pi / 32 around +Y.
    constexpr int kWidth = 64, kHeight = 32;
    constexpr float kCapNits = 500.0f;
    auto map = std::make_shared<EnvironmentMap>();
    map->width = kWidth, map->height = kHeight;
    map->radiance.assign(size_t(kWidth * kHeight), Rgb{});
    for (int x = 0; x < kWidth; ++x) {
        map->radiance[size_t(x)] = {kCapNits, kCapNits, kCapNits};
    }
    Environment environment;
    environment.map = map;
    environment.rotation = 0.7f; // turning about the axis changes nothing
    Scene scene = ballScene(MaterialDesc::lambert("black", {0, 0, 0}));
    setEnvironment(scene, environment);
    test::TracedScene traced(std::move(scene), 2);
    // Level discs beside the ball, facing up: their front sees the whole cap.
    Probe disc(DiscProbe{{1.2f, 0.2f, 0}, {0, 1, 0}, 0.4f, DiscSide::Front},
               Selection::preset(SelectionPreset::All), 8);
    Probe under(DiscProbe{{1.2f, 0.2f, 0}, {0, 1, 0}, 0.4f, DiscSide::Back},
                Selection::preset(SelectionPreset::All), 8);
    SegmentBatch batch;
    uint64_t outsideTheCap = 0;
    const float capCos = std::cos(kPi / kHeight + 1e-4f);
    for (int p = 0; p < 4; ++p) {
        traced.tracer.trace(uint32_t(p), 500000, batch);
        disc.consume(batch, traced.pool);
        under.consume(batch, traced.pool);
        batch.forEachSegment([&](const Segment& s) {
            if (s.interactions() == 0) {
                const Vec3 d = normalize(s.end() - s.start());
                outsideTheCap += -d.y < capCos;
            }
        });
    }
    EXPECT_EQ(outsideTheCap, 0u) << "photons come only from texels that shine";
    const double sinAlpha = std::sin(kPi / kHeight);
    const double expected = kPi * kCapNits * sinAlpha * sinAlpha / kLumensPerWatt;
    // About 6 % of the photons cross the disc (2 M photons: 0.3 % standard error).
    EXPECT_NEAR(disc.irradiance().y / expected, 1.0, 0.02);
    EXPECT_EQ(under.totalFlux().y, 0.0f) << "nothing comes from below a black ball's scene";
}

} // namespace
} // namespace ls
