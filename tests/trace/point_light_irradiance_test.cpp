// Closed form: a point light of intensity I (cd) at height h over a diffuse floor. The direct
// photons landing in a disc of radius R around the point below the light must give the disc's
// mean irradiance  E = 2 I h (1/h - 1/sqrt(h^2 + R^2)) / R^2  (radiometric: I / 683 W/sr), which
// tends to I / h^2 as R -> 0.
#include "core/units.h"
#include "support/test_scenes.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

TEST(PointLightIrradiance, DirectPhotonsBelowTheLightGiveIOverHSquared) {
    constexpr float kIntensity = 10.0f; // cd
    constexpr float kHeight = 2.0f;     // m
    constexpr double kRadius = 0.2;     // m, R/h = 0.1
    constexpr int kPasses = 16;
    constexpr uint64_t kPhotons = 1'000'000;
    test::TracedScene traced(
        test::loadBuilt(test::pointLightOverFloor(kIntensity, kHeight, 50, {0.5f, 0.5f, 0.5f}),
                        "point light over floor"),
        2);
    double flux = 0, flux2 = 0;
    uint64_t hits = 0;
    traced.traceSegments(kPasses, kPhotons, [&](const Segment& s) {
        const Vec3 p = s.end();
        if (s.interactions() == 0 && s.pathEnd() != kPathEscaped &&
            p.x * p.x + p.z * p.z < kRadius * kRadius) {
            const double f = average(s.flux());
            flux += f, flux2 += f * f;
            ++hits;
        }
    });
    const double intensity = kIntensity / kLumensPerWatt; // W/sr
    const double h = kHeight, r2 = kRadius * kRadius;
    const double expectedDiscMean = 2 * intensity * h * (1 / h - 1 / std::sqrt(h * h + r2)) / r2;
    const double area = kPi * r2;
    const double measured = flux / kPasses / area;
    // Each photon carries the same flux, so the relative standard error is 1 / sqrt(hits).
    const double relativeError = 1.0 / std::sqrt(double(hits));
    EXPECT_GT(hits, 30000u) << "too few photons for the stated tolerance";
    EXPECT_LT(relativeError, 0.006);
    EXPECT_NEAR(measured / expectedDiscMean, 1.0, 0.02) << "hits " << hits;
    // The disc mean itself is within 0.8 % of the point value I / h^2 at R/h = 0.1.
    EXPECT_NEAR(expectedDiscMean / (intensity / (h * h)), 1.0, 0.008);
    EXPECT_NEAR(measured / (intensity / (h * h)), 1.0, 0.02);
}

} // namespace
} // namespace ls
