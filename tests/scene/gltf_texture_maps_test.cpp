// Tests of how the loader reads a material's texture maps: texCoord and KHR_texture_transform on
// every texture reference (checked through a real hit and material evaluation), alphaMode and
// alphaCutoff, and normal-map tangents (the file's TANGENT, mirrored nodes, computed ones).
#include "accel/accel.h"
#include "core/units.h"
#include "scene/tangents.h"
#include "scene/test_gltf.h"
#include "shading/material_eval.h"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

namespace ls {
namespace {

using namespace test;

// Two texels, red on the left (u < 0.5) and blue on the right, clamped at the edges.
int addRedBlueTexture(TestGltf& t) {
    return addPngTexture(t, 2, 1, {255, 0, 0, 255, 0, 0, 255, 255},
                         {{"wrapS", 33071}, {"wrapT", 33071}});
}

TEST(GltfTextureMaps, TransformMatrixFollowsOffsetRotationScaleAndTexCoordOverride) {
    TestGltf t;
    const int texture = addRedBlueTexture(t);
    const json transform = {
        {"offset", {0.5, 0}}, {"rotation", kPi / 2}, {"scale", {2, 3}}, {"texCoord", 1}};
    t.push("materials",
           {{"emissiveTexture",
             {{"index", texture}, {"extensions", {{"KHR_texture_transform", transform}}}}}});
    t.addRoot({{"mesh", t.addMesh(kTriangle, {{"material", 0}})}});
    t.doc["extensionsUsed"] = {"KHR_texture_transform"};
    const Scene scene = t.load();
    EXPECT_TRUE(scene.warnings.empty());
    const TextureRef& ref = scene.materials.at(0).emissiveTexture;
    ASSERT_TRUE(ref.present());
    EXPECT_EQ(ref.texCoord, 1); // the extension's texCoord overrides textureInfo's 0
    // offset + R(90 degrees) * scale (u, v): u' = 0.5 + 3 v, v' = -2 u in glTF's v-down space.
    const Vec2 uv = ref.coordinates({9, 9}, {0.25f, 0.5f});
    EXPECT_NEAR(uv.x, 2.0f, 1e-6f);
    EXPECT_NEAR(uv.y, -0.5f, 1e-6f);
}

TEST(GltfTextureMaps, MalformedTextureTransformIsAnError) {
    TestGltf t;
    const int texture = addRedBlueTexture(t);
    t.push("materials", {{"emissiveTexture",
                          {{"index", texture},
                           {"extensions", {{"KHR_texture_transform", {{"offset", {1}}}}}}}}});
    t.addRoot({{"mesh", t.addMesh(kTriangle, {{"material", 0}})}});
    expectContains(loadError(t.gltf()), {"'offset' is not an array of two numbers",
                                         "KHR_texture_transform of emissiveTexture"});
}

// The colour a straight-down ray sees at (x, z) on a square whose material is `material`.
Rgb baseColourAt(const Scene& scene, float x, float z) {
    const Accel accel(scene);
    const Ray ray{{x, 1, z}, {0, -1, 0}};
    Hit hit;
    EXPECT_TRUE(accel.intersect(ray, hit));
    return evaluateMaterial(scene, accel.surface(ray, hit)).baseColor;
}

// A base colour texture that reads TEXCOORD_1 (the square's TEXCOORD_0 is mirrored in u), with
// and without a transform, as a ray hit and the material evaluation see it.
TEST(GltfTextureMaps, HitsReadTheTexCoordSetAndTransformOfTheTexture) {
    for (const bool transformed : {false, true}) {
        SCOPED_TRACE(transformed ? "offset -0.7" : "no transform");
        TestGltf t;
        const int texture = addRedBlueTexture(t);
        json info = {{"index", texture}, {"texCoord", 1}};
        if (transformed) {
            info["extensions"]["KHR_texture_transform"] = {{"offset", {-0.7, 0}}};
        }
        t.push("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", info}}}});
        const std::vector<float> uv1 = {1, 0, 1, 1, 0, 1, 0, 0}; // u = (half - x) / (2 half)
        const json primitive = {
            {"material", 0},
            {"attributes", {{"TEXCOORD_1", t.addAccessor(uv1, kFloat, "VEC2", 4)}}}};
        t.addRoot({{"mesh", addHorizontalSquare(t, 0, 1, primitive)}});
        const Scene scene = t.load();
        ASSERT_EQ(scene.shapes.at(0).uvs1.size(), 4u);
        // x = -0.8: TEXCOORD_0 u = 0.1 (red), TEXCOORD_1 u = 0.9 (blue), shifted: 0.2 (red).
        const Rgb seen = baseColourAt(scene, -0.8f, 0);
        const Rgb expected = transformed ? Rgb{1, 0, 0} : Rgb{0, 0, 1};
        EXPECT_NEAR(seen.x, expected.x, 1e-6f);
        EXPECT_NEAR(seen.z, expected.z, 1e-6f);
    }
}

TEST(GltfTextureMaps, AlphaModeCutoffAndFactorAreRead) {
    TestGltf t;
    t.push("materials", json::object());
    t.push("materials", {{"alphaMode", "MASK"},
                         {"alphaCutoff", 0.3},
                         {"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.7}}}}});
    t.push("materials", {{"alphaMode", "BLEND"},
                         {"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.25}}}}});
    t.addRoot({{"mesh", t.addMesh(kTriangle, {{"material", 0}})}});
    const Scene scene = t.load();
    EXPECT_EQ(scene.materials[0].alphaMode, AlphaMode::Opaque);
    EXPECT_FLOAT_EQ(scene.materials[0].alpha, 1.0f);
    EXPECT_FLOAT_EQ(scene.materials[0].alphaCutoff, 0.5f);
    EXPECT_EQ(scene.materials[1].alphaMode, AlphaMode::Mask);
    EXPECT_FLOAT_EQ(scene.materials[1].alphaCutoff, 0.3f);
    EXPECT_FLOAT_EQ(scene.materials[1].alpha, 0.7f);
    EXPECT_EQ(scene.materials[2].alphaMode, AlphaMode::Blend);
    EXPECT_FLOAT_EQ(scene.materials[2].alpha, 0.25f);

    t.doc["materials"][0]["alphaMode"] = "CUTOUT";
    expectContains(loadError(t.gltf()), {"unknown alphaMode 'CUTOUT'", "material 0"});
}

// A normal-mapped square (flat map texel) whose primitive has the given extra attributes, placed
// by a node with `scale`.
Scene normalMappedSquare(const json& tangent, const json& scale) {
    TestGltf t;
    const int map = addPngTexture(t, 1, 1, {128, 128, 255, 255});
    t.push("materials", {{"normalTexture", {{"index", map}, {"scale", 0.5}}}});
    json primitive = {{"material", 0}};
    if (!tangent.is_null()) {
        std::vector<float> values;
        for (int i = 0; i < 4; ++i) {
            for (const float c : tangent) {
                values.push_back(c);
            }
        }
        primitive["attributes"]["TANGENT"] = t.addAccessor(values, kFloat, "VEC4", 4);
    }
    t.addRoot({{"scale", scale}, {"mesh", addHorizontalSquare(t, 0, 1, primitive)}});
    return t.load();
}

TEST(GltfTextureMaps, NormalMapsGetTheFilesTangentsInWorldSpace) {
    const Scene plain = normalMappedSquare({0, 0, 1, -1}, {1, 1, 1});
    const Material& m = plain.materials.at(0);
    ASSERT_TRUE(m.normalTexture.present());
    EXPECT_FLOAT_EQ(m.normalScale, 0.5f);
    const Shape& shape = plain.shapes.at(0);
    ASSERT_EQ(shape.tangents.size(), 4u);
    for (const Tangent& tangent : shape.tangents) {
        expectNear(tangent.direction, {0, 0, 1});
        EXPECT_EQ(tangent.sign, -1.0f);
    }
    // A mirroring node keeps the tangent a direction and flips the bitangent's sign, so that
    // sign * cross(normal, tangent) is still the mirrored bitangent.
    const Scene mirrored = normalMappedSquare({1, 0, 0, 1}, {-1, 1, 1});
    for (const Tangent& tangent : mirrored.shapes.at(0).tangents) {
        expectNear(tangent.direction, {-1, 0, 0});
        EXPECT_EQ(tangent.sign, -1.0f);
    }
}

// Without TANGENT: the tangent follows increasing u, and the sign makes the bitangent point where
// v decreases (up the image, glTF's +Y of the normal map).
TEST(GltfTextureMaps, MissingTangentsAreComputedFromTheTextureCoordinates) {
    const Scene scene = normalMappedSquare(nullptr, {1, 1, 1});
    const Shape& shape = scene.shapes.at(0);
    ASSERT_EQ(shape.tangents.size(), 4u);
    for (size_t i = 0; i < 4; ++i) {
        expectNear(shape.tangents[i].direction, {1, 0, 0});
        // v grows along +Z, so the bitangent is -Z = sign * cross(+Y, +X) = sign * -Z.
        EXPECT_EQ(shape.tangents[i].sign, 1.0f);
    }
    // Mirrored texture coordinates (u decreasing along x) turn the handedness.
    const std::vector<Vec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const std::vector<Vec3> normals(3, Vec3{0, 0, 1});
    const std::vector<uint32_t> indices = {0, 1, 2};
    const std::vector<Tangent> mirrored =
        computeTangents(positions, normals, {{1, 1}, {0, 1}, {1, 0}}, indices);
    for (const Tangent& tangent : mirrored) {
        expectNear(tangent.direction, {-1, 0, 0});
        // v decreases along +Y (up the image), cross(+Z, -X) = -Y: sign -1.
        EXPECT_EQ(tangent.sign, -1.0f);
    }
}

TEST(GltfTextureMaps, NormalMapWithoutItsTexCoordSetIsIgnoredWithAWarning) {
    TestGltf t;
    const int map = addPngTexture(t, 1, 1, {128, 128, 255, 255});
    t.push("materials", {{"normalTexture", {{"index", map}, {"texCoord", 1}}}});
    t.addRoot({{"mesh", addHorizontalSquare(t, 0, 1, {{"material", 0}})}});
    const Scene scene = t.load();
    EXPECT_TRUE(scene.shapes.at(0).tangents.empty());
    EXPECT_TRUE(hasWarning(scene, "normalTexture reads TEXCOORD_1"));
}

} // namespace
} // namespace ls
