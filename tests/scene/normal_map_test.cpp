// normalTexture on the photon path, in closed form: a flat mirror whose normal map tilts the
// shading normal by a constant angle, under a sun shining straight down. Every photon must leave
// the mirror along the reflection about the tilted normal (twice the tilt from the vertical), with
// the file's tangents and with computed ones, and with normalTexture.scale applied.
#include "core/units.h"
#include "scene/test_gltf.h"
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

} // namespace
} // namespace ls
