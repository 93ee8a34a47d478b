// White furnace with strongly perturbed vertex normals: inside a closed Lambertian box of albedo
// rho whose walls emit Le, camera paths (which use the shading normal's cosine) see
// L = Le / (1 - rho) whatever the shading normals, since the integral of |wi.ns| over the
// geometric hemisphere is pi for any ns. Photons reproduce it only with Veach's adjoint factor
// |wo.ns| |wi.ng| / (|wo.ng| |wi.ns|) and without losing the samples the shading normal sends
// below the surface.
#include "core/rng.h"
#include "core/units.h"
#include "sppm/render_job.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

// Each vertex normal tilted by a random tangential offset of length up to 1 (up to 45 degrees).
MeshData perturbNormals(MeshData mesh) {
    Rng rng(17, 23);
    for (Vec3& n : mesh.normals) {
        const Frame frame(n);
        const float r = rng.uniform(), phi = 2 * kPi * rng.uniform();
        n = normalize(n + (frame.t * std::cos(phi) + frame.b * std::sin(phi)) * r);
    }
    return mesh;
}

TEST(ShadingNormalFurnace, RadianceIsEmissionOverOneMinusAlbedo) {
    constexpr float kAlbedo = 0.5f, kEmission = 2.0f;
    GltfBuilder b("perturbed_furnace");
    b.addMeshNode(
        "furnace", perturbNormals(mesh::box({-1, -1, -1}, {1, 1, 1}, mesh::Facing::Inward, 8)),
        b.addMaterial(MaterialDesc::emitter("furnace", kEmission, {kAlbedo, kAlbedo, kAlbedo})));
    b.addCameraNode({.name = "camera", .yfov = 1.0f, .aspectRatio = 1.0f}, {0, 0, 0}, {0, 0, -1});
    const Scene scene = test::loadBuilt(b, "perturbed furnace");
    RenderSettings settings = test::smallRenderSettings(16, 200000);
    settings.trace.maxDepth = 64;
    const double mean = test::renderedMean(scene, settings, 12, 4);
    const double expected = kEmission / kLumensPerWatt / (1.0 - kAlbedo);
    EXPECT_NEAR(mean / expected, 1.0, 0.03);
}

} // namespace
} // namespace ls
