// White furnace: inside a closed Lambertian box of albedo rho whose walls all emit radiance Le,
// the radiance is Le / (1 - rho) everywhere. SPPM must render that (visible emission plus the
// gathered photons of every bounce) within 2 %.
#include "core/units.h"
#include "sppm/render_job.h"
#include "support/test_scenes.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

TEST(WhiteFurnace, RadianceIsEmissionOverOneMinusAlbedo) {
    constexpr float kAlbedo = 0.5f;
    constexpr float kEmission = 2.0f; // nits
    const Scene scene = test::loadBuilt(test::furnaceBox(kAlbedo, kEmission), "furnace");
    RenderSettings settings = test::smallRenderSettings(32, 200000);
    settings.trace.maxDepth = 64;
    // The central half of the view looks at the middle of the back face, away from the edges where
    // the gather disc would cross onto the neighbouring faces.
    const double mean = test::renderedMean(scene, settings, 16, 8);
    const double expected = kEmission / kLumensPerWatt / (1.0 - kAlbedo);
    EXPECT_NEAR(mean / expected, 1.0, 0.02);
}

} // namespace
} // namespace ls
