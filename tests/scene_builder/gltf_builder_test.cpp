// Tests of GltfBuilder, the mesh generators, the Cornell demo scene and the generated test scenes:
// every output is parsed back with tinygltf and checked against what was asked for, then loaded
// with the engine's loader.
#include "scene/demo_scenes.h"
#include "scene/gltf_builder.h"
#include "scene/gltf_loader.h"
#include "support/test_scenes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <map>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace ls {
namespace {

constexpr float kEps = 1e-6f;

tinygltf::Model parseGlb(const std::vector<uint8_t>& glb) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = loader.LoadBinaryFromMemory(&model, &err, &warn, glb.data(),
                                                static_cast<unsigned int>(glb.size()));
    EXPECT_TRUE(ok) << err;
    EXPECT_EQ(err, "");
    EXPECT_EQ(warn, "");
    return model;
}

tinygltf::Model parseJson(const std::string& json) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = loader.LoadASCIIFromString(&model, &err, &warn, json.data(),
                                               static_cast<unsigned int>(json.size()), "");
    EXPECT_TRUE(ok) << err;
    EXPECT_EQ(err, "");
    EXPECT_EQ(warn, "");
    return model;
}

tinygltf::Model parse(const GltfBuilder& builder) {
    return parseGlb(builder.toGlb());
}

// The elements of a tightly packed accessor.
template <typename T> std::vector<T> read(const tinygltf::Model& model, int accessorIndex) {
    const auto& accessor = model.accessors.at(accessorIndex);
    const auto& view = model.bufferViews.at(accessor.bufferView);
    const auto& buffer = model.buffers.at(view.buffer);
    std::vector<T> out(accessor.count);
    EXPECT_EQ(view.byteLength, out.size() * sizeof(T));
    std::memcpy(out.data(), buffer.data.data() + view.byteOffset + accessor.byteOffset,
                out.size() * sizeof(T));
    return out;
}

const tinygltf::Primitive& primitive(const tinygltf::Model& model, const tinygltf::Node& node) {
    return model.meshes.at(node.mesh).primitives.at(0);
}

MeshData meshOf(const tinygltf::Model& model, const tinygltf::Node& node) {
    const auto& p = primitive(model, node);
    MeshData out;
    out.positions = read<Vec3>(model, p.attributes.at("POSITION"));
    out.normals = read<Vec3>(model, p.attributes.at("NORMAL"));
    out.indices = read<uint32_t>(model, p.indices);
    return out;
}

// Triangles over all mesh node instances.
size_t triangleCount(const tinygltf::Model& model) {
    size_t count = 0;
    for (const auto& node : model.nodes) {
        if (node.mesh >= 0) {
            count += model.accessors.at(primitive(model, node).indices).count / 3;
        }
    }
    return count;
}

const tinygltf::Node& node(const tinygltf::Model& model, const std::string& name) {
    for (const auto& n : model.nodes) {
        if (n.name == name) {
            return n;
        }
    }
    throw std::runtime_error("no node " + name);
}

const tinygltf::Material& material(const tinygltf::Model& model, const std::string& name) {
    for (const auto& m : model.materials) {
        if (m.name == name) {
            return m;
        }
    }
    throw std::runtime_error("no material " + name);
}

std::vector<std::string> names(const auto& items) {
    std::vector<std::string> out;
    for (const auto& item : items) {
        out.push_back(item.name);
    }
    return out;
}

double extensionNumber(const tinygltf::Material& m, const std::string& extension,
                       const std::string& field) {
    return m.extensions.at(extension).Get(field).GetNumberAsDouble();
}

int nodeLight(const tinygltf::Node& n) {
    return n.extensions.at("KHR_lights_punctual").Get("light").GetNumberAsInt();
}

Vec3 vec3(const std::vector<double>& v) {
    return {static_cast<float>(v.at(0)), static_cast<float>(v.at(1)), static_cast<float>(v.at(2))};
}

Quat quat(const std::vector<double>& v) {
    if (v.empty()) {
        return {};
    }
    return {static_cast<float>(v.at(0)), static_cast<float>(v.at(1)), static_cast<float>(v.at(2)),
            static_cast<float>(v.at(3))};
}

void expectNear(Vec3 a, Vec3 b, float eps = kEps) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

double surfaceArea(const MeshData& m) {
    double area = 0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const Vec3 p0 = m.positions[m.indices[t]], p1 = m.positions[m.indices[t + 1]],
                   p2 = m.positions[m.indices[t + 2]];
        area += 0.5 * length(cross(p1 - p0, p2 - p0));
    }
    return area;
}

// Every triangle is counter-clockwise about its vertices' normals.
void expectWindingMatchesNormals(const MeshData& m) {
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
        const Vec3 n = m.normals[a] + m.normals[b] + m.normals[c];
        ASSERT_GT(dot(cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]), n),
                  0)
            << "triangle " << t / 3;
    }
}

// A small builder with one of everything.
GltfBuilder sampleBuilder() {
    GltfBuilder b("sample");
    MaterialDesc full = MaterialDesc::glass("everything", 1.33f, 0.25f);
    full.baseColor = {0.5f, 0.25f, 0.125f};
    full.emissiveFactor = {1, 0.5f, 0};
    full.emissiveStrength = 4;
    full.transmission = 0.75f;
    full.specular = 0.5f;
    full.specularColor = Rgb{1, 0, 0};
    full.doubleSided = true;
    const int m = b.addMaterial(full);
    const int parent = b.addMeshNode("parent", mesh::unitCube(), m, {.translation = {1, 2, 3}});
    b.addMeshNode("child", mesh::uvSphere(0.5f, 8, 4), m, {.scale = {2, 2, 2}}, parent);
    b.addPointLight("point", {0, 3, 0}, 5, {1, 0.5f, 0.25f});
    b.addSpotLight("spot", {1, 1, 1}, {0, -1, 0}, 7, 0.1f, 0.5f);
    b.addDirectionalLight("sun", {1, -1, 0}, 1000);
    b.addCameraNode({.name = "cam"}, {0, 0, 5}, {0, 0, 0});
    return b;
}

// ---- output formats --------------------------------------------------------------------------

TEST(GltfBuilder, GlbAndJsonParseWithoutErrorsOrWarnings) {
    const GltfBuilder b = sampleBuilder();
    const std::vector<uint8_t> glb = b.toGlb();
    ASSERT_GE(glb.size(), 12u);
    EXPECT_EQ(std::string(glb.begin(), glb.begin() + 4), "glTF");
    const tinygltf::Model fromGlb = parseGlb(glb);
    EXPECT_TRUE(fromGlb.buffers.at(0).uri.empty());

    const std::string json = b.toGltfJson();
    EXPECT_NE(json.find("\"uri\": \"data:application/octet-stream;base64,"), std::string::npos);
    const tinygltf::Model fromJson = parseJson(json);

    for (const tinygltf::Model* model : {&fromGlb, &fromJson}) {
        EXPECT_EQ(model->nodes.size(), 6u);
        EXPECT_EQ(model->buffers.size(), 1u);
        EXPECT_EQ(model->buffers[0].data, fromGlb.buffers[0].data);
        EXPECT_EQ(model->asset.version, "2.0");
        EXPECT_EQ(model->defaultScene, 0);
        EXPECT_EQ(model->scenes.at(0).name, "sample");
    }
}

TEST(GltfBuilder, OutputIsDeterministic) {
    EXPECT_EQ(sampleBuilder().toGlb(), sampleBuilder().toGlb());
    EXPECT_EQ(sampleBuilder().toGltfJson(), sampleBuilder().toGltfJson());
    const GltfBuilder cornell = makeCornellBox(CornellLight::Area);
    EXPECT_EQ(cornell.toGlb(), makeCornellBox(CornellLight::Area).toGlb());
    EXPECT_EQ(cornell.toGlb(), cornell.toGlb());
    EXPECT_EQ(makeCornellBox(CornellLight::Point).toGltfJson(),
              makeCornellBox(CornellLight::Point).toGltfJson());
}

TEST(GltfBuilder, FloatsAreWrittenAsShortestDecimals) {
    const std::string json = makeCornellBox(CornellLight::Area).toGltfJson();
    EXPECT_NE(json.find("0.725"), std::string::npos);
    EXPECT_EQ(json.find("0.7250000"), std::string::npos);
    EXPECT_EQ(json.find("-0.0,"), std::string::npos);
}

TEST(GltfBuilder, WriteFileChoosesFormatByExtension) {
    const GltfBuilder b = sampleBuilder();
    const auto glbPath = test::writeTemp(b, "sample.glb");
    const auto gltfPath = test::writeTemp(b, "sample.gltf");
    const auto slurp = [](const std::filesystem::path& path) {
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    const std::vector<uint8_t> glb = b.toGlb();
    EXPECT_EQ(slurp(glbPath), std::string(glb.begin(), glb.end()));
    EXPECT_EQ(slurp(gltfPath), b.toGltfJson());
}

TEST(GltfBuilder, WriteFileFailuresNameThePath) {
    const GltfBuilder b = sampleBuilder();
    const auto expectThrowNaming = [&](const std::filesystem::path& path) {
        try {
            b.writeFile(path);
            ADD_FAILURE() << "no exception for " << path;
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
        }
    };
    expectThrowNaming(test::writeTemp(b, "x.glb").parent_path() / "scene.obj");
    expectThrowNaming("/nonexistent-lightscope-dir/scene.glb");
}

// ---- contents --------------------------------------------------------------------------------

TEST(GltfBuilder, MaterialValuesAndExtensions) {
    const tinygltf::Model model = parse(sampleBuilder());
    const tinygltf::Material& m = model.materials.at(0);
    EXPECT_EQ(m.name, "everything");
    EXPECT_EQ(m.pbrMetallicRoughness.baseColorFactor, (std::vector<double>{0.5, 0.25, 0.125, 1}));
    EXPECT_EQ(m.pbrMetallicRoughness.metallicFactor, 0.0);
    EXPECT_EQ(m.pbrMetallicRoughness.roughnessFactor, 0.0);
    EXPECT_EQ(m.emissiveFactor, (std::vector<double>{1, 0.5, 0}));
    EXPECT_TRUE(m.doubleSided);
    EXPECT_EQ(extensionNumber(m, "KHR_materials_emissive_strength", "emissiveStrength"), 4.0);
    EXPECT_EQ(extensionNumber(m, "KHR_materials_transmission", "transmissionFactor"), 0.75);
    EXPECT_EQ(extensionNumber(m, "KHR_materials_ior", "ior"), 1.33);
    EXPECT_EQ(extensionNumber(m, "KHR_materials_volume", "thicknessFactor"), 0.25);
    EXPECT_EQ(extensionNumber(m, "KHR_materials_specular", "specularFactor"), 0.5);
    const auto& colour = m.extensions.at("KHR_materials_specular").Get("specularColorFactor");
    ASSERT_EQ(colour.ArrayLen(), 3u);
    EXPECT_EQ(colour.Get(0).GetNumberAsDouble(), 1.0);
    EXPECT_EQ(colour.Get(1).GetNumberAsDouble(), 0.0);
    EXPECT_EQ(model.extensionsUsed,
              (std::vector<std::string>{"KHR_lights_punctual", "KHR_materials_emissive_strength",
                                        "KHR_materials_ior", "KHR_materials_specular",
                                        "KHR_materials_transmission", "KHR_materials_volume"}));
}

TEST(GltfBuilder, DefaultMaterialWritesNoExtensions) {
    GltfBuilder b;
    b.addMeshNode("cube", mesh::unitCube(), b.addMaterial({.name = "plain"}));
    const tinygltf::Model model = parse(b);
    EXPECT_TRUE(model.materials.at(0).extensions.empty());
    EXPECT_TRUE(model.extensionsUsed.empty());
    EXPECT_EQ(model.materials[0].pbrMetallicRoughness.metallicFactor, 1.0);
}

TEST(GltfBuilder, MeshDataRoundTrips) {
    const MeshData sphere = mesh::uvSphere(0.5f, 8, 4);
    GltfBuilder b;
    b.addMeshNode("sphere", sphere, -1);
    const tinygltf::Model model = parse(b);
    const auto& p = primitive(model, model.nodes.at(0));
    EXPECT_EQ(p.material, -1);
    EXPECT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);
    EXPECT_EQ(model.accessors.at(p.indices).componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    const MeshData back = meshOf(model, model.nodes[0]);
    const auto uvs = read<Vec2>(model, p.attributes.at("TEXCOORD_0"));
    ASSERT_EQ(back.positions.size(), sphere.positions.size());
    for (size_t i = 0; i < sphere.positions.size(); ++i) {
        expectNear(back.positions[i], sphere.positions[i], 0);
        expectNear(back.normals[i], sphere.normals[i], 0);
        EXPECT_EQ(uvs[i].x, sphere.uvs[i].x);
        EXPECT_EQ(uvs[i].y, sphere.uvs[i].y);
    }
    EXPECT_EQ(back.indices, sphere.indices);
    const auto& positions = model.accessors.at(p.attributes.at("POSITION"));
    EXPECT_EQ(positions.minValues, (std::vector<double>{-0.5, -0.5, -0.5}));
    EXPECT_EQ(positions.maxValues, (std::vector<double>{0.5, 0.5, 0.5}));
}

TEST(GltfBuilder, NodeHierarchyAndTransforms) {
    const tinygltf::Model model = parse(sampleBuilder());
    const auto& roots = model.scenes.at(0).nodes;
    EXPECT_EQ(roots, (std::vector<int>{0, 2, 3, 4, 5}));
    EXPECT_EQ(model.nodes.at(0).children, (std::vector<int>{1}));
    EXPECT_EQ(model.nodes[0].translation, (std::vector<double>{1, 2, 3}));
    EXPECT_TRUE(model.nodes[0].rotation.empty());
    EXPECT_TRUE(model.nodes[0].scale.empty());
    EXPECT_EQ(model.nodes[1].scale, (std::vector<double>{2, 2, 2}));
    EXPECT_TRUE(model.nodes[1].translation.empty());
}

TEST(GltfBuilder, PunctualLightsOnNodes) {
    const tinygltf::Model model = parse(sampleBuilder());
    ASSERT_EQ(model.lights.size(), 3u);
    EXPECT_EQ(names(model.lights), (std::vector<std::string>{"point", "spot", "sun"}));
    EXPECT_EQ(model.lights[0].type, "point");
    EXPECT_EQ(model.lights[0].intensity, 5.0);
    EXPECT_EQ(model.lights[0].color, (std::vector<double>{1, 0.5, 0.25}));
    EXPECT_EQ(model.lights[1].type, "spot");
    EXPECT_EQ(model.lights[1].spot.innerConeAngle, 0.1);
    EXPECT_EQ(model.lights[1].spot.outerConeAngle, 0.5);
    EXPECT_EQ(model.lights[2].type, "directional");
    EXPECT_EQ(model.lights[2].intensity, 1000.0);

    EXPECT_EQ(nodeLight(node(model, "point")), 0);
    EXPECT_EQ(node(model, "point").translation, (std::vector<double>{0, 3, 0}));
    EXPECT_EQ(nodeLight(node(model, "spot")), 1);
    EXPECT_EQ(nodeLight(node(model, "sun")), 2);
    // Spot and directional lights shine along local -Z.
    expectNear(quat(node(model, "spot").rotation).rotate({0, 0, -1}), {0, -1, 0});
    expectNear(quat(node(model, "sun").rotation).rotate({0, 0, -1}), normalize(Vec3{1, -1, 0}));
}

TEST(GltfBuilder, CameraNodeLooksAtTarget) {
    GltfBuilder b;
    b.addCameraNode({.name = "cam", .yfov = 0.5f, .aspectRatio = 1.5f, .znear = 0.1f, .zfar = 50},
                    {1, 2, 3}, {4, 0, -1});
    const tinygltf::Model model = parse(b);
    const auto& camera = model.cameras.at(0);
    EXPECT_EQ(camera.name, "cam");
    EXPECT_EQ(camera.type, "perspective");
    EXPECT_EQ(camera.perspective.yfov, 0.5);
    EXPECT_EQ(camera.perspective.aspectRatio, 1.5);
    EXPECT_EQ(camera.perspective.znear, 0.1);
    EXPECT_EQ(camera.perspective.zfar, 50.0);
    const auto& n = node(model, "cam");
    EXPECT_EQ(n.camera, 0);
    const Quat q = quat(n.rotation);
    expectNear(q.rotate({0, 0, -1}), normalize(Vec3{3, -2, -4}));
    EXPECT_GT(q.rotate({0, 1, 0}).y, 0);
    EXPECT_NEAR(dot(q.rotate({1, 0, 0}), {0, 1, 0}), 0, kEps); // no roll
}

TEST(GltfBuilder, BadInputThrows) {
    GltfBuilder b;
    MeshData broken = mesh::quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    broken.indices.back() = 4;
    EXPECT_THROW(b.addMesh("broken", broken, -1), std::invalid_argument);
    EXPECT_THROW(b.addMesh("quad", mesh::quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), 0),
                 std::invalid_argument);
    EXPECT_THROW(b.addNode({.name = "orphan", .parent = 0}), std::invalid_argument);
    EXPECT_THROW(b.addNode({.name = "nolight", .light = 0}), std::invalid_argument);
    EXPECT_THROW(b.addMaterial({.name = "nan", .metallic = NAN}), std::invalid_argument);
    EXPECT_THROW(Quat::lookRotation({0, 1, 0}, {0, 2, 0}), std::invalid_argument);
    EXPECT_THROW(Quat::lookRotation({0, 0, -1}, {0, 0, 0}), std::invalid_argument);
    EXPECT_THROW(Quat::lookRotation({0, 0, 0}, {0, 1, 0}), std::invalid_argument);
    MeshData noNormals;
    noNormals.positions = {{0, 0, 0}};
    EXPECT_THROW(MeshData(mesh::unitCube()).append(noNormals), std::invalid_argument);
}

// ---- quaternions and mesh generators ---------------------------------------------------------

TEST(Quat, AxisAngleAndLookRotation) {
    const Quat q = Quat::axisAngle({0, 2, 0}, kPi / 2);
    expectNear(q.rotate({1, 0, 0}), {0, 0, -1});
    const Quat identity = Quat::lookRotation({0, 0, -1}, {0, 1, 0});
    EXPECT_EQ(identity.x, 0);
    EXPECT_EQ(identity.y, 0);
    EXPECT_EQ(identity.z, 0);
    EXPECT_EQ(identity.w, 1);
    const Quat down = Quat::lookRotation({0, -1, 0}, {0, 0, -1});
    expectNear(down.rotate({0, 0, -1}), {0, -1, 0});
    expectNear(down.rotate({0, 1, 0}), {0, 0, -1});
    // Every branch of the matrix-to-quaternion conversion: -Z maps to forward, +Y stays in the
    // plane of forward and up, on up's side.
    const Vec3 forwards[] = {{0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, {0.3f, -0.9f, 0.2f}, {-2, 1, 3}};
    for (const Vec3 forward : forwards) {
        const Vec3 up{0.1f, 1, 0.2f};
        const Quat q = Quat::lookRotation(forward, up);
        EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0f, kEps);
        expectNear(q.rotate({0, 0, -1}), normalize(forward));
        EXPECT_NEAR(dot(q.rotate({0, 1, 0}), cross(forward, up)), 0, kEps);
        EXPECT_GT(dot(q.rotate({0, 1, 0}), up), 0);
    }
}

TEST(MeshGenerators, QuadAndGrid) {
    const MeshData q = mesh::quad({1, 0, 0}, {0, 0, 2}, {3, 0, 0});
    EXPECT_EQ(q.positions.size(), 4u);
    EXPECT_EQ(q.triangleCount(), 2u);
    for (const Vec3& n : q.normals) {
        expectNear(n, {0, 1, 0}, 0);
    }
    expectWindingMatchesNormals(q);
    EXPECT_NEAR(surfaceArea(q), 6.0, 1e-6);

    const MeshData g = mesh::grid({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 10);
    EXPECT_EQ(g.positions.size(), 121u);
    EXPECT_EQ(g.triangleCount(), 200u);
    expectWindingMatchesNormals(g);
    EXPECT_NEAR(surfaceArea(g), 1.0, 1e-5);
}

TEST(MeshGenerators, BoxesFaceOutwardOrInward) {
    const MeshData cube = mesh::unitCube();
    EXPECT_EQ(cube.positions.size(), 24u);
    EXPECT_EQ(cube.triangleCount(), 12u);
    EXPECT_NEAR(surfaceArea(cube), 6.0, 1e-6);
    expectWindingMatchesNormals(cube);
    for (size_t i = 0; i < cube.positions.size(); ++i) {
        EXPECT_NEAR(dot(cube.normals[i], cube.positions[i]), 0.5f, kEps); // outward
    }
    const MeshData inward = mesh::box({-1, -1, -1}, {1, 1, 1}, mesh::Facing::Inward, 3);
    EXPECT_EQ(inward.triangleCount(), 6u * 2 * 9);
    expectWindingMatchesNormals(inward);
    for (size_t i = 0; i < inward.positions.size(); ++i) {
        EXPECT_LT(dot(inward.normals[i], inward.positions[i]), 0);
    }
}

TEST(MeshGenerators, SpheresAreClosedAndOutward) {
    const MeshData uv = mesh::uvSphere(2.0f, 16, 8);
    EXPECT_EQ(uv.positions.size(), 17u * 9);
    EXPECT_EQ(uv.triangleCount(), 2u * 16 * 7);
    expectWindingMatchesNormals(uv);
    for (int subdivisions = 0; subdivisions <= 3; ++subdivisions) {
        const MeshData ico = mesh::icosphere(2.0f, subdivisions);
        EXPECT_EQ(ico.triangleCount(), 20u << (2 * subdivisions));
        EXPECT_EQ(ico.positions.size(), 10u * (1u << (2 * subdivisions)) + 2); // Euler: V = F/2 + 2
        expectWindingMatchesNormals(ico);
        for (size_t i = 0; i < ico.positions.size(); ++i) {
            EXPECT_NEAR(length(ico.positions[i]), 2.0f, 1e-5f);
            expectNear(ico.normals[i], ico.positions[i] / 2.0f, 1e-5f);
        }
    }
    EXPECT_NEAR(surfaceArea(mesh::icosphere(1, 5)), 4 * kPi, 0.01);
}

// ---- the Cornell box -------------------------------------------------------------------------

TEST(CornellBox, AreaModeNamesAndCounts) {
    const tinygltf::Model model = parse(makeCornellBox(CornellLight::Area));
    EXPECT_EQ(model.scenes.at(0).name, "cornell_area");
    EXPECT_EQ(names(model.nodes),
              (std::vector<std::string>{"floor", "ceiling", "back_wall", "left_wall_red",
                                        "right_wall_green", "area_light", "mirror_box",
                                        "glass_sphere", "camera"}));
    EXPECT_EQ(names(model.materials),
              (std::vector<std::string>{"white", "red", "green", "mirror", "glass", "area_light"}));
    EXPECT_TRUE(model.lights.empty());
    EXPECT_EQ(model.cameras.size(), 1u);
    EXPECT_EQ(triangleCount(model), 16166u);
    EXPECT_EQ(meshOf(model, node(model, "ceiling")).triangleCount(), 16u);
    EXPECT_EQ(meshOf(model, node(model, "glass_sphere")).triangleCount(), 2u * 128 * 63);
}

TEST(CornellBox, PointModeNamesAndCounts) {
    const tinygltf::Model model = parse(makeCornellBox(CornellLight::Point));
    EXPECT_EQ(model.scenes.at(0).name, "cornell_point");
    EXPECT_EQ(names(model.nodes),
              (std::vector<std::string>{"floor", "ceiling", "back_wall", "left_wall_red",
                                        "right_wall_green", "mirror_box", "glass_sphere", "camera",
                                        "point_light"}));
    EXPECT_EQ(names(model.materials),
              (std::vector<std::string>{"white", "red", "green", "mirror", "glass"}));
    EXPECT_EQ(names(model.lights), (std::vector<std::string>{"point_light"}));
    EXPECT_EQ(triangleCount(model), 16166u);
    EXPECT_EQ(meshOf(model, node(model, "ceiling")).triangleCount(), 18u);
}

TEST(CornellBox, SphereResolutionIsAParameter) {
    const tinygltf::Model model = parse(makeCornellBox(CornellLight::Area, 16, 8));
    EXPECT_EQ(meshOf(model, node(model, "glass_sphere")).triangleCount(), 2u * 16 * 7);
    EXPECT_EQ(triangleCount(model), 26u + 12 + 2 * 16 * 7);
}

TEST(CornellBox, AreaLightFlux) {
    const tinygltf::Model model = parse(makeCornellBox(CornellLight::Area));
    const MeshData light = meshOf(model, node(model, "area_light"));
    const double area = surfaceArea(light);
    EXPECT_NEAR(area, 0.25, 1e-7);
    for (const Vec3& p : light.positions) {
        EXPECT_EQ(p.y, 2.0f);
        EXPECT_LE(std::abs(p.x), 0.25f);
        EXPECT_LE(std::abs(p.z), 0.25f);
    }
    for (const Vec3& n : light.normals) {
        expectNear(n, {0, -1, 0}, 0);
    }
    const tinygltf::Material& m = material(model, "area_light");
    EXPECT_EQ(m.emissiveFactor, (std::vector<double>{1, 1, 1}));
    const double strength =
        extensionNumber(m, "KHR_materials_emissive_strength", "emissiveStrength");
    EXPECT_EQ(strength, 17.0);
    EXPECT_EQ(m.pbrMetallicRoughness.baseColorFactor, (std::vector<double>{0, 0, 0, 1}));
    EXPECT_NEAR(kPi * strength * area, 13.35, 0.01);
    EXPECT_NEAR(kCornellFlux, 13.35f, 0.01f);
}

TEST(CornellBox, PointLightHasTheAreaLightsFlux) {
    const tinygltf::Model model = parse(makeCornellBox(CornellLight::Point));
    const auto& light = model.lights.at(0);
    EXPECT_EQ(light.type, "point");
    EXPECT_EQ(light.intensity, 1.0625);
    EXPECT_EQ(light.color, (std::vector<double>{1, 1, 1}));
    const auto& n = node(model, "point_light");
    EXPECT_EQ(nodeLight(n), 0);
    EXPECT_EQ(n.translation, (std::vector<double>{0, 1.9, 0}));
    EXPECT_NEAR(4 * kPi * light.intensity, 13.35, 0.01);
    EXPECT_EQ(std::count(model.extensionsUsed.begin(), model.extensionsUsed.end(),
                         "KHR_materials_emissive_strength"),
              0);
}

TEST(CornellBox, MirrorBoxTransform) {
    const tinygltf::Model model = parse(makeCornellBox(CornellLight::Area));
    const auto& n = node(model, "mirror_box");
    EXPECT_EQ(n.translation, (std::vector<double>{-0.4, 0.6, -0.35}));
    EXPECT_EQ(n.scale, (std::vector<double>{0.6, 1.2, 0.6}));
    ASSERT_EQ(n.rotation.size(), 4u);
    const double half = -10.0 * kPi / 180.0;
    EXPECT_EQ(n.rotation[0], 0.0);
    EXPECT_NEAR(n.rotation[1], std::sin(half), 1e-7);
    EXPECT_EQ(n.rotation[2], 0.0);
    EXPECT_NEAR(n.rotation[3], std::cos(half), 1e-7);
    const MeshData cube = meshOf(model, n);
    EXPECT_EQ(cube.triangleCount(), 12u);
    EXPECT_NEAR(surfaceArea(cube), 6.0, 1e-6);
    const auto& m = material(model, "mirror");
    EXPECT_EQ(m.pbrMetallicRoughness.metallicFactor, 1.0);
    EXPECT_EQ(m.pbrMetallicRoughness.roughnessFactor, 0.0);
    EXPECT_EQ(primitive(model, n).material, 3);
}

TEST(CornellBox, GlassSphereAndCamera) {
    const tinygltf::Model model = parse(makeCornellBox(CornellLight::Area));
    const auto& sphere = node(model, "glass_sphere");
    EXPECT_EQ(sphere.translation, (std::vector<double>{0.4, 0.5, 0.3}));
    for (const Vec3& p : meshOf(model, sphere).positions) {
        EXPECT_NEAR(length(p), 0.3f, 1e-6f);
    }
    const auto& glass = material(model, "glass");
    EXPECT_EQ(glass.pbrMetallicRoughness.metallicFactor, 0.0);
    EXPECT_EQ(glass.pbrMetallicRoughness.roughnessFactor, 0.0);
    EXPECT_EQ(extensionNumber(glass, "KHR_materials_transmission", "transmissionFactor"), 1.0);
    EXPECT_EQ(extensionNumber(glass, "KHR_materials_ior", "ior"), 1.5);
    EXPECT_EQ(extensionNumber(glass, "KHR_materials_volume", "thicknessFactor"), 0.6);

    const auto& camera = node(model, "camera");
    EXPECT_EQ(camera.translation, (std::vector<double>{0, 1, 3.8}));
    EXPECT_TRUE(camera.rotation.empty());
    const auto& perspective = model.cameras.at(camera.camera).perspective;
    EXPECT_NEAR(perspective.yfov, 40.0 * kPi / 180.0, 1e-7);
    EXPECT_EQ(perspective.aspectRatio, 1.0);
    EXPECT_EQ(perspective.znear, 0.01);
    EXPECT_EQ(perspective.zfar, 100.0);
}

TEST(CornellBox, WallsAreLambertianAndFaceInward) {
    const tinygltf::Model model = parse(makeCornellBox(CornellLight::Area));
    const std::map<std::string, Vec3> inward = {{"floor", {0, 1, 0}},
                                                {"ceiling", {0, -1, 0}},
                                                {"back_wall", {0, 0, 1}},
                                                {"left_wall_red", {1, 0, 0}},
                                                {"right_wall_green", {-1, 0, 0}}};
    for (const auto& [name, normal] : inward) {
        const MeshData wall = meshOf(model, node(model, name));
        expectWindingMatchesNormals(wall);
        for (const Vec3& n : wall.normals) {
            expectNear(n, normal, 0);
        }
    }
    EXPECT_NEAR(surfaceArea(meshOf(model, node(model, "ceiling"))), 4.0 - 0.25, 1e-6);
    const std::map<std::string, std::vector<double>> albedo = {{"white", {0.725, 0.71, 0.68, 1}},
                                                               {"red", {0.63, 0.065, 0.05, 1}},
                                                               {"green", {0.14, 0.45, 0.091, 1}}};
    for (const auto& [name, colour] : albedo) {
        const auto& m = material(model, name);
        EXPECT_EQ(m.pbrMetallicRoughness.baseColorFactor, colour) << name;
        EXPECT_EQ(m.pbrMetallicRoughness.metallicFactor, 0.0);
        EXPECT_EQ(m.pbrMetallicRoughness.roughnessFactor, 1.0);
        EXPECT_EQ(extensionNumber(m, "KHR_materials_specular", "specularFactor"), 0.0);
        EXPECT_FALSE(m.doubleSided);
    }
}

// ---- generated test scenes -------------------------------------------------------------------

TEST(TestScenes, PointLightOverFloor) {
    const tinygltf::Model model = parse(test::pointLightOverFloor(100, 2, 50, {0.5f, 0.5f, 0.5f}));
    EXPECT_EQ(names(model.nodes), (std::vector<std::string>{"floor", "point_light", "camera"}));
    EXPECT_EQ(model.lights.at(0).intensity, 100.0);
    EXPECT_EQ(node(model, "point_light").translation, (std::vector<double>{0, 2, 0}));
    const MeshData floor = meshOf(model, node(model, "floor"));
    EXPECT_NEAR(surfaceArea(floor), 100.0 * 100.0, 1e-2);
    expectNear(floor.normals.at(0), {0, 1, 0}, 0);
    const auto& camera = node(model, "camera");
    EXPECT_EQ(camera.translation, (std::vector<double>{0, 4, 0}));
    expectNear(quat(camera.rotation).rotate({0, 0, -1}), {0, -1, 0});
}

TEST(TestScenes, FurnaceBox) {
    const tinygltf::Model model = parse(test::furnaceBox(0.5f, 2.0f));
    const MeshData walls = meshOf(model, node(model, "furnace"));
    EXPECT_NEAR(surfaceArea(walls), 24.0, 1e-5);
    expectWindingMatchesNormals(walls);
    for (size_t i = 0; i < walls.positions.size(); ++i) {
        EXPECT_LT(dot(walls.normals[i], walls.positions[i]), 0); // inward
    }
    const auto& m = material(model, "furnace");
    EXPECT_EQ(m.emissiveFactor, (std::vector<double>{1, 1, 1}));
    EXPECT_EQ(extensionNumber(m, "KHR_materials_emissive_strength", "emissiveStrength"), 2.0);
    EXPECT_EQ(m.pbrMetallicRoughness.baseColorFactor, (std::vector<double>{0.5, 0.5, 0.5, 1}));
    const auto& camera = node(model, "camera");
    EXPECT_TRUE(camera.translation.empty());
    EXPECT_TRUE(camera.rotation.empty());
}

TEST(TestScenes, GlassSphereOverFloor) {
    using G = test::GlassSphereOverFloor;
    const tinygltf::Model model = parse(test::glassSphereOverFloor());
    const auto& sphere = node(model, "glass_sphere");
    EXPECT_EQ(vec3(sphere.translation).y, G::kCentre.y);
    const auto& glass = material(model, "glass");
    EXPECT_EQ(extensionNumber(glass, "KHR_materials_transmission", "transmissionFactor"), 1.0);
    EXPECT_EQ(extensionNumber(glass, "KHR_materials_ior", "ior"), 1.5);
    EXPECT_EQ(node(model, "point_light").translation, (std::vector<double>{0, 3, 0}));
    // The paraxial image of the light (thin-lens equation about the centre) is 0.2 m under the
    // floor, so the aberrated caustic lies on the floor.
    const double f = G::kIor * G::kRadius / (2 * (G::kIor - 1));
    const double s = G::kLight.y - G::kCentre.y;
    EXPECT_NEAR(G::kCentre.y - s * f / (s - f), -0.2, 1e-6);
}

TEST(TestScenes, LargeTriangleSceneHitsItsTarget) {
    for (const size_t target : {size_t{20000}, size_t{200000}}) {
        const tinygltf::Model model = parse(test::largeTriangleScene(target));
        const double count = static_cast<double>(triangleCount(model));
        EXPECT_NEAR(count / static_cast<double>(target), 1.0, 0.05) << target;
        EXPECT_GE(node(model, "sphere_7_7").mesh, 0);
        EXPECT_EQ(model.lights.size(), 1u);
        EXPECT_GT(extensionNumber(material(model, "ceiling_light"),
                                  "KHR_materials_emissive_strength", "emissiveStrength"),
                  0);
    }
    EXPECT_EQ(test::largeTriangleScene(5000).toGlb(), test::largeTriangleScene(5000).toGlb());
}

// ---- through the engine's loader -------------------------------------------------------------

Scene load(const GltfBuilder& builder, const std::string& name) {
    const std::vector<uint8_t> glb = builder.toGlb();
    Scene scene = loadGltfMemory(glb, name);
    EXPECT_TRUE(scene.warnings.empty()) << name << ": " << scene.warnings.front();
    const std::string json = builder.toGltfJson();
    const Scene fromJson = loadGltfMemory(
        {reinterpret_cast<const uint8_t*>(json.data()), json.size()}, name + ".gltf");
    EXPECT_EQ(fromJson.triangleCount(), scene.triangleCount());
    EXPECT_EQ(fromJson.objects.size(), scene.objects.size());
    return scene;
}

struct Expected {
    std::vector<std::string> objects;
    std::vector<LightType> lights;
    size_t triangles;
    Bounds3 bounds;
};

void expectScene(const Scene& scene, const Expected& expected) {
    EXPECT_EQ(names(scene.objects), expected.objects);
    std::vector<LightType> lights;
    for (const Light& light : scene.lights) {
        lights.push_back(light.type);
    }
    EXPECT_EQ(lights, expected.lights);
    EXPECT_EQ(scene.triangleCount(), expected.triangles);
    expectNear(scene.bounds.lo, expected.bounds.lo, 1e-5f);
    expectNear(scene.bounds.hi, expected.bounds.hi, 1e-5f);
    EXPECT_EQ(scene.cameras.size(), 1u);
}

Bounds3 box(Vec3 lo, Vec3 hi) {
    Bounds3 b;
    b.add(lo);
    b.add(hi);
    return b;
}

Bounds3 objectBounds(const Scene& scene, const std::string& name) {
    Bounds3 bounds;
    for (const Object& object : scene.objects) {
        if (object.name == name) {
            for (const uint32_t s : object.shapes) {
                for (const Vec3& p : scene.shapes[s].positions) {
                    bounds.add(p);
                }
            }
        }
    }
    return bounds;
}

const std::vector<std::string> kCornellWalls = {"floor", "ceiling", "back_wall", "left_wall_red",
                                                "right_wall_green"};

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

TEST(LoadedScenes, CornellAreaScene) {
    const Scene scene = load(makeCornellBox(CornellLight::Area), "cornell_area.glb");
    expectScene(scene, {concat(kCornellWalls, {"area_light", "mirror_box", "glass_sphere"}),
                        {LightType::Emissive},
                        16166,
                        box({-1, 0, -1}, {1, 2, 1})});
    EXPECT_EQ(scene.lights[0].name, "area_light");
    EXPECT_EQ(scene.materials.size(), 6u);
    expectNear(scene.materials.at(5).emission, {17, 17, 17});
    const Bounds3 mirror = objectBounds(scene, "mirror_box");
    EXPECT_NEAR(mirror.lo.y, 0.0f, 1e-6f);
    EXPECT_NEAR(mirror.hi.y, 1.2f, 1e-6f);
    const Bounds3 sphere = objectBounds(scene, "glass_sphere");
    expectNear(sphere.centre(), {0.4f, 0.5f, 0.3f}, 1e-6f);
    expectNear(sphere.extent(), {0.6f, 0.6f, 0.6f}, 1e-5f);
    const Camera& camera = scene.cameras[0];
    expectNear(camera.position, {0, 1, 3.8f});
    expectNear(camera.forward, {0, 0, -1});
    expectNear(camera.up, {0, 1, 0});
    EXPECT_NEAR(camera.yfov, 40.0f * kPi / 180.0f, 1e-6f);
    EXPECT_EQ(camera.aspectRatio, 1.0f);
}

TEST(LoadedScenes, CornellPointScene) {
    const Scene scene = load(makeCornellBox(CornellLight::Point), "cornell_point.glb");
    expectScene(scene, {concat(kCornellWalls, {"mirror_box", "glass_sphere"}),
                        {LightType::Point},
                        16166,
                        box({-1, 0, -1}, {1, 2, 1})});
    EXPECT_EQ(scene.lights[0].name, "point_light");
    expectNear(scene.lights[0].position, {0, 1.9f, 0});
    expectNear(scene.lights[0].intensity, {1.0625f, 1.0625f, 1.0625f});
}

TEST(LoadedScenes, SampleBuilderTransformsAndLights) {
    const Scene scene = load(sampleBuilder(), "sample.glb");
    const Bounds3 child = objectBounds(scene, "child");
    expectNear(child.centre(), {1, 2, 3}, 1e-6f); // parent translation
    expectNear(child.extent(), {2, 2, 2}, 1e-6f); // radius 0.5 scaled by 2
    ASSERT_EQ(scene.lights.size(), 5u);           // point, spot, sun, then the two emissive objects
    EXPECT_EQ(scene.lights[1].type, LightType::Spot);
    expectNear(scene.lights[1].direction, {0, -1, 0});
    EXPECT_NEAR(scene.lights[1].outerConeAngle, 0.5f, 1e-7f);
    EXPECT_EQ(scene.lights[2].type, LightType::Directional);
    expectNear(scene.lights[2].direction, normalize(Vec3{1, -1, 0}));
    expectNear(scene.cameras.at(0).forward, {0, 0, -1});
}

TEST(LoadedScenes, GeneratedTestScenes) {
    expectScene(load(test::pointLightOverFloor(100, 2, 50, {0.5f, 0.5f, 0.5f}), "floor.glb"),
                {{"floor"}, {LightType::Point}, 2, box({-50, 0, -50}, {50, 0, 50})});
    expectScene(load(test::furnaceBox(0.5f, 2.0f), "furnace.glb"),
                {{"furnace"}, {LightType::Emissive}, 48, box({-1, -1, -1}, {1, 1, 1})});
    expectScene(load(test::glassSphereOverFloor(), "glass.glb"), {{"floor", "glass_sphere"},
                                                                  {LightType::Point},
                                                                  2 + 2 * 128 * 63,
                                                                  box({-5, 0, -5}, {5, 1.5f, 5})});

    const GltfBuilder large = test::largeTriangleScene(20000);
    const Scene scene = load(large, "large.glb");
    EXPECT_EQ(scene.objects.size(), 2u + 64 + 1);
    EXPECT_EQ(scene.triangleCount(), triangleCount(parse(large)));
    EXPECT_EQ(scene.lights.size(), 2u); // the point light and the emissive ceiling quad
    expectNear(scene.bounds.lo, {-10, -0.5f, -10});
    expectNear(scene.bounds.hi, {10, 5, 10});
}

} // namespace
} // namespace ls
