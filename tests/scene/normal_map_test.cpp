// normalTexture on the photon path, in closed form: a flat mirror whose normal map tilts the
// shading normal by a constant angle, under a sun shining straight down. Every photon must leave
// the mirror along the reflection about the tilted normal (twice the tilt from the vertical), with
// the file's tangents and with computed ones, and with normalTexture.scale applied. A Lambertian
// floor with the same map under a slanted sun reflects the power the shading normal's cosine and
// the bump shadowing term give; and the bend that keeps a mapped reflection above the surface.
#include "accel/normal_map.h"
#include "core/units.h"
#include "scene/test_gltf.h"
#include "shading/bump_shadowing.h"
#include "support/trace_fixture.h"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

namespace ls {
namespace {

using namespace test;

// One texel encoding the tangent-space normal (sin 20 deg, 0, cos 20 deg): tilted towards +u.
constexpr uint8_t kTexel[3] = {171, 128, 247};

// A mirror "mirror" (y = 0, x and z in [-1, 1], u along +X, v along +Z) mapped by kTexel with
// `scale`, the file's TANGENT (+X, sign 1) when `fileTangents`, and a sun shining straight down.
Scene tiltedMirror(float scale, bool fileTangents) {
    TestGltf t;
    const int map = addPngTexture(t, 1, 1, {kTexel[0], kTexel[1], kTexel[2], 255});
    t.push("materials", {{"pbrMetallicRoughness", {{"metallicFactor", 1}, {"roughnessFactor", 0}}},
                         {"normalTexture", {{"index", map}, {"scale", scale}}}});
    json primitive = {{"material", 0}};
    if (fileTangents) {
        const std::vector<float> tangents = {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1};
        primitive["attributes"]["TANGENT"] = t.addAccessor(tangents, kFloat, "VEC4", 4);
    }
    t.addRoot({{"name", "mirror"}, {"mesh", addHorizontalSquare(t, 0, 1, primitive)}});
    addSunStraightDown(t, 1000);
    return t.load();
}

// glTF's mapped normal in world space for this square: tangent +X, bitangent (up the image,
// where v decreases) -Z, normal +Y.
Vec3 expectedNormal(float scale) {
    const float x = (2 * kTexel[0] / 255.0f - 1) * scale;
    const float y = (2 * kTexel[1] / 255.0f - 1) * scale;
    const float z = 2 * kTexel[2] / 255.0f - 1;
    return normalize(Vec3{x, z, -y});
}

void expectReflectionAbout(Vec3 normal, Scene scene) {
    const Vec3 up{0, 1, 0};
    const Vec3 expected = reflect(up, normal); // the sun's light arrives from +Y
    TracedScene traced(std::move(scene), 2);
    const ObjectId mirror = objectNamed(traced.scene, "mirror");
    size_t reflected = 0;
    float worst = 0;
    traced.traceSegments(1, 20'000, [&](const Segment& s) {
        if (s.interactions() == 1 && s.object(0) == mirror) {
            const Vec3 direction = normalize(s.end() - s.start());
            worst = std::max(worst, length(direction - expected));
            ++reflected;
        }
    });
    EXPECT_GT(reflected, 5000u);
    // The escaping segment starts on the mirror but its ray 0.1 mm above it, and ends where it
    // leaves the scene's box (about 4 cm away): directions agree to 3e-3. Without the map the
    // error would be 0.68 (40 degrees), at scale 1 instead of 0.5 it would be 0.34.
    EXPECT_LT(worst, 4e-3f) << "photons leave the mirror off the reflection about the map";
}

TEST(NormalMap, ConstantTiltTurnsTheReflectionByTwiceTheTilt) {
    const Vec3 normal = expectedNormal(1);
    // The texel encodes 20 degrees (to 8-bit rounding): light leaves at 40 degrees.
    EXPECT_NEAR(std::acos(normal.y) * 180 / kPi, 20.0f, 0.2f);
    EXPECT_NEAR(std::acos(reflect({0, 1, 0}, normal).y) * 180 / kPi, 40.0f, 0.4f);
    expectReflectionAbout(normal, tiltedMirror(1, false));
    expectReflectionAbout(normal, tiltedMirror(1, true));
}

TEST(NormalMap, ScaleShrinksTheTangentPlaneComponents) {
    const Vec3 normal = expectedNormal(0.5f);
    // tan(tilt) halves: atan(tan(20 deg) / 2) = 10.3 degrees.
    EXPECT_NEAR(std::acos(normal.y) * 180 / kPi, 10.3f, 0.2f);
    expectReflectionAbout(normal, tiltedMirror(0.5f, false));
}

// A Lambertian floor "floor" (base colour kAlbedo, no dielectric specular layer) mapped by kTexel,
// under a sun of 1000 lx whose light arrives from `sunFrom` (unit, in the x-y plane, y > 0).
constexpr float kAlbedo = 0.5f;
Scene mappedLambertFloor(Vec3 sunFrom) {
    TestGltf t;
    const int map = addPngTexture(t, 1, 1, {kTexel[0], kTexel[1], kTexel[2], 255});
    t.doc["extensionsUsed"].push_back("KHR_materials_specular");
    t.push("materials",
           {{"pbrMetallicRoughness",
             {{"baseColorFactor", {kAlbedo, kAlbedo, kAlbedo, 1}}, {"metallicFactor", 0}}},
            {"normalTexture", {{"index", map}}},
            {"extensions", {{"KHR_materials_specular", {{"specularFactor", 0}}}}}});
    t.addRoot({{"name", "floor"}, {"mesh", addHorizontalSquare(t, 0, 1, {{"material", 0}})}});
    addSunStraightDown(t, 1000);
    // Turn the sun about Z after kLookDown, from straight down to arriving from sunFrom.
    const float half = 0.5f * std::atan2(-sunFrom.x, sunFrom.y), r = std::sqrt(0.5f);
    t.doc["nodes"].back()["rotation"] = {-std::cos(half) * r, -std::sin(half) * r,
                                         std::sin(half) * r, std::cos(half) * r};
    return t.load();
}

// The share of the sun's power on the floor that leaves it after one diffuse bounce.
double reflectedShare(Scene scene) {
    TracedScene traced(std::move(scene), 2);
    const ObjectId floor = objectNamed(traced.scene, "floor");
    double arrived = 0, left = 0;
    traced.traceSegments(4, 100'000, [&](const Segment& s) {
        if (s.interactions() == 0 && s.endObject() == floor) {
            arrived += luminance(s.flux());
        } else if (s.interactions() == 1 && s.object(0) == floor) {
            left += luminance(s.flux());
        }
    });
    return left / arrived;
}

// A photon arriving from wo leaves a Lambertian floor with rho |wo.ns| / |wo.ng| (the adjoint
// factor) times the bump term of g = (wo.n0) / ((wo.ns)(n0.ns)), n0 = +Y the unmapped normal.
// The map tilts ns 20 degrees towards +X: a sun 60 degrees off the vertical on the +X side sees
// ns at 40 degrees, g = cos 60 / (cos 40 cos 20) = 0.694 and the term 0.842. On the -X side, ns
// at 80 degrees would mirror the sun below the floor, so the photon sees ns bent towards +Y
// (reflectionSafeNormal, applied to every ray) and g > 1: the cosine ratio alone remains.
TEST(NormalMap, DiffusePhotonsReflectByTheMappedCosineAndTheBumpTerm) {
    const Vec3 n0{0, 1, 0};
    for (const float side : {1.0f, -1.0f}) {
        const Vec3 wo{side * std::sin(60 * kDegree), std::cos(60 * kDegree), 0};
        const Vec3 ns = reflectionSafeNormal(expectedNormal(1), n0, wo);
        const float g = dot(wo, n0) / (dot(wo, ns) * dot(n0, ns));
        const double expected = kAlbedo * dot(wo, ns) / dot(wo, n0) * terminatorSmoothing(g);
        EXPECT_NEAR(reflectedShare(mappedLambertFloor(wo)) / expected, 1.0, 0.02)
            << "sun on the " << (side > 0 ? "+X" : "-X") << " side, g " << g;
        EXPECT_EQ(g > 1, side < 0);
    }
    EXPECT_NEAR(terminatorSmoothing(0.694f), 0.842f, 1e-3f);
}

TEST(NormalMap, BumpTermIsOneForSquareLightAndZeroBeyondTheUnmappedSurface) {
    EXPECT_EQ(terminatorSmoothing(1.0f), 1.0f);
    EXPECT_EQ(terminatorSmoothing(3.0f), 1.0f);
    EXPECT_FLOAT_EQ(terminatorSmoothing(0.5f), 0.625f);
    EXPECT_EQ(terminatorSmoothing(-0.1f), 0.0f);
    SurfaceInteraction si;
    si.shadingNormal = normalize(Vec3{0.5f, 1, 0});
    EXPECT_EQ(bumpShadowing(si, {1, 0.1f, 0}), 1.0f) << "no unmapped normal: no map, no term";
    si.unmappedNormal = {0, 1, 0};
    EXPECT_EQ(bumpShadowing(si, normalize(Vec3{1, -0.1f, 0})), 0.0f)
        << "light from below the unmapped surface";
    EXPECT_EQ(bumpShadowing(si, {0, 1, 0}), 1.0f) << "light along the unmapped normal";
}

// A mapped normal 30 degrees off +Z leaning away from a viewer 80 degrees off on the +X side
// reflects the view below the surface; the bent normal stays in the plane of n and ng, between
// them, and reflects the view exactly 0.01 above the surface (min(0.9 cos 80, 0.01)).
TEST(NormalMap, ReflectionSafeNormalLiftsTheMirrorDirectionToTheThreshold) {
    const Vec3 ng{0, 0, 1}, wo{std::sin(80 * kDegree), 0, std::cos(80 * kDegree)};
    const Vec3 away{-std::sin(30 * kDegree), 0, std::cos(30 * kDegree)};
    ASSERT_LT(dot(reflect(wo, away), ng), 0);
    const Vec3 bent = reflectionSafeNormal(away, ng, wo);
    EXPECT_NEAR(length(bent), 1.0f, 1e-5f);
    EXPECT_NEAR(bent.y, 0.0f, 1e-6f);
    EXPECT_LE(bent.x, 0.0f);
    EXPECT_GT(bent.z, away.z);
    EXPECT_NEAR(dot(reflect(wo, bent), ng), 0.01f, 1e-4f);
    // A normal leaning towards the viewer, or a view from above, is kept.
    const Vec3 towards{-away.x, 0, away.z};
    expectNear(reflectionSafeNormal(towards, ng, wo), towards, 0);
    expectNear(reflectionSafeNormal(away, ng, ng), away, 0);
}

} // namespace
} // namespace ls
