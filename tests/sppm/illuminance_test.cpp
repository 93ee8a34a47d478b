// The light-meter reading of SPPM: under a point light of I cd at height h, the illuminance at
// the visible point straight below reads I / h^2 lux within 3 %, and the floor's radiance is
// rho E / pi there, times cos(tilt) when its shading normals are tilted.
#include "core/units.h"
#include "sppm/render_job.h"
#include "support/test_scenes.h"
#include "support/trace_fixture.h"

#include <cmath>
#include <gtest/gtest.h>

namespace ls {
namespace {

constexpr float kIntensity = 10, kHeight = 2, kAlbedo = 0.5f;

// The luminance of the four central pixels of `image` (the floor right below the light).
double centre(const Image& image) {
    double sum = 0;
    for (int y = 15; y <= 16; ++y) {
        for (int x = 15; x <= 16; ++x) {
            sum += luminance(image.at(x, y)) / 4;
        }
    }
    return sum;
}

// Eight passes of a million photons (32 x 32 pixels).
void runPasses(RenderJob& job) {
    for (int i = 0; i < 8; ++i) {
        job.iterate();
    }
}

TEST(SppmIlluminance, PointLightGivesIOverHSquaredLuxBelowIt) {
    const Scene scene = test::loadBuilt(
        test::pointLightOverFloor(kIntensity, kHeight, 20, {kAlbedo, kAlbedo, kAlbedo}),
        "point light over floor");
    ThreadPool pool(2);
    RenderJob job(scene, test::smallRenderSettings(32, 1'000'000), pool);
    runPasses(job);
    // The camera looks straight down at the origin: the four central pixels see the floor
    // within a few centimetres of it (E falls by 0.2 % there).
    const double lux = centre(job.renderer().irradiance()) * kLumensPerWatt;
    EXPECT_NEAR(lux / (kIntensity / (kHeight * kHeight)), 1.0, 0.03) << lux << " lx";
    // Radiance of the Lambertian floor there is rho E / pi.
    EXPECT_NEAR(centre(job.image()) / centre(job.renderer().irradiance()), kAlbedo / kPi, 1e-4);
}

// Shading normals tilted by 40 degrees on a flat floor: the light arrives along the geometric
// normal, so the reflection integral's |wi.ns| is cos 40 where the photons' flux per area
// carries |wi.ng| = 1. The floor reflects rho E cos(40) / pi, and its irradiance stays E.
TEST(SppmIlluminance, TiltedShadingNormalsReflectByTheirCosine) {
    constexpr float kTilt = 40 * kPi / 180;
    const Scene scene = test::loadBuilt(
        test::pointLightOverFloor(kIntensity, kHeight, 20, {kAlbedo, kAlbedo, kAlbedo},
                                  {std::sin(kTilt), std::cos(kTilt), 0}),
        "floor with tilted shading normals");
    ThreadPool pool(2);
    RenderJob job(scene, test::smallRenderSettings(32, 1'000'000), pool);
    runPasses(job);
    const double irradiance = centre(job.renderer().irradiance());
    EXPECT_NEAR(irradiance * kLumensPerWatt / (kIntensity / (kHeight * kHeight)), 1.0, 0.03);
    // Photons within the gather radius (a few cm) arrive within a degree of the normal.
    EXPECT_NEAR(centre(job.image()) / irradiance, kAlbedo * std::cos(kTilt) / kPi, 2e-3);
}

} // namespace
} // namespace ls
