// The material extensions the BSDF uses are read from the file: KHR_materials_specular (factor,
// colour, textures), KHR_materials_clearcoat (factor, roughness), KHR_materials_anisotropy
// (strength, rotation) and KHR_materials_volume (thickness, attenuation as a Beer-Lambert
// coefficient), with glTF's defaults when absent.
#include "scene/gltf_builder.h"
#include "scene/gltf_loader.h"

#include <cmath>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace ls {
namespace {

using nlohmann::json;

// A one-triangle scene with materials "plain" (no extension) and "extended", whose extensions
// are `extensions`.
Scene loadWithExtensions(const json& extensions) {
    GltfBuilder b("extensions");
    MeshData triangle;
    triangle.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    triangle.indices = {0, 1, 2};
    MaterialDesc plain;
    plain.name = "plain";
    b.addMeshNode("plain", triangle, b.addMaterial(plain));
    MaterialDesc extended = plain;
    extended.name = "extended";
    b.addMeshNode("extended", triangle, b.addMaterial(extended));
    json doc = json::parse(b.toGltfJson());
    doc["materials"][1]["extensions"] = extensions;
    for (const auto& [name, value] : extensions.items()) {
        doc["extensionsUsed"].push_back(name);
    }
    const std::string text = doc.dump();
    return loadGltfMemory({reinterpret_cast<const uint8_t*>(text.data()), text.size()}, "test");
}

TEST(MaterialExtensions, AbsentExtensionsKeepGltfDefaults) {
    const Material& m = loadWithExtensions(json::object()).materials[0];
    EXPECT_EQ(m.specular, 1.0f);
    EXPECT_EQ(m.specularColor.y, 1.0f);
    EXPECT_FALSE(m.specularTexture.present());
    EXPECT_EQ(m.clearcoat, 0.0f);
    EXPECT_TRUE(m.thinWalled);
    EXPECT_EQ(maxComponent(m.attenuation), 0.0f);
}

TEST(MaterialExtensions, SpecularClearcoatAndVolumeAreRead) {
    const Scene scene = loadWithExtensions(
        {{"KHR_materials_specular",
          {{"specularFactor", 0.5}, {"specularColorFactor", {2.0, 1.0, 0.5}}}},
         {"KHR_materials_clearcoat", {{"clearcoatFactor", 0.8}, {"clearcoatRoughnessFactor", 0.3}}},
         {"KHR_materials_transmission", {{"transmissionFactor", 1.0}}},
         {"KHR_materials_volume",
          {{"thicknessFactor", 0.1},
           {"attenuationColor", {0.5, 0.25, 1.0}},
           {"attenuationDistance", 2.0}}}});
    EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
    const Material& m = scene.materials[1];
    EXPECT_FLOAT_EQ(m.specular, 0.5f);
    EXPECT_FLOAT_EQ(m.specularColor.x, 2.0f) << "specularColorFactor may exceed 1";
    EXPECT_FLOAT_EQ(m.specularColor.z, 0.5f);
    EXPECT_FLOAT_EQ(m.clearcoat, 0.8f);
    EXPECT_FLOAT_EQ(m.clearcoatRoughness, 0.3f);
    EXPECT_FALSE(m.thinWalled);
    // attenuationColor is what is left after attenuationDistance: sigma = -ln(c) / d.
    EXPECT_NEAR(m.attenuation.x, std::log(2.0) / 2, 1e-6);
    EXPECT_NEAR(m.attenuation.y, std::log(4.0) / 2, 1e-6);
    EXPECT_EQ(m.attenuation.z, 0.0f);
}

TEST(MaterialExtensions, AnisotropyIsRead) {
    const Scene scene = loadWithExtensions(
        {{"KHR_materials_anisotropy", {{"anisotropyStrength", 0.6}, {"anisotropyRotation", 1.5}}}});
    EXPECT_FLOAT_EQ(scene.materials[1].anisotropyStrength, 0.6f);
    EXPECT_FLOAT_EQ(scene.materials[1].anisotropyRotation, 1.5f);
    EXPECT_EQ(scene.materials[0].anisotropyStrength, 0.0f);
}

TEST(MaterialExtensions, BadValuesAreClampedOrRefusedClearly) {
    const Scene clamped =
        loadWithExtensions({{"KHR_materials_clearcoat", {{"clearcoatFactor", 1.5}}}});
    EXPECT_EQ(clamped.materials[1].clearcoat, 1.0f);
    EXPECT_FALSE(clamped.warnings.empty());
    EXPECT_THROW(loadWithExtensions({{"KHR_materials_volume",
                                      {{"thicknessFactor", 1.0}, {"attenuationDistance", 0.0}}}}),
                 SceneError);
    EXPECT_THROW(
        loadWithExtensions({{"KHR_materials_specular", {{"specularColorFactor", {1.0, 1.0}}}}}),
        SceneError);
}

} // namespace
} // namespace ls
