// The light-meter reading of SPPM: under a point light of I cd at height h, the illuminance at
// the visible point straight below reads I / h^2 lux within 3 %.
#include "core/units.h"
#include "sppm/render_job.h"
#include "support/test_scenes.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

TEST(SppmIlluminance, PointLightGivesIOverHSquaredLuxBelowIt) {
    constexpr float kIntensity = 10, kHeight = 2;
    const Scene scene = test::loadBuilt(test::pointLightOverFloor(kIntensity, kHeight, 20, {0.5f, 0.5f, 0.5f}),
                                        "point light over floor");
    ThreadPool pool(2);
    RenderJob job(scene, test::smallRenderSettings(32, 1'000'000), pool);
    for (int i = 0; i < 8; ++i) {
        job.iterate();
    }
    const Image e = job.renderer().irradiance();
    // The camera looks straight down at the origin: the four central pixels see the floor
    // within a few centimetres of it (E falls by 0.2 % there).
    double lux = 0;
    for (int y = 15; y <= 16; ++y) {
        for (int x = 15; x <= 16; ++x) {
            lux += luminance(e.at(x, y)) * kLumensPerWatt / 4;
        }
    }
    EXPECT_NEAR(lux / (kIntensity / (kHeight * kHeight)), 1.0, 0.03) << lux << " lx";
    // Radiance of the Lambertian floor there is rho E / pi.
    const Image l = job.image();
    const double radiance = luminance(l.at(15, 15)) + luminance(l.at(16, 16));
    const double irradiance = luminance(e.at(15, 15)) + luminance(e.at(16, 16));
    EXPECT_NEAR(radiance / irradiance, 0.5 / kPi, 1e-4);
}

} // namespace
} // namespace ls
