// The Khronos conformance models of $LIGHTSCOPE_SHARED_SCENES (e.g. /work/shared/scenes; skipped
// when unset) load with their features applied: normal-map tangents, alpha modes cutting through
// real ray queries, texture transforms, the second texture coordinate set, flat normals, and
// normals that stay outward under negative scales.
#include "accel/accel.h"
#include "scene/gltf_loader.h"
#include "scene/tangents.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace ls {
namespace {

// The model `name` (glTF-Binary or glTF folder) of the shared scenes; skips the test without them.
class ConformanceModels : public ::testing::Test {
protected:
    Scene load(const std::string& name) {
        const char* root = std::getenv("LIGHTSCOPE_SHARED_SCENES");
        if (root == nullptr || !std::filesystem::is_directory(root)) {
            skipped_ = true;
            return {};
        }
        const std::filesystem::path folder = std::filesystem::path(root) / name;
        const std::filesystem::path glb = folder / "glTF-Binary" / (name + ".glb");
        return loadGltfFile(std::filesystem::exists(glb)
                                ? glb.string()
                                : (folder / "glTF" / (name + ".gltf")).string());
    }
    bool skipped_ = false;
};

#define LOAD_OR_SKIP(scene, name)                                                                  \
    const Scene scene = load(name);                                                                \
    if (skipped_) {                                                                                \
        GTEST_SKIP() << "LIGHTSCOPE_SHARED_SCENES is not set to a directory";                      \
    }

const Material& materialNamed(const Scene& scene, const std::string& name) {
    for (const Material& m : scene.materials) {
        if (m.name == name) {
            return m;
        }
    }
    ADD_FAILURE() << "no material " << name;
    return scene.materials.at(0);
}

std::vector<const Shape*> shapesOf(const Scene& scene, const std::string& material) {
    std::vector<const Shape*> out;
    for (const Shape& shape : scene.shapes) {
        if (scene.materials[shape.material].name == material) {
            out.push_back(&shape);
        }
    }
    EXPECT_FALSE(out.empty()) << "no shape of material " << material;
    return out;
}

Vec3 faceNormal(const Shape& shape, size_t triangle) {
    const uint32_t* v = &shape.indices[3 * triangle];
    return normalize(cross(shape.positions[v[1]] - shape.positions[v[0]],
                           shape.positions[v[2]] - shape.positions[v[0]]));
}

// The fraction of points of `material`'s shapes (136 per triangle) that a ray along the face
// normal does not hit: the part its alpha mode cuts away.
double cutAway(const Scene& scene, const Accel& accel, const std::string& material) {
    constexpr int kSteps = 16;
    size_t missed = 0, total = 0;
    for (const Shape* shape : shapesOf(scene, material)) {
        for (size_t t = 0; t < shape->triangleCount(); ++t) {
            const uint32_t* v = &shape->indices[3 * t];
            const Vec3 p0 = shape->positions[v[0]];
            const Vec3 e1 = shape->positions[v[1]] - p0, e2 = shape->positions[v[2]] - p0;
            const Vec3 n = faceNormal(*shape, t);
            for (int i = 0; i < kSteps; ++i) {
                for (int j = 0; i + j < kSteps; ++j) {
                    const Vec3 p = p0 + e1 * ((i + 0.33f) / kSteps) + e2 * ((j + 0.33f) / kSteps);
                    const Ray ray{p + n * 1e-3f, -n, 0, 2e-3f};
                    Hit hit;
                    missed += !accel.intersect(ray, hit) || &scene.shapes[hit.shape] != shape;
                    ++total;
                }
            }
        }
    }
    return double(missed) / double(total);
}

TEST_F(ConformanceModels, NormalTangentTestGetsComputedTangents) {
    LOAD_OR_SKIP(scene, "NormalTangentTest");
    ASSERT_TRUE(scene.materials.at(0).normalTexture.present());
    for (const Shape& shape : scene.shapes) {
        ASSERT_EQ(shape.tangents.size(), shape.positions.size());
        for (size_t i = 0; i < shape.tangents.size(); ++i) {
            EXPECT_NEAR(length(shape.tangents[i].direction), 1.0f, 1e-4f);
            EXPECT_NEAR(dot(shape.tangents[i].direction, shape.normals[i]), 0.0f, 1e-4f);
        }
    }
}

TEST_F(ConformanceModels, AlphaBlendModeTestMasksByItsCutoffs) {
    LOAD_OR_SKIP(scene, "AlphaBlendModeTest");
    EXPECT_EQ(materialNamed(scene, "MatOpaque").alphaMode, AlphaMode::Opaque);
    EXPECT_EQ(materialNamed(scene, "MatBlend").alphaMode, AlphaMode::Blend);
    EXPECT_FLOAT_EQ(materialNamed(scene, "MatCutoff25").alphaCutoff, 0.25f);
    EXPECT_FLOAT_EQ(materialNamed(scene, "MatCutoffDefault").alphaCutoff, 0.5f);
    EXPECT_FLOAT_EQ(materialNamed(scene, "MatCutoff75").alphaCutoff, 0.75f);
    // The same alpha gradient cut at 0.25, 0.5 and 0.75 loses more and more of its plate.
    const Accel accel(scene);
    const double cut25 = cutAway(scene, accel, "MatCutoff25");
    const double cut50 = cutAway(scene, accel, "MatCutoffDefault");
    const double cut75 = cutAway(scene, accel, "MatCutoff75");
    EXPECT_EQ(cutAway(scene, accel, "MatOpaque"), 0.0);
    EXPECT_GT(cut25, 0.0);
    EXPECT_LT(cut25, cut50);
    EXPECT_LT(cut50, cut75);
    EXPECT_LT(cut75, 1.0);
}

// The bed's normal map comes with the exporter's (MikkTSpace) tangents: the tangents computed
// here from its texture coordinates point the same way with the same handedness.
TEST_F(ConformanceModels, ComputedTangentsAgreeWithTheExportersOnTheAlphaTestBed) {
    LOAD_OR_SKIP(scene, "AlphaBlendModeTest");
    size_t agree = 0, sameSign = 0, total = 0;
    for (const Shape* shape : shapesOf(scene, "MatBed")) {
        ASSERT_EQ(shape->tangents.size(), shape->positions.size());
        const std::vector<Tangent> computed =
            computeTangents(shape->positions, shape->normals, shape->uvs, shape->indices);
        for (size_t i = 0; i < computed.size(); ++i) {
            agree += dot(computed[i].direction, shape->tangents[i].direction) > 0.9f;
            sameSign += computed[i].sign == shape->tangents[i].sign;
            ++total;
        }
    }
    EXPECT_GT(double(agree) / double(total), 0.95);
    EXPECT_GT(double(sameSign) / double(total), 0.99);
}

TEST_F(ConformanceModels, TextureTransformTestAppliesEachTransform) {
    LOAD_OR_SKIP(scene, "TextureTransformTest");
    for (const std::string& warning : scene.warnings) {
        EXPECT_EQ(warning.find("KHR_texture_transform"), std::string::npos) << warning;
    }
    const auto transform = [&](const std::string& name) {
        return materialNamed(scene, name).baseColorTexture.transform;
    };
    EXPECT_FLOAT_EQ(transform("Offset U")[2], 0.5f);
    EXPECT_FLOAT_EQ(transform("Offset V")[5], 0.5f);
    const float c = std::cos(0.39269908f), s = std::sin(0.39269908f);
    EXPECT_NEAR(transform("Rotation")[0], c, 1e-6f);
    EXPECT_NEAR(transform("Rotation")[1], s, 1e-6f);
    EXPECT_NEAR(transform("Rotation")[3], -s, 1e-6f);
    EXPECT_FLOAT_EQ(transform("Scale")[0], 1.5f);
    EXPECT_FLOAT_EQ(transform("Scale")[4], 1.5f);
    EXPECT_FLOAT_EQ(transform("All")[2], -0.2f);
    EXPECT_EQ(transform("Correct"), (std::array<float, 6>{1, 0, 0, 0, 1, 0}));
}

TEST_F(ConformanceModels, MultiUvTestReadsTheSecondSet) {
    LOAD_OR_SKIP(scene, "MultiUVTest");
    const Material& m = scene.materials.at(0);
    EXPECT_EQ(m.baseColorTexture.texCoord, 0);
    EXPECT_EQ(m.emissiveTexture.texCoord, 1);
    ASSERT_TRUE(m.emissiveTexture.present());
    for (const Shape& shape : scene.shapes) {
        EXPECT_EQ(shape.uvs1.size(), shape.positions.size());
        EXPECT_EQ(shape.tangents.size(), shape.positions.size()); // the file's TANGENT
    }
}

TEST_F(ConformanceModels, TextureCoordinateTestTexturesEveryCorner) {
    LOAD_OR_SKIP(scene, "TextureCoordinateTest");
    for (const char* name : {"TopLeftMat", "TopRightMat", "BottomLeftMat", "BottomRightMat"}) {
        EXPECT_TRUE(materialNamed(scene, name).baseColorTexture.present()) << name;
        for (const Shape* shape : shapesOf(scene, name)) {
            EXPECT_EQ(shape->uvs.size(), shape->positions.size());
        }
    }
}

// Every vertex normal lies on the front side of its triangle, so mirrored nodes (whose winding
// the loader flips) keep their authored outward normals.
void expectNormalsOnTheFront(const Scene& scene) {
    size_t front = 0, total = 0;
    for (const Shape& shape : scene.shapes) {
        for (size_t t = 0; t < shape.triangleCount(); ++t) {
            const Vec3 n = faceNormal(shape, t);
            for (int k = 0; k < 3; ++k) {
                front += dot(shape.normals[shape.indices[3 * t + size_t(k)]], n) > 0;
                ++total;
            }
        }
    }
    EXPECT_GT(total, 0u);
    EXPECT_EQ(front, total);
}

TEST_F(ConformanceModels, NegativeScaleTestKeepsNormalsOutward) {
    LOAD_OR_SKIP(scene, "NegativeScaleTest");
    expectNormalsOnTheFront(scene);
}

TEST_F(ConformanceModels, OrientationTestKeepsNormalsOutward) {
    LOAD_OR_SKIP(scene, "OrientationTest");
    EXPECT_EQ(scene.objects.size(), 13u);
    expectNormalsOnTheFront(scene);
}

TEST_F(ConformanceModels, MaterialExtensionModelsLoadWithTheirTangentsAndMaps) {
    LOAD_OR_SKIP(specular, "SpecularTest");
    EXPECT_EQ(specular.materials.size(), 24u);
    const Scene anisotropy = load("AnisotropyStrengthTest");
    for (const Shape& shape : anisotropy.shapes) {
        // The file's TANGENT, which every mesh but the label has.
        const bool label = anisotropy.materials[shape.material].name == "Label Mat";
        EXPECT_EQ(shape.tangents.size(), label ? 0 : shape.positions.size());
    }
    const Scene clearcoat = load("ClearCoatTest");
    EXPECT_EQ(materialNamed(clearcoat, "Partial_Coating").alphaMode, AlphaMode::Blend);
    for (const char* name : {"BaseNorm_Base", "BaseNorm_Coated"}) {
        EXPECT_TRUE(materialNamed(clearcoat, name).normalTexture.present()) << name;
        for (const Shape* shape : shapesOf(clearcoat, name)) {
            EXPECT_EQ(shape->tangents.size(), shape->positions.size()) << name;
        }
    }
}

// Cameras.gltf has no NORMAL: its mesh is shaded flat.
TEST_F(ConformanceModels, CamerasModelIsFlatShaded) {
    LOAD_OR_SKIP(scene, "Cameras");
    EXPECT_GE(scene.cameras.size(), 1u);
    for (const Shape& shape : scene.shapes) {
        for (size_t t = 0; t < shape.triangleCount(); ++t) {
            for (int k = 0; k < 3; ++k) {
                const Vec3 n = shape.normals[shape.indices[3 * t + size_t(k)]];
                EXPECT_GT(dot(n, faceNormal(shape, t)), 0.99999f);
            }
        }
    }
}

// EXT_mesh_gpu_instancing: one node, 125 instances of one cube, each its own object and place.
TEST_F(ConformanceModels, SimpleInstancingPlacesEveryInstance) {
    LOAD_OR_SKIP(scene, "SimpleInstancing");
    ASSERT_EQ(scene.objects.size(), 125u);
    EXPECT_TRUE(scene.warnings.empty());
    std::vector<Vec3> centres;
    for (const Object& object : scene.objects) {
        ASSERT_EQ(object.shapes.size(), 1u);
        Bounds3 box;
        for (const Vec3& p : scene.shapes[object.shapes[0]].positions) {
            box.add(p);
        }
        centres.push_back(box.centre());
    }
    for (size_t a = 0; a < centres.size(); ++a) {
        for (size_t b = a + 1; b < centres.size(); ++b) {
            EXPECT_GT(length(centres[a] - centres[b]), 1e-3f) << a << " and " << b;
        }
    }
}

} // namespace
} // namespace ls
