// Radiance seen through a refracting surface carries pbrt-v4's 1/eta^2 (radiance is n^2 times
// larger in glass). A Lambertian plane (albedo rho, no specular layer) inside a glass slab
// (n = 1.5) under a directional light of illuminance E at normal incidence: the light enters
// with T = 1 - F0 = 0.96; of what the plane reflects up, the glass-air interface sends back the
// diffuse internal reflectance R = int F(theta, n) 2 cos sin dtheta (0.596, total internal
// reflection included), so the plane receives E_p = T E / (1 - rho R) and its radiance in the
// glass is rho E_p / pi. Seen from straight above: L = T rho E_p / (pi n^2).
#include "core/units.h"
#include "shading/fresnel.h"
#include "sppm/render_job.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

// Hemispherical internal reflectance of diffuse light meeting the interface from the dense side.
double internalDiffuseReflectance(float n) {
    constexpr int steps = 20000;
    double sum = 0;
    for (int i = 0; i < steps; ++i) {
        const double theta = (i + 0.5) / steps * (kPi / 2);
        sum += fresnelDielectric(float(std::cos(theta)), n) * 2 * std::cos(theta) *
               std::sin(theta) * (kPi / 2) / steps;
    }
    return sum;
}

TEST(RefractedRadiance, DiffusePlaneInsideGlassIsDimmedByEtaSquared) {
    constexpr float kIor = 1.5f, kAlbedo = 0.25f, kIlluminance = 1000.0f;
    GltfBuilder b("glass_slab");
    b.addMeshNode("slab", mesh::box({-2, 0, -2}, {2, 0.3f, 2}),
                  b.addMaterial(MaterialDesc::glass("glass", kIor, 0.3f)));
    b.addMeshNode("plane", mesh::quad({-1.99f, 0.1f, 1.99f}, {3.98f, 0, 0}, {0, 0, -3.98f}),
                  b.addMaterial(MaterialDesc::lambert("plane", {kAlbedo, kAlbedo, kAlbedo})));
    b.addDirectionalLight("sun", {0, -1, 0}, kIlluminance);
    b.addCameraNode({.name = "camera", .yfov = 0.4f, .aspectRatio = 1.0f}, {0, 3, 0}, {0, 0, 0},
                    {0, 0, -1});
    const Scene scene = test::loadBuilt(b, "glass slab");
    ASSERT_FALSE(scene.materials[0].thinWalled);
    RenderSettings settings = test::smallRenderSettings(8, 200000);
    settings.trace.maxDepth = 64;
    const double mean = test::renderedMean(scene, settings, 12, 0);
    const double t = 1.0 - fresnelDielectric(1.0f, 1.0f / kIor);
    const double irradiance =
        t * (kIlluminance / kLumensPerWatt) / (1.0 - kAlbedo * internalDiffuseReflectance(kIor));
    const double expected = t * kAlbedo * irradiance / (kPi * kIor * kIor);
    EXPECT_NEAR(mean / expected, 1.0, 0.03);
}

} // namespace
} // namespace ls
