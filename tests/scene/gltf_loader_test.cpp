// Tests of the glTF loader (engine/scene/gltf_loader.h): small glTF documents built in the test
// (JSON with a base64 buffer, or GLB) for geometry, hierarchy, materials, textures, lights and
// cameras, malformed inputs that must fail with a clear SceneError, and the shared test scenes.
#include "scene/gltf_loader.h"
#include "scene/test_gltf.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace ls {
namespace {

using namespace test;

// --- geometry -----------------------------------------------------------------------------------

TEST(GltfLoader, NonIndexedTriangleWithComputedNormalAndDefaultMaterial) {
    TestGltf t;
    t.addRoot({{"name", "tri"}, {"mesh", t.addMesh(kTriangle)}});
    const Scene scene = t.load();
    EXPECT_EQ(scene.source, "test.gltf");
    ASSERT_EQ(scene.objects.size(), 1u);
    EXPECT_EQ(scene.objects[0].name, "tri");
    EXPECT_EQ(scene.objects[0].gltfNode, 0);
    ASSERT_EQ(scene.shapes.size(), 1u);
    const Shape& shape = scene.shapes[0];
    EXPECT_EQ(shape.object, 0u);
    EXPECT_EQ(shape.indices, (std::vector<uint32_t>{0, 1, 2}));
    ASSERT_EQ(shape.normals.size(), 3u);
    for (const Vec3& n : shape.normals) {
        expectNear(n, {0, 0, 1});
    }
    EXPECT_TRUE(shape.uvs.empty());
    ASSERT_EQ(scene.materials.size(), 1u);
    const Material& fallback = scene.materials[shape.material];
    EXPECT_EQ(fallback.name, "default");
    expectNear(fallback.baseColor, {1, 1, 1});
    EXPECT_EQ(fallback.metallic, 1.0f);
    EXPECT_EQ(fallback.roughness, 1.0f);
    EXPECT_FALSE(fallback.isEmissive());
    expectNear(scene.bounds.lo, {0, 0, 0});
    expectNear(scene.bounds.hi, {1, 1, 0});
    EXPECT_TRUE(scene.lights.empty());
    EXPECT_TRUE(scene.warnings.empty());
}

TEST(GltfLoader, AllIndexComponentTypesGiveTheSameTriangles) {
    TestGltf t;
    const std::vector<float> quad = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    t.addRoot({{"mesh", t.addMesh(quad, {{"indices", t.addIndices<uint8_t>({0, 1, 2, 0, 2, 3},
                                                                           kUnsignedByte)}})}});
    t.addRoot({{"mesh", t.addMesh(quad, {{"indices", t.addIndices<uint16_t>({0, 1, 2, 0, 2, 3},
                                                                            kUnsignedShort)}})}});
    t.addRoot({{"mesh", t.addMesh(quad, {{"indices", t.addIndices<uint32_t>({0, 1, 2, 0, 2, 3},
                                                                            kUnsignedInt)}})}});
    const Scene scene = t.load();
    ASSERT_EQ(scene.shapes.size(), 3u);
    for (const Shape& shape : scene.shapes) {
        EXPECT_EQ(shape.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
        EXPECT_EQ(shape.positions.size(), 4u);
    }
    EXPECT_EQ(scene.triangleCount(), 6u);
}

TEST(GltfLoader, StripsAndFansBecomeTriangles) {
    TestGltf t;
    const std::vector<float> strip = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
    t.addRoot({{"mesh", t.addMesh(strip, {{"mode", 5}})}});
    const std::vector<float> fan = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 1, 0};
    t.addRoot(
        {{"mesh",
          t.addMesh(fan, {{"mode", 6},
                          {"indices", t.addIndices<uint16_t>({0, 1, 2, 3, 4}, kUnsignedShort)}})}});
    const Scene scene = t.load();
    ASSERT_EQ(scene.shapes.size(), 2u);
    EXPECT_EQ(scene.shapes[0].indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));
    EXPECT_EQ(scene.shapes[1].indices, (std::vector<uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
    for (const Vec3& n : scene.shapes[0].normals) {
        expectNear(n, {0, 0, 1}); // both strip triangles face +Z
    }
}

TEST(GltfLoader, PointsAndLinesAreSkippedWithAWarning) {
    TestGltf t;
    const int mesh = t.addMesh(kTriangle, {{"mode", 0}}, "dots");
    t.doc["meshes"][mesh]["primitives"].push_back(
        {{"attributes", {{"POSITION", t.addVec3(kTriangle)}}}, {"mode", 1}});
    t.doc["meshes"][mesh]["primitives"].push_back(
        {{"attributes", {{"POSITION", t.addVec3(kTriangle)}}}});
    t.addRoot({{"mesh", mesh}});
    const Scene scene = t.load();
    ASSERT_EQ(scene.objects.size(), 1u);
    ASSERT_EQ(scene.shapes.size(), 1u); // only the triangle primitive
    EXPECT_EQ(scene.objects[0].name, "dots");
    ASSERT_EQ(scene.warnings.size(), 2u);
    EXPECT_TRUE(hasWarning(scene, "mesh 0 'dots' primitive 0"));
    EXPECT_TRUE(hasWarning(scene, "mesh 0 'dots' primitive 1"));
}

TEST(GltfLoader, TrsAndMatrixHierarchiesGiveTheSameWorldPositions) {
    // Parent: translate (1, 2, 3), rotate 90 degrees about +Z, scale 2; child: translate (1, 0, 0).
    const json trs = {{"translation", {1, 2, 3}},
                      {"rotation", {0, 0, kSqrtHalf, kSqrtHalf}},
                      {"scale", {2, 2, 2}}};
    const json matrix = {{"matrix", {0, 2, 0, 0, -2, 0, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1}}};
    for (const json& parentTransform : {trs, matrix}) {
        TestGltf t;
        const int child = t.addNode({{"translation", {1, 0, 0}},
                                     {"mesh", t.addMesh({1, 0, 0, 0, 1, 0, 0, 0, 1}, {}, "tri")}});
        json parent = parentTransform;
        parent["children"] = {child};
        t.addRoot(parent);
        const Scene scene = t.load();
        ASSERT_EQ(scene.shapes.size(), 1u);
        const auto& p = scene.shapes[0].positions;
        expectNear(p[0], {1, 6, 3});
        expectNear(p[1], {-1, 4, 3});
        expectNear(p[2], {1, 4, 5});
        const float third = 1.0f / std::sqrt(3.0f);
        expectNear(scene.shapes[0].normals[0], {-third, third, third});
        EXPECT_EQ(scene.objects[0].name, "tri"); // the mesh name when the node has none
        EXPECT_EQ(scene.objects[0].gltfNode, 0);
    }
}

TEST(GltfLoader, MirroringTransformFlipsWindingAndKeepsNormalsConsistent) {
    TestGltf t;
    t.addRoot(
        {{"scale", {-1, 1, 1}},
         {"mesh", t.addMesh(kTriangle, {{"attributes",
                                         {{"NORMAL", t.addVec3({0, 0, 1, 0, 0, 1, 0, 0, 1})}}}})}});
    const Scene scene = t.load();
    const Shape& shape = scene.shapes.at(0);
    EXPECT_EQ(shape.indices, (std::vector<uint32_t>{0, 2, 1}));
    const Vec3 a = shape.positions[shape.indices[0]], b = shape.positions[shape.indices[1]],
               c = shape.positions[shape.indices[2]];
    const Vec3 geometric = normalize(cross(b - a, c - a));
    for (const Vec3& n : shape.normals) {
        expectNear(n, {0, 0, 1});
        EXPECT_GT(dot(n, geometric), 0.99f);
    }
}

TEST(GltfLoader, NormalsUseTheInverseTranspose) {
    TestGltf t;
    const float h = static_cast<float>(kSqrtHalf);
    t.addRoot(
        {{"scale", {2, 1, 1}},
         {"mesh", t.addMesh(kTriangle, {{"attributes",
                                         {{"NORMAL", t.addVec3({h, h, 0, h, h, 0, h, h, 0})}}}})}});
    const Scene scene = t.load();
    const float len = std::sqrt(1.25f);
    expectNear(scene.shapes.at(0).normals[0], {0.5f / len, 1.0f / len, 0});
}

// glTF: without NORMAL, normals are flat. A cube of 8 shared corners (no normals) gets one normal
// per face, not the corner average that would tilt them by up to 55 degrees.
TEST(GltfLoader, MissingNormalsAreFlatFaceNormals) {
    TestGltf t;
    std::vector<float> corners;
    for (int i = 0; i < 8; ++i) {
        corners.insert(corners.end(), {float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)});
    }
    // Two counter-clockwise (seen from outside) triangles per face.
    const std::vector<uint8_t> indices = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                                          2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
    t.addRoot({{"mesh", t.addMesh(corners, {{"indices", t.addIndices(indices, kUnsignedByte)}})}});
    const Scene scene = t.load();
    const Shape& shape = scene.shapes.at(0);
    ASSERT_EQ(shape.triangleCount(), 12u);
    EXPECT_EQ(shape.positions.size(), 24u); // each corner once per face; a face shares its own
    ASSERT_EQ(shape.normals.size(), shape.positions.size());
    for (size_t tri = 0; tri < shape.triangleCount(); ++tri) {
        const uint32_t* v = &shape.indices[3 * tri];
        const Vec3 face = normalize(cross(shape.positions[v[1]] - shape.positions[v[0]],
                                          shape.positions[v[2]] - shape.positions[v[0]]));
        EXPECT_NEAR(std::abs(face.x) + std::abs(face.y) + std::abs(face.z), 1.0f, 1e-6f);
        for (int k = 0; k < 3; ++k) {
            expectNear(shape.normals[v[k]], face);
        }
    }
}

TEST(GltfLoader, InterleavedStrideAndNormalizedTexcoords) {
    TestGltf t;
    // Per vertex: position (3 floats) then a u16 normalized uv pair, stride 16 bytes.
    std::vector<uint8_t> interleaved;
    const float xyz[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const uint16_t uv[3][2] = {{0, 0}, {65535, 0}, {0, 32768}};
    for (int v = 0; v < 3; ++v) {
        for (const float c : xyz[v]) {
            append(interleaved, c);
        }
        append(interleaved, uv[v][0]);
        append(interleaved, uv[v][1]);
    }
    const int view = t.addView(interleaved, 16);
    const int position =
        t.push("accessors",
               {{"bufferView", view}, {"componentType", kFloat}, {"type", "VEC3"}, {"count", 3}});
    const int texcoord = t.push("accessors", {{"bufferView", view},
                                              {"byteOffset", 12},
                                              {"componentType", kUnsignedShort},
                                              {"normalized", true},
                                              {"type", "VEC2"},
                                              {"count", 3}});
    t.push("meshes", {{"primitives",
                       {{{"attributes", {{"POSITION", position}, {"TEXCOORD_0", texcoord}}}}}}});
    t.addRoot({{"mesh", 0}});
    const Scene scene = t.load();
    const Shape& shape = scene.shapes.at(0);
    expectNear(shape.positions[1], {1, 0, 0});
    expectNear(shape.positions[2], {0, 1, 0});
    ASSERT_EQ(shape.uvs.size(), 3u);
    EXPECT_NEAR(shape.uvs[1].x, 1.0f, 1e-6f);
    EXPECT_NEAR(shape.uvs[2].y, 32768.0f / 65535.0f, 1e-6f);
}

TEST(GltfLoader, InstancedMeshGivesOneObjectPerNode) {
    TestGltf t;
    const int mesh = t.addMesh(kTriangle);
    t.addRoot({{"name", "left"}, {"mesh", mesh}, {"translation", {-5, 0, 0}}});
    t.addRoot({{"mesh", mesh}, {"translation", {5, 0, 0}}});
    const Scene scene = t.load();
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.objects[0].name, "left");
    EXPECT_EQ(scene.objects[1].name, "object 1");
    ASSERT_EQ(scene.shapes.size(), 2u);
    EXPECT_EQ(scene.objects[1].shapes, (std::vector<uint32_t>{1}));
    EXPECT_EQ(scene.shapes[1].object, 1u);
    expectNear(scene.shapes[0].positions[0], {-5, 0, 0});
    expectNear(scene.shapes[1].positions[0], {5, 0, 0});
    expectNear(scene.bounds.lo, {-5, 0, 0});
    expectNear(scene.bounds.hi, {6, 1, 0});
}

// EXT_mesh_gpu_instancing: each instance is an object placed by node * T * R * S of its own.
TEST(GltfLoader, GpuInstancesBecomeObjects) {
    TestGltf t;
    const int translation = t.addVec3({1, 0, 0, 0, 2, 0});
    const int scale = t.addVec3({1, 1, 1, 2, 2, 2});
    const std::vector<float> quarterTurnsAboutZ = {0, 0, 0, 1, 0, 0, 0.70710678f, 0.70710678f};
    const int rotation = t.addAccessor(quarterTurnsAboutZ, kFloat, "VEC4", 2);
    const json instancing = {
        {"attributes", {{"TRANSLATION", translation}, {"ROTATION", rotation}, {"SCALE", scale}}}};
    t.addRoot({{"name", "tri"},
               {"translation", {0, 0, 5}},
               {"mesh", t.addMesh(kTriangle)},
               {"extensions", {{"EXT_mesh_gpu_instancing", instancing}}}});
    t.doc["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
    const Scene scene = t.load();
    EXPECT_TRUE(scene.warnings.empty());
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.objects[0].name, "tri [0]");
    EXPECT_EQ(scene.objects[1].name, "tri [1]");
    const Shape& first = scene.shapes.at(scene.objects[0].shapes.at(0));
    const Shape& second = scene.shapes.at(scene.objects[1].shapes.at(0));
    expectNear(first.positions[1], {2, 0, 5});
    // (1, 0, 0) scaled by 2, turned a quarter about Z, moved by (0, 2, 0) and the node's (0, 0, 5).
    expectNear(second.positions[1], {0, 4, 5});

    t.doc["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["SCALE"] =
        t.addVec3({1, 1, 1});
    expectContains(loadError(t.gltf()), {"SCALE has 1 instances where another attribute has 2"});
}

TEST(GltfLoader, WithoutScenesEveryRootNodeIsLoaded) {
    TestGltf t;
    t.doc.erase("scenes");
    const int mesh = t.addMesh(kTriangle);
    const int child = t.addNode({{"name", "child"}, {"mesh", mesh}});
    t.addNode({{"name", "parent"}, {"children", {child}}});
    t.addNode({{"name", "other"}, {"mesh", mesh}});
    const Scene scene = t.load();
    ASSERT_EQ(scene.objects.size(), 2u); // roots in node order: "parent", then "other"
    EXPECT_EQ(scene.objects[0].name, "child");
    EXPECT_EQ(scene.objects[1].name, "other");
}

TEST(GltfLoader, GlbAndExternalFilesLoadLikeEmbeddedJson) {
    TestGltf t;
    t.addRoot({{"mesh", t.addMesh(kTriangle)}});
    const Scene fromGlb = loadGltfMemory(t.glb(), "test.glb");
    ASSERT_EQ(fromGlb.shapes.size(), 1u);
    expectNear(fromGlb.shapes[0].positions[1], {1, 0, 0});

    const auto dir = tempDir("external");
    json doc = t.doc;
    doc["buffers"] = {{{"byteLength", t.bin.size()}, {"uri", "data%20file.bin"}}};
    writeFile(dir / "data file.bin", t.bin);
    writeFile(dir / "scene.gltf", TestGltf::bytes(doc.dump()));
    writeFile(dir / "scene.glb", t.glb());
    const Scene fromFile = loadGltfFile((dir / "scene.gltf").string());
    EXPECT_EQ(fromFile.source, (dir / "scene.gltf").string());
    EXPECT_EQ(fromFile.triangleCount(), 1u);
    EXPECT_EQ(loadGltfFile((dir / "scene.glb").string()).triangleCount(), 1u);
}

// --- materials and textures ---------------------------------------------------------------------

TEST(GltfLoader, MaterialsReadFactorsAndKhrExtensions) {
    TestGltf t;
    t.push("materials", {{"name", "glass"},
                         {"doubleSided", true},
                         {"pbrMetallicRoughness",
                          {{"baseColorFactor", {0.5, 0.25, 0.125, 0.5}},
                           {"metallicFactor", 0.3},
                           {"roughnessFactor", 0.7}}},
                         {"emissiveFactor", {1, 0.5, 0}},
                         {"extensions",
                          {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}},
                           {"KHR_materials_transmission", {{"transmissionFactor", 0.8}}},
                           {"KHR_materials_ior", {{"ior", 1.33}}},
                           {"KHR_materials_volume", {{"thicknessFactor", 0.1}}},
                           {"KHR_materials_specular", {{"specularFactor", 0}}}}}});
    t.push("materials", json::object());
    t.push("materials", {{"pbrMetallicRoughness", {{"metallicFactor", 1.5}}}});
    for (int m = 0; m < 3; ++m) {
        t.addRoot({{"mesh", t.addMesh(kTriangle, {{"material", m}})}});
    }
    const Scene scene = t.load();
    ASSERT_EQ(scene.materials.size(), 3u); // no default needed
    const Material& glass = scene.materials[0];
    EXPECT_EQ(glass.name, "glass");
    expectNear(glass.baseColor, {0.5f, 0.25f, 0.125f});
    EXPECT_FLOAT_EQ(glass.metallic, 0.3f);
    EXPECT_FLOAT_EQ(glass.roughness, 0.7f);
    expectNear(glass.emission, {4, 2, 0});
    EXPECT_FLOAT_EQ(glass.transmission, 0.8f);
    EXPECT_FLOAT_EQ(glass.ior, 1.33f);
    EXPECT_TRUE(glass.doubleSided);
    EXPECT_TRUE(glass.isEmissive());
    EXPECT_FALSE(glass.thinWalled) << "KHR_materials_volume thickness 0.1 makes a solid";

    const Material& plain = scene.materials[1];
    EXPECT_EQ(plain.name, "material 1");
    expectNear(plain.baseColor, {1, 1, 1});
    EXPECT_EQ(plain.metallic, 1.0f);
    EXPECT_EQ(plain.roughness, 1.0f);
    EXPECT_EQ(plain.transmission, 0.0f);
    EXPECT_EQ(plain.ior, 1.5f);
    EXPECT_FALSE(plain.doubleSided);
    EXPECT_FALSE(plain.isEmissive());
    EXPECT_TRUE(plain.thinWalled);

    EXPECT_EQ(scene.materials[2].metallic, 1.0f);
    EXPECT_TRUE(hasWarning(scene, "metallicFactor 1.5 clamped"));
    EXPECT_EQ(scene.shapes[2].material, 2u);
}

TEST(GltfLoader, TexturesAreDecodedLinearisedAndWrapped) {
    TestGltf t;
    const std::vector<uint8_t> texels = {128, 0, 255, 255, 255, 255, 255, 128};
    const int image = t.push("images", {{"name", "two texels"},
                                        {"mimeType", "image/png"},
                                        {"bufferView", t.addView(png(2, 1, texels))}});
    t.push("samplers", {{"wrapS", 33071}, {"wrapT", 33648}});
    t.push("textures", {{"source", image}, {"sampler", 0}});
    t.push("materials",
           {{"pbrMetallicRoughness",
             {{"baseColorTexture", {{"index", 0}}}, {"metallicRoughnessTexture", {{"index", 0}}}}},
            {"emissiveTexture", {{"index", 0}, {"texCoord", 2}}}});
    t.addRoot({{"mesh", t.addMesh(kTriangle, {{"material", 0}})}});
    const Scene scene = t.load();
    ASSERT_EQ(scene.textures.size(), 2u); // once as sRGB, once linear
    const Material& material = scene.materials[0];
    ASSERT_TRUE(material.baseColorTexture.present());
    ASSERT_TRUE(material.metallicRoughnessTexture.present());
    EXPECT_FALSE(material.emissiveTexture.present()); // only TEXCOORD_0 and _1 exist
    EXPECT_TRUE(hasWarning(scene, "texCoord 2"));

    const Texture& colour = scene.textures[static_cast<size_t>(material.baseColorTexture.texture)];
    const Texture& linear =
        scene.textures[static_cast<size_t>(material.metallicRoughnessTexture.texture)];
    EXPECT_TRUE(colour.srgb);
    EXPECT_FALSE(linear.srgb);
    EXPECT_EQ(colour.width, 2);
    EXPECT_EQ(colour.height, 1);
    EXPECT_EQ(colour.name, "two texels");
    EXPECT_EQ(colour.wrapS, TextureWrap::ClampToEdge);
    EXPECT_EQ(colour.wrapT, TextureWrap::MirroredRepeat);
    ASSERT_EQ(colour.rgba.size(), 8u);
    const float c = 128.0f / 255.0f;
    EXPECT_NEAR(colour.rgba[0], std::pow((c + 0.055f) / 1.055f, 2.4f), 1e-6f);
    EXPECT_NEAR(colour.rgba[2], 1.0f, 1e-6f);
    EXPECT_NEAR(colour.rgba[7], c, 1e-6f); // alpha stays linear
    EXPECT_NEAR(linear.rgba[0], c, 1e-6f);
}

TEST(GltfLoader, UndecodableImagesAreWarnedAboutAndIgnored) {
    TestGltf t;
    const std::vector<uint8_t> garbage = {1, 2, 3, 4, 5, 6, 7, 8};
    t.push("images", {{"mimeType", "image/png"}, {"bufferView", t.addView(garbage)}});
    t.push("textures", {{"source", 0}});
    t.push("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
    t.addRoot({{"mesh", t.addMesh(kTriangle, {{"material", 0}})}});
    const Scene scene = t.load();
    EXPECT_TRUE(scene.textures.empty());
    EXPECT_FALSE(scene.materials.at(0).baseColorTexture.present());
    EXPECT_TRUE(hasWarning(scene, "not PNG or JPEG"));
}

// --- lights and cameras -------------------------------------------------------------------------

TEST(GltfLoader, PunctualLightsArePlacedByTheirNodes) {
    TestGltf t;
    t.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    t.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"name", "bulb"}, {"type", "point"}, {"color", {1, 0.5, 0.25}}, {"intensity", 10}},
        {{"type", "spot"},
         {"intensity", 5},
         {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}},
        {{"type", "directional"}, {"intensity", 2}, {"range", 3}},
        {{"type", "spot"}, {"spot", json::object()}}};
    const auto link = [](int light) { return json{{"KHR_lights_punctual", {{"light", light}}}}; };
    t.addRoot({{"name", "lamp"}, {"translation", {1, 2, 3}}, {"extensions", link(0)}});
    // Rotated 90 degrees about +X: local -Z points along world +Y.
    t.addRoot({{"name", "spot node"},
               {"translation", {0, 1, 0}},
               {"rotation", {kSqrtHalf, 0, 0, kSqrtHalf}},
               {"extensions", link(1)}});
    const int sun = t.addNode({{"extensions", link(2)}});
    t.addRoot({{"rotation", {0, kSqrtHalf, 0, kSqrtHalf}}, {"children", {sun}}});
    t.addRoot({{"extensions", link(3)}});
    const Scene scene = t.load();
    ASSERT_EQ(scene.lights.size(), 4u);

    const Light& bulb = scene.lights[0];
    EXPECT_EQ(bulb.name, "bulb");
    EXPECT_EQ(bulb.type, LightType::Point);
    EXPECT_EQ(bulb.gltfNode, 0);
    expectNear(bulb.position, {1, 2, 3});
    expectNear(bulb.intensity, {10, 5, 2.5f});

    const Light& spot = scene.lights[1];
    EXPECT_EQ(spot.name, "spot node");
    EXPECT_EQ(spot.type, LightType::Spot);
    expectNear(spot.position, {0, 1, 0});
    expectNear(spot.direction, {0, 1, 0});
    expectNear(spot.intensity, {5, 5, 5});
    EXPECT_FLOAT_EQ(spot.innerConeAngle, 0.2f);
    EXPECT_FLOAT_EQ(spot.outerConeAngle, 0.6f);

    const Light& directional = scene.lights[2];
    EXPECT_EQ(directional.name, "light 2");
    EXPECT_EQ(directional.type, LightType::Directional);
    EXPECT_EQ(directional.gltfNode, sun);
    expectNear(directional.direction, {-1, 0, 0}); // -Z turned 90 degrees about +Y
    EXPECT_FLOAT_EQ(directional.range, 3.0f);

    EXPECT_FLOAT_EQ(scene.lights[3].innerConeAngle, 0.0f); // glTF defaults
    EXPECT_FLOAT_EQ(scene.lights[3].outerConeAngle, 0.78539816f);
    expectNear(scene.lights[3].intensity, {1, 1, 1});
}

TEST(GltfLoader, SpotConesAreValidated) {
    for (const auto& [inner, outer] :
         {std::pair{0.7, 0.6}, std::pair{0.0, 0.0}, std::pair{0.1, 2.0}, std::pair{-0.1, 0.5}}) {
        TestGltf t;
        t.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
            {{"type", "spot"}, {"spot", {{"innerConeAngle", inner}, {"outerConeAngle", outer}}}}};
        t.addRoot({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
        expectContains(loadError(t.gltf()), {"test.gltf: ", "spot cone angles", "light 0, node 0"});
    }
}

TEST(GltfLoader, BadLightReferencesAreErrors) {
    for (const json& link :
         {json{{"light", 3}}, json{{"light", -1}}, json{{"light", "zero"}}, json::object()}) {
        TestGltf t;
        t.doc["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}}};
        t.addRoot({{"name", "lamp"}, {"extensions", {{"KHR_lights_punctual", link}}}});
        expectContains(loadError(t.gltf()), {"test.gltf: ", "light", "(node 0 'lamp')"});
    }
}

TEST(GltfLoader, EmissiveObjectsBecomeLightsAfterPunctualOnes) {
    TestGltf t;
    t.doc["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}}};
    t.push("materials",
           {{"emissiveFactor", {1, 1, 1}},
            {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 17}}}}}});
    t.push("materials", json::object());
    t.addRoot({{"name", "wall"}, {"mesh", t.addMesh(kTriangle, {{"material", 1}})}});
    const int lamp = t.addMesh(kTriangle, {{"material", 1}}, "lamp mesh");
    t.doc["meshes"][lamp]["primitives"].push_back(
        {{"attributes", {{"POSITION", t.addVec3(kTriangle)}}}, {"material", 0}});
    t.addRoot({{"mesh", lamp}});
    t.addRoot({{"name", "bulb"}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    const Scene scene = t.load();
    ASSERT_EQ(scene.lights.size(), 2u);
    EXPECT_EQ(scene.lights[0].type, LightType::Point);
    EXPECT_EQ(scene.lights[0].name, "bulb");
    const Light& area = scene.lights[1];
    EXPECT_EQ(area.type, LightType::Emissive);
    EXPECT_EQ(area.name, "lamp mesh");
    EXPECT_EQ(area.object, 1u);
    EXPECT_EQ(area.gltfNode, 1);
    EXPECT_EQ(scene.objects[1].light, 1u);
    EXPECT_EQ(scene.objects[0].light, kNoId);
    expectNear(scene.materials[0].emission, {17, 17, 17});
}

TEST(GltfLoader, PerspectiveAndOrthographicCamerasAreLoaded) {
    TestGltf t;
    t.push("cameras", {{"name", "main"},
                       {"type", "perspective"},
                       {"perspective", {{"yfov", 0.7}, {"znear", 0.05}}}});
    t.push("cameras", {{"type", "orthographic"},
                       {"orthographic", {{"xmag", 2}, {"ymag", 0.5}, {"znear", 0}, {"zfar", 10}}}});
    t.addRoot({{"camera", 0},
               {"translation", {0, 1, 3.8}},
               {"rotation", {0, kSqrtHalf, 0, kSqrtHalf}},
               {"scale", {1, 3, 1}}});
    t.addRoot({{"camera", 1}});
    const Scene scene = t.load();
    ASSERT_EQ(scene.cameras.size(), 2u);
    const Camera& camera = scene.cameras[0];
    EXPECT_EQ(camera.name, "main");
    EXPECT_FALSE(camera.orthographic);
    expectNear(camera.position, {0, 1, 3.8f});
    expectNear(camera.forward, {-1, 0, 0});
    expectNear(camera.up, {0, 1, 0});
    EXPECT_FLOAT_EQ(camera.yfov, 0.7f);
    EXPECT_EQ(camera.aspectRatio, 0.0f);
    EXPECT_FLOAT_EQ(camera.znear, 0.05f);
    const Camera& ortho = scene.cameras[1];
    EXPECT_TRUE(ortho.orthographic);
    EXPECT_FLOAT_EQ(ortho.ymag, 0.5f);
    EXPECT_FLOAT_EQ(ortho.aspectRatio, 4.0f); // xmag / ymag
    EXPECT_FALSE(hasWarning(scene, "orthographic"));
}

// --- extensions ---------------------------------------------------------------------------------

TEST(GltfLoader, RequiredUnsupportedExtensionsAreRefused) {
    TestGltf t;
    t.addRoot({{"mesh", t.addMesh(kTriangle)}});
    t.doc["extensionsUsed"] = {"KHR_materials_volume",  "KHR_texture_transform",
                               "KHR_mesh_quantization", "EXT_unknown",
                               "KHR_materials_sheen",   "EXT_unknown"};
    t.doc["extensionsRequired"] = {"KHR_materials_volume", "KHR_texture_transform"};
    const Scene scene = t.load();
    // Each unsupported extension is warned about once, by name; supported ones not at all.
    const auto count = [&](const std::string& part) {
        return std::count_if(scene.warnings.begin(), scene.warnings.end(),
                             [&](const std::string& w) { return w.find(part) != w.npos; });
    };
    EXPECT_EQ(count("extension EXT_unknown is not supported"), 1);
    EXPECT_EQ(count("extension KHR_materials_sheen is not supported"), 1);
    EXPECT_EQ(count("KHR_materials_volume"), 0);
    EXPECT_EQ(count("KHR_texture_transform"), 0);
    EXPECT_EQ(count("KHR_mesh_quantization"), 0);
    EXPECT_EQ(scene.warnings.size(), 2u);

    t.doc["extensionsRequired"] = {"KHR_materials_volume", "EXT_unknown"};
    expectContains(loadError(t.gltf()), {"test.gltf: ", "unsupported extension EXT_unknown"});
    t.doc["extensionsRequired"] = {"KHR_materials_sheen", "KHR_texture_transform", "EXT_unknown"};
    expectContains(loadError(t.gltf()),
                   {"unsupported extensions KHR_materials_sheen, EXT_unknown"});
}

// --- malformed input ----------------------------------------------------------------------------

TEST(GltfLoader, TruncatedGlbIsAnError) {
    TestGltf t;
    t.addRoot({{"mesh", t.addMesh(kTriangle)}});
    std::vector<uint8_t> glb = t.glb();
    glb.resize(glb.size() - 10);
    expectContains(loadError(glb, "cut.glb"), {"cut.glb: ", "truncated GLB"});
    expectContains(loadError({'g', 'l', 'T', 'F', 2, 0}, "tiny.glb"),
                   {"tiny.glb: ", "truncated GLB"});

    // A BIN chunk whose data runs past the declared length by less than its 8-byte header.
    glb = t.glb();
    uint32_t binLength = 0;
    uint32_t jsonLength = 0;
    std::memcpy(&jsonLength, glb.data() + 12, 4);
    std::memcpy(&binLength, glb.data() + 20 + jsonLength, 4);
    binLength += 4;
    std::memcpy(glb.data() + 20 + jsonLength, &binLength, 4);
    expectContains(loadError(glb, "long.glb"), {"long.glb: ", "truncated GLB"});
}

TEST(GltfLoader, AccessorOutOfItsBufferIsAnError) {
    TestGltf t;
    t.addRoot({{"mesh", t.addMesh(kTriangle, json::object(), "floor")}});
    t.doc["accessors"][0]["count"] = 4; // one element more than the view holds
    expectContains(loadError(t.gltf()),
                   {"test.gltf: ", "need 48 bytes",
                    "accessor 0 (POSITION), mesh 0 'floor' primitive 0, node 0"});

    TestGltf u;
    u.addRoot({{"mesh", u.addMesh(kTriangle)}});
    u.doc["bufferViews"][0]["byteOffset"] = 1u << 30;
    expectContains(loadError(u.gltf()), {"test.gltf: ", "lies outside buffer 0"});

    TestGltf huge;
    huge.addRoot({{"mesh", huge.addMesh(kTriangle)}});
    huge.doc["accessors"][0]["count"] = uint64_t{1} << 40;
    expectContains(loadError(huge.gltf()), {"test.gltf: ", "more than the limit of 2147483648"});
}

TEST(GltfLoader, IndexOutOfRangeIsAnError) {
    TestGltf t;
    t.addRoot(
        {{"mesh",
          t.addMesh(kTriangle, {{"indices", t.addIndices<uint16_t>({0, 1, 5}, kUnsignedShort)}})}});
    expectContains(
        loadError(t.gltf()),
        {"test.gltf: ", "index 5 at position 2 is out of range for 3 vertices", "(indices)"});
}

TEST(GltfLoader, MissingExternalBufferIsAnError) {
    TestGltf t;
    t.addRoot({{"mesh", t.addMesh(kTriangle)}});
    json doc = t.doc;
    doc["buffers"] = {{{"byteLength", t.bin.size()}, {"uri", "missing.bin"}}};
    const auto dir = tempDir("missing");
    writeFile(dir / "scene.gltf", TestGltf::bytes(doc.dump()));
    try {
        loadGltfFile((dir / "scene.gltf").string());
        ADD_FAILURE() << "loaded without error";
    } catch (const SceneError& e) {
        expectContains(e.what(), {"scene.gltf: ", "cannot read external file", "missing.bin"});
    }
    // From memory without a base directory no file is read.
    expectContains(loadError(TestGltf::bytes(doc.dump())),
                   {"test.gltf: ", "missing.bin", "refused"});
    try {
        loadGltfFile((dir / "absent.gltf").string());
        ADD_FAILURE() << "loaded without error";
    } catch (const SceneError& e) {
        expectContains(e.what(), {"absent.gltf: ", "cannot read the file"});
    }
}

TEST(GltfLoader, NonFiniteValuesAreErrors) {
    TestGltf nanPosition;
    nanPosition.addRoot({{"mesh", nanPosition.addMesh({0, 0, 0, NAN, 0, 0, 0, 1, 0})}});
    expectContains(loadError(nanPosition.gltf()), {"test.gltf: ", "position 1 is not finite"});

    // Each matrix is finite, their product is not.
    TestGltf overflow;
    const json huge = {1e300, 0, 0, 0, 0, 1e300, 0, 0, 0, 0, 1e300, 0, 0, 0, 0, 1};
    const int child = overflow.addNode({{"name", "inner"}, {"matrix", huge}});
    overflow.addRoot({{"matrix", huge}, {"children", {child}}});
    expectContains(loadError(overflow.gltf()),
                   {"test.gltf: ", "world transform is not finite", "(node 0 'inner')"});

    // JSON has no NaN; a number too large for a double is refused by the parser.
    std::string text =
        R"({"asset":{"version":"2.0"},"nodes":[{"matrix":[1e400,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]}]})";
    expectContains(loadError(TestGltf::bytes(text)), {"test.gltf: ", "invalid glTF", "1e400"});
}

TEST(GltfLoader, BadJsonAndStructureAreErrors) {
    expectContains(loadError(TestGltf::bytes("{\"asset\": {\"version\": \"2.0\"}, ")),
                   {"test.gltf: ", "invalid glTF"});
    expectContains(loadError({}), {"test.gltf: ", "empty input"});
    expectContains(loadError(TestGltf::bytes(std::string(300, '[') + std::string(300, ']'))),
                   {"test.gltf: ", "nested deeper"});

    TestGltf cycle;
    cycle.addRoot({{"children", {1}}});
    cycle.addNode({{"children", {0}}});
    expectContains(loadError(cycle.gltf()), {"test.gltf: ", "reached twice", "(node 0)"});

    TestGltf sparse;
    sparse.addRoot({{"mesh", sparse.addMesh(kTriangle)}});
    sparse.doc["accessors"][0]["sparse"] = {
        {"count", 1},
        {"indices", {{"bufferView", 0}, {"componentType", kUnsignedShort}}},
        {"values", {{"bufferView", 0}}}};
    expectContains(loadError(sparse.gltf()), {"test.gltf: ", "sparse accessors are not supported"});

    TestGltf badMesh;
    badMesh.addRoot({{"name", "n"}, {"mesh", 4}});
    expectContains(loadError(badMesh.gltf()),
                   {"test.gltf: ", "mesh 4 does not exist", "(node 0 'n')"});

    TestGltf badMaterial;
    badMaterial.addRoot({{"mesh", badMaterial.addMesh(kTriangle, {{"material", 2}})}});
    expectContains(loadError(badMaterial.gltf()), {"test.gltf: ", "material 2 does not exist"});

    TestGltf badChild;
    badChild.addRoot({{"children", {7}}});
    expectContains(loadError(badChild.gltf()), {"test.gltf: ", "node 7 does not exist"});
}

// --- the shared test scenes ---------------------------------------------------------------------

// Every .gltf/.glb under $LIGHTSCOPE_SHARED_SCENES (e.g. /work/shared/scenes) loads with
// consistent data, or is refused for the right reason.
TEST(GltfLoader, SharedScenes) {
    const char* root = std::getenv("LIGHTSCOPE_SHARED_SCENES");
    if (root == nullptr || !std::filesystem::is_directory(root)) {
        GTEST_SKIP() << "LIGHTSCOPE_SHARED_SCENES is not set to a directory";
    }
    size_t loaded = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
        const std::string extension = entry.path().extension().string();
        if (extension != ".gltf" && extension != ".glb") {
            continue;
        }
        const std::string name = entry.path().stem().string();
        SCOPED_TRACE(entry.path().string());
        if (name == "IridescenceSuzanne") {
            try {
                loadGltfFile(entry.path().string());
                ADD_FAILURE() << "loaded a file that requires KHR_materials_iridescence";
            } catch (const SceneError& e) {
                expectContains(e.what(), {"KHR_materials_iridescence"});
            }
            continue;
        }
        const Scene scene = loadGltfFile(entry.path().string());
        ++loaded;
        EXPECT_FALSE(scene.objects.empty());
        EXPECT_GT(scene.triangleCount(), 0u);
        EXPECT_FALSE(scene.bounds.empty());
        for (const Shape& shape : scene.shapes) {
            ASSERT_EQ(shape.normals.size(), shape.positions.size());
            ASSERT_LT(shape.material, scene.materials.size());
            for (const uint32_t index : shape.indices) {
                ASSERT_LT(index, shape.positions.size());
            }
            for (const Vec3& n : shape.normals) {
                ASSERT_NEAR(length(n), 1.0f, 1e-4f);
            }
        }
        if (name == "cornell" || name == "cornell_point") {
            const bool area = name == "cornell";
            EXPECT_EQ(scene.objects.size(), area ? 8u : 7u);
            EXPECT_EQ(scene.materials.size(), area ? 6u : 5u);
            EXPECT_EQ(scene.triangleCount(), 16166u);
            ASSERT_EQ(scene.lights.size(), 1u);
            ASSERT_EQ(scene.cameras.size(), 1u);
            expectNear(scene.cameras[0].position, {0, 1, 3.8f});
            expectNear(scene.cameras[0].forward, {0, 0, -1});
            EXPECT_FLOAT_EQ(scene.cameras[0].aspectRatio, 1.0f);
            const Light& light = scene.lights[0];
            if (area) {
                EXPECT_EQ(light.type, LightType::Emissive);
                EXPECT_EQ(light.name, "area_light");
                EXPECT_EQ(scene.objects[light.object].name, "area_light");
                expectNear(scene.materials[5].emission, {17, 17, 17});
            } else {
                EXPECT_EQ(light.type, LightType::Point);
                expectNear(light.position, {0, 1.9f, 0});
                expectNear(light.intensity, {1.0625f, 1.0625f, 1.0625f});
            }
            EXPECT_EQ(scene.objects[area ? 6 : 5].name, "mirror_box");
            EXPECT_FLOAT_EQ(scene.materials[4].transmission, 1.0f);
            EXPECT_FLOAT_EQ(scene.materials[4].ior, 1.5f);
        } else if (name == "EmissiveStrengthTest") {
            EXPECT_EQ(scene.objects.size(), 6u);
            EXPECT_EQ(scene.triangleCount(), 90u);
            EXPECT_EQ(scene.lights.size(), 5u);
            for (const Light& light : scene.lights) {
                EXPECT_EQ(light.type, LightType::Emissive);
            }
        } else if (name == "Box") {
            EXPECT_EQ(scene.objects.size(), 1u);
            EXPECT_EQ(scene.triangleCount(), 12u);
        } else if (name == "MetalRoughSpheresNoTextures") {
            EXPECT_EQ(scene.objects.size(), 102u);
            EXPECT_EQ(scene.materials.size(), 99u);
        } else if (name == "TransmissionTest") {
            EXPECT_EQ(scene.objects.size(), 22u);
            EXPECT_EQ(scene.cameras.size(), 1u);
            EXPECT_EQ(scene.lights.size(), 9u); // objects with the emissive "LabelMaterial"
            EXPECT_FALSE(scene.textures.empty());
        }
    }
    EXPECT_GT(loaded, 0u);
}

} // namespace
} // namespace ls
