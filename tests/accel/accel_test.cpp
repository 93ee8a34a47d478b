// Ray queries: hit distance, object and material ids, the geometric normal's front side (glTF
// counter-clockwise winding) and interpolated shading normals.
#include "accel/accel.h"
#include "core/packed_normal.h"
#include "scene/gltf_builder.h"
#include "support/trace_fixture.h"

#include <gtest/gtest.h>

namespace ls {
namespace {

TEST(PackedNormal, RoundTripsToUnitLengthWithinATinyAngle) {
    for (const Vec3 n :
         {Vec3{0, 0, 1}, Vec3{0, 0, -1}, normalize(Vec3{1, -2, 3}), normalize(Vec3{-1, -1, -1}),
          Vec3{1, 0, 0}, normalize(Vec3{0.3f, 0.9f, -0.2f})}) {
        const Vec3 d = unpackNormal(packNormal(n));
        EXPECT_NEAR(length(d), 1.0f, 1e-4f);
        EXPECT_GT(dot(d, n), 0.99999f);
    }
}

TEST(Accel, HitsReportObjectMaterialAndFrontFacingNormals) {
    GltfBuilder b("accel");
    const int red = b.addMaterial(MaterialDesc::lambert("red", {1, 0, 0}));
    const int blue = b.addMaterial(MaterialDesc::lambert("blue", {0, 0, 1}));
    b.addMeshNode("floor", mesh::quad({-1, 0, 1}, {2, 0, 0}, {0, 0, -2}), red); // normal +Y
    b.addMeshNode("ball", mesh::uvSphere(0.5f, 32, 16), blue, Trs{{0, 2, 0}});
    const Scene scene = test::loadBuilt(b, "accel");
    const Accel accel(scene);

    Hit hit;
    const Ray down{{0.3f, 5, 0.2f}, {0, -1, 0}};
    ASSERT_TRUE(accel.intersect(down, hit));
    SurfaceInteraction si = accel.surface(down, hit);
    EXPECT_EQ(scene.objects[si.object].name, "ball");
    EXPECT_EQ(scene.materials[si.material].name, "blue");
    // The sphere's top at x = 0.3, z = 0.2: y = 2 + sqrt(0.25 - 0.13).
    EXPECT_NEAR(si.position.y, 2 + std::sqrt(0.25f - 0.13f), 2e-3f);
    EXPECT_GT(si.geometricNormal.y, 0.5f);
    const Vec3 radial = normalize(si.position - Vec3{0, 2, 0});
    EXPECT_GT(dot(si.shadingNormal, radial), 0.9995f) << "smooth normal of the sphere";

    const Ray beside{{0.9f, 5, 0.9f}, {0, -1, 0}};
    ASSERT_TRUE(accel.intersect(beside, hit));
    si = accel.surface(beside, hit);
    EXPECT_EQ(scene.objects[si.object].name, "floor");
    EXPECT_NEAR(hit.t, 5.0f, 1e-5f);
    EXPECT_NEAR(si.geometricNormal.y, 1.0f, 1e-6f) << "front by counter-clockwise winding";
    EXPECT_NEAR(si.shadingNormal.y, 1.0f, 1e-6f);

    // From below the floor the front normal still points up: the back is seen.
    const Ray up{{0.9f, -1, 0.9f}, {0, 1, 0}};
    ASSERT_TRUE(accel.intersect(up, hit));
    EXPECT_NEAR(accel.surface(up, hit).geometricNormal.y, 1.0f, 1e-6f);
    EXPECT_FALSE(accel.intersect(Ray{{5, 5, 5}, {0, 1, 0}}, hit));
}

} // namespace
} // namespace ls
