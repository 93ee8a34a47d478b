// Photon emission of every light type: the emitted flux equals the light's power (exactly or in
// expectation), spot photons stay in the outer cone, directional photons travel parallel from a
// disc that covers the scene, emissive photons leave the front face cosine-distributed, and a
// textured emitter reports the power of the texels its UVs cover.
#include "core/rng.h"
#include "core/units.h"
#include "scene/test_gltf.h"
#include "support/trace_fixture.h"
#include "trace/light_sampler.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

GltfBuilder floorWith(const std::function<void(GltfBuilder&)>& addLight) {
    GltfBuilder b("light test");
    const int floor = b.addMaterial(MaterialDesc::lambert("floor", {0.5f, 0.5f, 0.5f}));
    b.addMeshNode("floor", mesh::quad({-2, 0, 2}, {4, 0, 0}, {0, 0, -4}), floor);
    addLight(b);
    return b;
}

struct EmissionStats {
    double totalX = 0; // mean photon flux, red channel (W)
    std::vector<PhotonEmission> photons;
};

EmissionStats emit(const LightSampler& sampler, int n) {
    EmissionStats s;
    Rng rng(4, 2);
    for (int i = 0; i < n; ++i) {
        float u[6];
        for (float& x : u) {
            x = rng.uniform();
        }
        s.photons.push_back(sampler.sample(u));
        s.totalX += double(s.photons.back().flux.x) / n;
    }
    return s;
}

TEST(LightSampler, PointLightIsIsotropicWithPowerFourPiI) {
    const Scene scene = test::loadBuilt(floorWith([](GltfBuilder& b) {
                                            b.addPointLight("lamp", {0, 1, 0}, 5.0f);
                                        }),
                                        "p");
    const LightSampler sampler(scene);
    const float power = 4 * kPi * 5.0f / kLumensPerWatt;
    EXPECT_NEAR(sampler.totalPower().x, power, 1e-6f);
    const EmissionStats s = emit(sampler, 100000);
    EXPECT_NEAR(s.totalX / power, 1.0f, 1e-4f);
    double meanY = 0;
    for (const auto& p : s.photons) {
        meanY += p.direction.y / 100000.0;
    }
    EXPECT_NEAR(meanY, 0.0, 0.006); // sd of a uniform cosine is 1/sqrt(3): 5 standard errors
}

TEST(LightSampler, SpotLightStaysInItsConeAndEmitsItsPower) {
    const float inner = 0.3f, outer = 0.6f;
    const Scene scene =
        test::loadBuilt(floorWith([&](GltfBuilder& b) {
                            b.addSpotLight("spot", {0, 1, 0}, {0, -1, 0}, 8.0f, inner, outer);
                        }),
                        "s");
    const LightSampler sampler(scene);
    const EmissionStats s = emit(sampler, 400000);
    for (const auto& p : s.photons) {
        ASSERT_GE(-p.direction.y, std::cos(outer) - 1e-5f);
    }
    // Power = 2 pi I [(1 - cos inner) + (cos inner - cos outer) / 3]; the sampler's mean flux
    // must match it (relative standard error below 0.1 % here).
    const float expected = 2 * kPi * 8.0f / kLumensPerWatt *
                           ((1 - std::cos(inner)) + (std::cos(inner) - std::cos(outer)) / 3);
    EXPECT_NEAR(sampler.totalPower().x / expected, 1.0f, 1e-5f);
    EXPECT_NEAR(s.totalX / expected, 1.0f, 0.005f);
}

// Blender exports a spot of size S and blend B as outer = S / 2, inner = outer (1 - B). Its
// intensity profile must be KHR_lights_punctual's: I t^2 with t = (cos theta - cos outer) /
// (cos inner - cos outer) clamped to [0, 1] (linear in the cosine, then squared).
TEST(LightSampler, SpotFalloffIsTheGltfOneForBlendersCones) {
    constexpr float kIntensity = 8.0f;
    const float outer = 0.5f * 1.0471976f, inner = outer * (1 - 0.15f); // 60 degrees, blend 0.15
    const Scene scene =
        test::loadBuilt(floorWith([&](GltfBuilder& b) {
                            b.addSpotLight("spot", {0, 1, 0}, {0, -1, 0}, kIntensity, inner, outer);
                        }),
                        "s");
    const LightSampler sampler(scene);
    constexpr int kPhotons = 1000000;
    const EmissionStats s = emit(sampler, kPhotons);
    const double cosO = std::cos(outer), cosI = std::cos(inner);
    // Eight bins across the rim and one in the core, each by the cosine.
    constexpr int kBins = 8;
    std::vector<double> rim(kBins, 0.0);
    double core = 0;
    for (const PhotonEmission& p : s.photons) {
        const double c = -p.direction.y;
        if (c >= cosI) {
            core += double(p.flux.x) / kPhotons;
        } else {
            rim[size_t(std::clamp(int((c - cosO) / (cosI - cosO) * kBins), 0, kBins - 1))] +=
                double(p.flux.x) / kPhotons;
        }
    }
    const double intensity = kIntensity / kLumensPerWatt;
    EXPECT_NEAR(core / (2 * kPi * (1 - cosI)) / intensity, 1.0, 0.01);
    for (int k = 0; k < kBins; ++k) {
        // The mean of t^2 over a bin of t in [k/8, (k+1)/8].
        const double t0 = double(k) / kBins, t1 = double(k + 1) / kBins;
        const double expected = intensity * (t1 * t1 * t1 - t0 * t0 * t0) / (3 * (t1 - t0));
        const double measured = rim[size_t(k)] / (2 * kPi * (cosI - cosO) / kBins);
        EXPECT_NEAR(measured / expected, 1.0, k == 0 ? 0.1 : 0.03) << "bin " << k;
    }
}

// Blender's blend 0 gives inner = outer, which the specification does not allow: it loads as a
// hard-edged spot with a warning. Its rim is 1e-3 wide in the cosine, so it emits
// 2 pi I (1 - cos outer - 2/3 x 1e-3).
TEST(LightSampler, HardEdgedSpotFromBlendZeroLoads) {
    const float outer = 0.4f;
    const Scene scene =
        test::loadBuilt(floorWith([&](GltfBuilder& b) {
                            b.addSpotLight("spot", {0, 1, 0}, {0, -1, 0}, 8.0f, outer, outer);
                        }),
                        "s");
    ASSERT_EQ(scene.lights.size(), 1u);
    EXPECT_FALSE(scene.warnings.empty());
    const LightSampler sampler(scene);
    const EmissionStats s = emit(sampler, 200000);
    const float expected =
        2 * kPi * 8.0f / kLumensPerWatt * (1 - std::cos(outer) - 2.0f / 3.0f * 1e-3f);
    EXPECT_NEAR(sampler.totalPower().x / expected, 1.0f, 1e-4f);
    EXPECT_NEAR(s.totalX / expected, 1.0f, 0.01f);
}

TEST(LightSampler, DirectionalLightCoversTheSceneWithParallelRays) {
    const Vec3 dir = normalize(Vec3{0.3f, -1, 0.2f});
    const Scene scene = test::loadBuilt(
        floorWith([&](GltfBuilder& b) { b.addDirectionalLight("sun", dir, 100.0f); }), "d");
    const LightSampler sampler(scene);
    const EmissionStats s = emit(sampler, 20000);
    const Vec3 c = scene.bounds.centre();
    const float radius = 0.5f * scene.bounds.diagonal();
    for (const auto& p : s.photons) {
        ASSERT_NEAR(dot(p.direction, dir), 1.0f, 1e-5f);
        // Starts outside the bounding sphere, on the light's side.
        ASSERT_LT(dot(p.origin - c, dir), -radius);
    }
    // Irradiance on a plane facing the light = E / 683: power over the disc area.
    const double discRadius = 1.01 * radius; // the sampler's documented margin
    EXPECT_NEAR(sampler.totalPower().x / (kPi * discRadius * discRadius), 100.0 / kLumensPerWatt,
                1e-3);
}

TEST(LightSampler, EmissiveQuadEmitsFromItsFrontWithCosineDistribution) {
    GltfBuilder b("emitter");
    const int m = b.addMaterial(MaterialDesc::emitter("light", 10.0f));
    b.addMeshNode("panel", mesh::quad({-0.5f, 1, -0.5f}, {1, 0, 0}, {0, 0, 1}), m); // normal -Y
    const Scene scene = test::loadBuilt(b, "e");
    ASSERT_EQ(scene.lights.size(), 1u);
    const LightSampler sampler(scene);
    EXPECT_NEAR(sampler.totalPower().x, kPi * 10.0f * 1.0f / kLumensPerWatt, 1e-5f);
    const EmissionStats s = emit(sampler, 100000);
    double meanCos = 0;
    for (const auto& p : s.photons) {
        ASSERT_LT(p.direction.y, 0.0f);
        ASSERT_NEAR(p.origin.y, 1.0f, 1e-5f);
        ASSERT_EQ(p.object, scene.lights[0].object);
        meanCos += -p.direction.y / 100000.0;
    }
    EXPECT_NEAR(meanCos, 2.0 / 3.0, 0.004); // 5 standard errors (sd 0.236)
    EXPECT_NEAR(s.totalX / sampler.totalPower().x, 1.0f, 1e-4f);
}

// An emissive texture whose UVs cover only its white half (KHR_texture_transform scales u by 0.25
// on a clamped white | black texture): the light reports the plate's full power L pi A / 683, as
// its photons carry, not the half that the whole texture's mean would give.
TEST(LightSampler, TexturedEmitterReportsThePowerOfTheTexelsItsUvsCover) {
    test::TestGltf t;
    const int texture = test::addPngTexture(t, 2, 1, {255, 255, 255, 255, 0, 0, 0, 255},
                                            {{"wrapS", 33071}, {"wrapT", 33071}});
    t.doc["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_emissive_strength"};
    const test::json scaled = {{"scale", {0.25, 1}}};
    t.push("materials",
           {{"emissiveFactor", {1, 1, 1}},
            {"emissiveTexture",
             {{"index", texture}, {"extensions", {{"KHR_texture_transform", scaled}}}}},
            {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 100}}}}}});
    t.addRoot({{"name", "plate"}, {"mesh", test::addHorizontalSquare(t, 0, 1, {{"material", 0}})}});
    const Scene scene = t.load();
    const LightSampler sampler(scene);
    const double expected = 100 * kPi * 4 / kLumensPerWatt;
    EXPECT_NEAR(sampler.lightPower(0).x / expected, 1.0, 1e-3);
    EXPECT_NEAR(emit(sampler, 20'000).totalX / expected, 1.0, 1e-3);
}

} // namespace
} // namespace ls
