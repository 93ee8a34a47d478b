// glTF alphaMode on the photon and the camera paths: a plate between a sun and a floor, seen by a
// camera from above. MASK removes the plate where its alpha is below alphaCutoff; BLEND lets
// 1 - alpha of the light (and of the camera rays) pass straight through; a cut-out part of an
// emissive plate emits nothing.
#include "core/units.h"
#include "scene/test_gltf.h"
#include "sppm/camera_rays.h"
#include "sppm/render_job.h"
#include "sppm/visible_points.h"
#include "support/trace_fixture.h"
#include "trace/light_sampler.h"

#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <vector>

namespace ls {
namespace {

using namespace test;

// A Lambertian floor "floor" (y = 0, x and z in [-3, 3], of `floorAlbedo`) under a plate "plate" (y
// = 1, x and z in
// [-1, 1], u = (x + 1) / 2) of material `plate`, a sun shining straight down and a camera at
// (0, 3, 0) looking down with a 40 degree field of view, so that it sees nothing but the plate.
Scene plateOverFloor(TestGltf& t, const json& plate, float floorAlbedo = 1) {
    t.push("materials", {{"pbrMetallicRoughness",
                          {{"metallicFactor", 0},
                           {"baseColorFactor", {floorAlbedo, floorAlbedo, floorAlbedo, 1}}}}});
    t.push("materials", plate);
    t.addRoot({{"name", "floor"}, {"mesh", addHorizontalSquare(t, 0, 3, {{"material", 0}})}});
    t.addRoot({{"name", "plate"}, {"mesh", addHorizontalSquare(t, 1, 1, {{"material", 1}})}});
    addSunStraightDown(t, 1000);
    t.push("cameras",
           {{"type", "perspective"},
            {"perspective", {{"yfov", 0.6981317}, {"aspectRatio", 1}, {"znear", 0.01}}}});
    t.addRoot({{"translation", {0, 3, 0}}, {"rotation", kLookDown}, {"camera", 0}});
    return t.load();
}

// Alpha 0 for u < 0.5 and 1 for u > 0.5 under a cutoff of 0.5: two clamped texels whose bilinear
// ramp crosses 0.5 at u = 0.5, i.e. at x = 0.
json halfMaskedPlate(TestGltf& t) {
    const int texture = addPngTexture(t, 2, 1, {200, 200, 200, 0, 200, 200, 200, 255},
                                      {{"wrapS", 33071}, {"wrapT", 33071}});
    return {{"alphaMode", "MASK"},
            {"pbrMetallicRoughness",
             {{"metallicFactor", 0}, {"baseColorTexture", {{"index", texture}}}}}};
}

struct DirectHits {
    double plate = 0, floorBelowPlate = 0;
    size_t plateLeft = 0, floorBelowRight = 0; // hits on x < 0 of the plate, below x > 0 of it

    double passed() const { return floorBelowPlate / (plate + floorBelowPlate); }
};

// Sunlight reaching the plate or, through it, the floor under it (direct segments only).
DirectHits traceDirect(Scene scene) {
    TracedScene traced(std::move(scene), 2);
    const ObjectId plate = objectNamed(traced.scene, "plate");
    const ObjectId floor = objectNamed(traced.scene, "floor");
    DirectHits hits;
    traced.traceSegments(2, 200'000, [&](const Segment& s) {
        if (s.interactions() != 0) {
            return;
        }
        const Vec3 p = s.end();
        const double flux = average(s.flux());
        if (s.endObject() == plate) {
            hits.plate += flux;
            hits.plateLeft += p.x < -1e-3f;
        } else if (s.endObject() == floor && std::abs(p.x) < 1 && std::abs(p.z) < 1) {
            hits.floorBelowPlate += flux;
            hits.floorBelowRight += p.x > 1e-3f;
        }
    });
    return hits;
}

// The fraction of the camera's visible points (4 iterations of 64 x 64) that lie on the floor.
double cameraSeesFloor(const Scene& scene) {
    const Accel accel(scene);
    ThreadPool pool(2);
    const ObjectId floor = objectNamed(scene, "floor");
    VisiblePointSettings settings;
    settings.width = settings.height = 64;
    const CameraRays camera(scene.cameras.at(0), settings.width, settings.height);
    size_t onFloor = 0, total = 0;
    std::vector<VisiblePoint> points;
    for (uint32_t iteration = 0; iteration < 4; ++iteration) {
        traceVisiblePoints(accel, camera, settings, iteration, pool, points);
        for (const VisiblePoint& vp : points) {
            total += maxComponent(vp.throughput) > 0;
            onFloor += maxComponent(vp.throughput) > 0 && vp.surface.object == floor;
        }
    }
    EXPECT_EQ(total, points.size() * 4);
    return double(onFloor) / double(total);
}

TEST(AlphaMode, HalfMaskedPlatePassesHalfTheLight) {
    TestGltf t;
    const Scene scene = plateOverFloor(t, halfMaskedPlate(t));
    const DirectHits hits = traceDirect(scene);
    EXPECT_NEAR(hits.passed(), 0.5, 0.01);
    // The masked-out half is never hit; the kept half hides the floor completely.
    EXPECT_EQ(hits.plateLeft, 0u);
    EXPECT_EQ(hits.floorBelowRight, 0u);
    // The camera's 64 columns split evenly at x = 0.
    EXPECT_NEAR(cameraSeesFloor(scene), 0.5, 0.01);
}

TEST(AlphaMode, BlendPlateOfAlphaQuarterTransmitsThreeQuarters) {
    TestGltf t;
    const json plate = {
        {"alphaMode", "BLEND"},
        {"pbrMetallicRoughness", {{"metallicFactor", 0}, {"baseColorFactor", {1, 1, 1, 0.25}}}}};
    const Scene scene = plateOverFloor(t, plate);
    // About 2 x 113,000 photons meet the plate: the binomial standard error is 0.0013.
    EXPECT_NEAR(traceDirect(scene).passed(), 0.75, 0.01);
    // 16,384 camera paths: standard error 0.0034.
    EXPECT_NEAR(cameraSeesFloor(scene), 0.75, 0.015);
}

// What the camera sees of a BLEND plate over a black floor: alpha times the plate's own radiance
// rho E / pi. Camera rays and photons both stop at the plate with probability alpha, so the photon
// density there is alpha E; the gather divides it by alpha (without that: alpha^2 rho E / pi).
TEST(AlphaMode, BlendPlateShowsAlphaTimesItsRadiance) {
    constexpr float kAlpha = 0.25f, kAlbedo = 0.8f, kLux = 1000;
    TestGltf t;
    // Pure Lambert (no dielectric layer), so that rho E / pi is the closed form.
    const json plate = {
        {"alphaMode", "BLEND"},
        {"pbrMetallicRoughness",
         {{"metallicFactor", 0}, {"baseColorFactor", {kAlbedo, kAlbedo, kAlbedo, kAlpha}}}},
        {"extensions", {{"KHR_materials_specular", {{"specularFactor", 0}}}}}};
    const Scene scene = plateOverFloor(t, plate, 0);
    ThreadPool pool(2);
    RenderJob job(scene, smallRenderSettings(32, 200'000), pool);
    for (int i = 0; i < 16; ++i) {
        job.iterate();
    }
    const Image image = job.image();
    double mean = 0;
    for (int y = 0; y < 32; ++y) {
        for (int x = 0; x < 32; ++x) {
            mean += luminance(image.at(x, y)) / (32 * 32);
        }
    }
    const double expected = kAlpha * kAlbedo * (kLux / kLumensPerWatt) / kPi;
    EXPECT_NEAR(mean / expected, 1.0, 0.05) << mean << " W/(m^2 sr)";
}

TEST(AlphaMode, OpaqueIgnoresAlphaAndMaskKeepsAlphaAboveTheCutoff) {
    for (const char* mode : {"OPAQUE", "MASK"}) {
        SCOPED_TRACE(mode);
        TestGltf t;
        const json plate = {{"alphaMode", mode},
                            {"alphaCutoff", 0.2},
                            {"pbrMetallicRoughness",
                             {{"metallicFactor", 0}, {"baseColorFactor", {1, 1, 1, 0.25}}}}};
        EXPECT_EQ(traceDirect(plateOverFloor(t, plate)).floorBelowPlate, 0.0);
    }
}

// The power that photons of a lone emissive plate (1000 cd/m^2, one-sided, alpha as `alpha`
// gives) carry over two passes, whether any of them started on its left half (x < 0), and the
// power per pass that the light reports (as SceneInfo does).
struct Emitted {
    double power = 0;
    bool fromLeft = false;
    double reported = 0;
};
Emitted emittedByPlate(const std::function<json(TestGltf&)>& alpha) {
    TestGltf t;
    json plate = alpha(t);
    plate["emissiveFactor"] = {1, 1, 1};
    plate["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"] = 1000;
    t.doc["extensionsUsed"].push_back("KHR_materials_emissive_strength");
    t.push("materials", plate);
    t.addRoot({{"name", "plate"}, {"mesh", addHorizontalSquare(t, 1, 1, {{"material", 0}})}});
    TracedScene traced(t.load(), 2);
    Emitted emitted;
    const EnergyTally energy = traced.traceSegments(2, 100'000, [&](const Segment& s) {
        emitted.fromLeft |= s.interactions() == 0 && s.start().x < -1e-3f;
    });
    emitted.power = energy.emitted[1];
    emitted.reported = LightSampler(traced.scene).lightPower(0).y;
    return emitted;
}

// A cut-out part emits nothing, as camera rays see nothing there: the half-masked plate emits
// half the opaque one's power (its photons all start on the right half), a BLEND plate of alpha
// 0.3 emits 0.3 of it, and the lights report so. The opaque plate: L pi A / 683 W per pass,
// A = 4 m^2.
TEST(AlphaMode, CutOutEmissionEmitsNothing) {
    const Emitted opaque = emittedByPlate([](TestGltf&) {
        return json{{"pbrMetallicRoughness", {{"metallicFactor", 0}}}};
    });
    EXPECT_NEAR(opaque.power / (2 * 1000 * kPi * 4 / kLumensPerWatt), 1.0, 1e-3);
    EXPECT_NEAR(2 * opaque.reported / opaque.power, 1.0, 1e-3);
    const Emitted masked = emittedByPlate(halfMaskedPlate);
    EXPECT_NEAR(masked.power / opaque.power, 0.5, 0.01);
    EXPECT_FALSE(masked.fromLeft);
    // The report estimates the present share from 16 points per triangle.
    EXPECT_NEAR(masked.reported / opaque.reported, 0.5, 0.05);
    const Emitted blend = emittedByPlate([](TestGltf&) {
        return json{
            {"alphaMode", "BLEND"},
            {"pbrMetallicRoughness", {{"metallicFactor", 0}, {"baseColorFactor", {1, 1, 1, 0.3}}}}};
    });
    EXPECT_NEAR(blend.power / opaque.power, 0.3, 1e-3);
    EXPECT_NEAR(blend.reported / opaque.reported, 0.3, 1e-3);
}

} // namespace
} // namespace ls
