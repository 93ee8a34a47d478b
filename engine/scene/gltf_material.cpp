// Material conversion; see gltf_material.h.
#include "scene/gltf_material.h"

#include "scene/gltf_image.h"
#include "scene/gltf_texture_ref.h"
#include "scene/gltf_values.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <string_view>
#include <utility>

namespace ls::gltf {

namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// Scene::textures entries of the glTF textures materials use, decoded on first use.
class TextureTable {
public:
    TextureTable(const tinygltf::Model& model, const Diagnostics& diag,
                 std::vector<Texture>& textures)
        : model_(model), diag_(diag), textures_(textures) {}

    // The TextureRef of `info` (a glTF textureInfo of any kind) in the given colour space; one
    // without a texture when there is none or it cannot be used.
    template <class Info>
    TextureRef add(const Info& info, bool srgb, std::string_view slot, std::string_view where) {
        if (info.index < 0) {
            return {};
        }
        const std::string at = fmt::format("{} of {}", slot, where);
        std::optional<TextureRef> ref =
            textureCoordinates(info.texCoord, info.extensions, diag_, at);
        if (!ref) {
            return {};
        }
        const auto [it, added] = known_.try_emplace({info.index, srgb}, -1);
        if (added) {
            if (std::optional<Texture> texture =
                    decodeTexture(model_, info.index, srgb, diag_, at)) {
                it->second = static_cast<int>(textures_.size());
                textures_.push_back(std::move(*texture));
            }
        }
        ref->texture = it->second;
        return *ref;
    }

private:
    const tinygltf::Model& model_;
    const Diagnostics& diag_;
    std::vector<Texture>& textures_;
    std::map<std::pair<int, bool>, int> known_; // (glTF texture, sRGB) -> Scene::textures or -1
};

// `value` clamped to [lo, hi], with a warning when it was outside.
float factor(double value, double lo, double hi, std::string_view name, const Diagnostics& diag,
             std::string_view where) {
    if (!std::isfinite(value)) {
        diag.fail(fmt::format("{} is not finite", name), where);
    }
    if (value < lo || value > hi) {
        diag.warn(fmt::format("{} {} clamped to [{}, {}]", name, value, lo, hi), where);
    }
    return static_cast<float>(std::clamp(value, lo, hi));
}

Rgb colourFactor(const std::vector<double>& values, size_t size, std::string_view name,
                 const Diagnostics& diag, std::string_view where) {
    requireNumbers(values, size, size, name, diag, where);
    return {factor(values[0], 0, 1, name, diag, where), factor(values[1], 0, 1, name, diag, where),
            factor(values[2], 0, 1, name, diag, where)};
}

// A number of a KHR_materials_* extension object, or `fallback` when the extension or the
// number is absent.
double extensionNumber(const tinygltf::Material& material, const std::string& extension,
                       const std::string& key, double fallback, const Diagnostics& diag,
                       std::string_view where) {
    const tinygltf::Value* object = extensionObject(material.extensions, extension, diag, where);
    return object ? numberMember(*object, key, fallback, diag, where) : fallback;
}

void warnIfTextured(const tinygltf::Value* extension, const std::string& key,
                    const Diagnostics& diag, std::string_view where) {
    if (extension && extension->Has(key)) {
        diag.warn(fmt::format("{} is not supported; ignored", key), where);
    }
}

// alphaMode, alphaCutoff and the alpha of baseColorFactor.
void readAlpha(const tinygltf::Material& material, const Diagnostics& diag, std::string_view where,
               Material& out) {
    out.alpha = factor(material.pbrMetallicRoughness.baseColorFactor[3], 0, 1,
                       "baseColorFactor alpha", diag, where);
    if (material.alphaMode == "MASK") {
        out.alphaMode = AlphaMode::Mask;
    } else if (material.alphaMode == "BLEND") {
        out.alphaMode = AlphaMode::Blend;
    } else if (material.alphaMode != "OPAQUE") {
        diag.fail(fmt::format("unknown alphaMode '{}'", oneLine(material.alphaMode)), where);
    }
    out.alphaCutoff = factor(material.alphaCutoff, 0, kUnbounded, "alphaCutoff", diag, where);
}

// The number `key` of an extension object clamped to [0, 1] (with a warning), `fallback` when
// absent.
float unitMember(const tinygltf::Value& extension, const std::string& key, double fallback,
                 const Diagnostics& diag, std::string_view where) {
    return factor(numberMember(extension, key, fallback, diag, where), 0, 1, key, diag, where);
}

// The RGB colour `key` of an extension object (three numbers, each clamped to [0, hi]), or
// `fallback` when the extension or the colour is absent.
Rgb colourMember(const tinygltf::Value* extension, const std::string& key, Rgb fallback, double hi,
                 const Diagnostics& diag, std::string_view where) {
    if (!extension || !extension->Has(key)) {
        return fallback;
    }
    const tinygltf::Value& array = extension->Get(key);
    if (!array.IsArray() || array.ArrayLen() != 3) {
        diag.fail(fmt::format("'{}' is not an array of 3 numbers", key), where);
    }
    Rgb out;
    for (int c = 0; c < 3; ++c) {
        const tinygltf::Value& v = array.Get(c);
        if (!v.IsNumber()) {
            diag.fail(fmt::format("'{}' is not an array of 3 numbers", key), where);
        }
        out[c] = factor(v.GetNumberAsDouble(), 0, hi, key, diag, where);
    }
    return out;
}

// The texture reference `key` of an extension object (index -1 when absent), with its own
// extensions (KHR_texture_transform) kept.
tinygltf::TextureInfo textureMember(const tinygltf::Value* extension, const std::string& key,
                                    const Diagnostics& diag, std::string_view where) {
    tinygltf::TextureInfo info;
    if (!extension || !extension->Has(key)) {
        return info;
    }
    const tinygltf::Value& object = extension->Get(key);
    if (!object.IsObject()) {
        diag.fail(fmt::format("'{}' is not a texture reference", key), where);
    }
    info.index = static_cast<int>(indexMember(object, "index", diag, where));
    info.texCoord =
        object.Has("texCoord") ? static_cast<int>(indexMember(object, "texCoord", diag, where)) : 0;
    if (object.Has("extensions") && object.Get("extensions").IsObject()) {
        const tinygltf::Value& extensions = object.Get("extensions");
        for (const std::string& name : extensions.Keys()) {
            info.extensions[name] = extensions.Get(name);
        }
    }
    return info;
}

// KHR_materials_specular: strength and tint of the dielectric layer, with their textures.
void convertSpecular(const tinygltf::Material& material, TextureTable& table, Material& out,
                     const Diagnostics& diag, std::string_view where) {
    const tinygltf::Value* specular =
        extensionObject(material.extensions, "KHR_materials_specular", diag, where);
    if (!specular) {
        return;
    }
    out.specular = unitMember(*specular, "specularFactor", 1.0, diag, where);
    out.specularColor =
        colourMember(specular, "specularColorFactor", {1, 1, 1}, kUnbounded, diag, where);
    out.specularTexture = table.add(textureMember(specular, "specularTexture", diag, where), false,
                                    "specularTexture", where);
    out.specularColorTexture =
        table.add(textureMember(specular, "specularColorTexture", diag, where), true,
                  "specularColorTexture", where);
}

// KHR_materials_clearcoat: factor and roughness (their textures and the coat's normal map are
// not read).
void convertClearcoat(const tinygltf::Material& material, Material& out, const Diagnostics& diag,
                      std::string_view where) {
    const tinygltf::Value* coat =
        extensionObject(material.extensions, "KHR_materials_clearcoat", diag, where);
    if (!coat) {
        return;
    }
    out.clearcoat = unitMember(*coat, "clearcoatFactor", 0.0, diag, where);
    out.clearcoatRoughness = unitMember(*coat, "clearcoatRoughnessFactor", 0.0, diag, where);
    for (const char* key :
         {"clearcoatTexture", "clearcoatRoughnessTexture", "clearcoatNormalTexture"}) {
        warnIfTextured(coat, key, diag, where);
    }
}

// KHR_materials_anisotropy: strength and rotation (the direction texture is not read).
void convertAnisotropy(const tinygltf::Material& material, Material& out, const Diagnostics& diag,
                       std::string_view where) {
    const tinygltf::Value* anisotropy =
        extensionObject(material.extensions, "KHR_materials_anisotropy", diag, where);
    if (!anisotropy) {
        return;
    }
    out.anisotropyStrength = unitMember(*anisotropy, "anisotropyStrength", 0.0, diag, where);
    out.anisotropyRotation =
        static_cast<float>(numberMember(*anisotropy, "anisotropyRotation", 0.0, diag, where));
    warnIfTextured(anisotropy, "anisotropyTexture", diag, where);
}

// KHR_materials_volume: a thickness > 0 makes a solid (refracting) volume, whose inside absorbs
// by Beer-Lambert: attenuationColor is what is left after attenuationDistance.
void convertVolume(const tinygltf::Material& material, Material& out, const Diagnostics& diag,
                   std::string_view where) {
    const tinygltf::Value* volume =
        extensionObject(material.extensions, "KHR_materials_volume", diag, where);
    const double thickness =
        volume ? numberMember(*volume, "thicknessFactor", 0.0, diag, where) : 0.0;
    out.thinWalled = !(thickness > 0);
    if (!volume || out.thinWalled) {
        return;
    }
    const Rgb colour = colourMember(volume, "attenuationColor", {1, 1, 1}, 1, diag, where);
    const double distance = numberMember(*volume, "attenuationDistance", kUnbounded, diag, where);
    if (!(distance > 0)) {
        diag.fail("attenuationDistance must be positive", where);
    }
    if (std::isfinite(distance)) {
        for (int c = 0; c < 3; ++c) {
            out.attenuation[c] = colour[c] > 0
                                     ? static_cast<float>(-std::log(double(colour[c])) / distance)
                                     : std::numeric_limits<float>::max(); // nothing gets through
        }
    }
    warnIfTextured(volume, "thicknessTexture", diag, where);
}

Material convertMaterial(const tinygltf::Material& material, size_t index, TextureTable& table,
                         const Diagnostics& diag) {
    const std::string where = describe("material", index, material.name);
    const tinygltf::PbrMetallicRoughness& pbr = material.pbrMetallicRoughness;
    Material out;
    out.name = material.name.empty() ? fmt::format("material {}", index) : material.name;
    out.baseColor = colourFactor(pbr.baseColorFactor, 4, "baseColorFactor", diag, where);
    out.baseColorTexture = table.add(pbr.baseColorTexture, true, "baseColorTexture", where);
    out.metallic = factor(pbr.metallicFactor, 0, 1, "metallicFactor", diag, where);
    out.roughness = factor(pbr.roughnessFactor, 0, 1, "roughnessFactor", diag, where);
    out.metallicRoughnessTexture =
        table.add(pbr.metallicRoughnessTexture, false, "metallicRoughnessTexture", where);

    const double strength = extensionNumber(material, "KHR_materials_emissive_strength",
                                            "emissiveStrength", 1.0, diag, where);
    out.emission = colourFactor(material.emissiveFactor, 3, "emissiveFactor", diag, where) *
                   factor(strength, 0, kUnbounded, "emissiveStrength", diag, where);
    out.emissiveTexture = table.add(material.emissiveTexture, true, "emissiveTexture", where);

    const double transmission = extensionNumber(material, "KHR_materials_transmission",
                                                "transmissionFactor", 0.0, diag, where);
    out.transmission = factor(transmission, 0, 1, "transmissionFactor", diag, where);
    warnIfTextured(extensionObject(material.extensions, "KHR_materials_transmission", diag, where),
                   "transmissionTexture", diag, where);
    const double ior = extensionNumber(material, "KHR_materials_ior", "ior", 1.5, diag, where);
    out.ior = factor(ior, 1, kUnbounded, "ior", diag, where);
    convertVolume(material, out, diag, where);
    convertSpecular(material, table, out, diag, where);
    convertClearcoat(material, out, diag, where);
    convertAnisotropy(material, out, diag, where);
    out.doubleSided = material.doubleSided;
    out.normalTexture = table.add(material.normalTexture, false, "normalTexture", where);
    out.normalScale = static_cast<float>(material.normalTexture.scale);
    if (!std::isfinite(out.normalScale)) {
        diag.fail("normalTexture scale is not finite", where);
    }
    readAlpha(material, diag, where, out);
    return out;
}

} // namespace

std::vector<Material> convertMaterials(const tinygltf::Model& model, const Diagnostics& diag,
                                       std::vector<Texture>& textures) {
    TextureTable table(model, diag, textures);
    std::vector<Material> materials;
    materials.reserve(model.materials.size());
    for (size_t i = 0; i < model.materials.size(); ++i) {
        materials.push_back(convertMaterial(model.materials[i], i, table, diag));
    }
    return materials;
}

} // namespace ls::gltf
