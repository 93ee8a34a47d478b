// EXT_mesh_gpu_instancing transforms; see gltf_instancing.h.
#include "scene/gltf_instancing.h"

#include "scene/gltf_accessor.h"
#include "scene/gltf_values.h"

#include <array>
#include <fmt/format.h>
#include <string>

namespace ls::gltf {

std::optional<std::vector<Transform>> instanceTransforms(const tinygltf::Model& model,
                                                         const tinygltf::Node& node,
                                                         const Diagnostics& diag,
                                                         std::string_view where) {
    const tinygltf::Value* extension =
        extensionObject(node.extensions, "EXT_mesh_gpu_instancing", diag, where);
    if (!extension) {
        return std::nullopt;
    }
    const std::string at = fmt::format("EXT_mesh_gpu_instancing of {}", where);
    if (!extension->Has("attributes") || !extension->Get("attributes").IsObject()) {
        diag.fail("'attributes' is missing or not an object", at);
    }
    const tinygltf::Value& attributes = extension->Get("attributes");
    size_t count = 0;
    bool counted = false;
    const auto checkCount = [&](const char* name, size_t n) {
        if (counted && n != count) {
            diag.fail(
                fmt::format("{} has {} instances where another attribute has {}", name, n, count),
                at);
        }
        count = n;
        counted = true;
    };
    const auto accessorOf = [&](const char* name) {
        return attributes.Has(name) ? static_cast<int>(indexMember(attributes, name, diag, at))
                                    : -1;
    };
    std::vector<Vec3> translations, scales;
    std::vector<std::array<float, 4>> rotations;
    if (const int a = accessorOf("TRANSLATION"); a >= 0) {
        translations = readVec3Accessor(model, a, "TRANSLATION", diag, at);
        checkCount("TRANSLATION", translations.size());
    }
    if (const int a = accessorOf("ROTATION"); a >= 0) {
        rotations = readVec4Accessor(model, a, "ROTATION", diag, at);
        checkCount("ROTATION", rotations.size());
    }
    if (const int a = accessorOf("SCALE"); a >= 0) {
        scales = readVec3Accessor(model, a, "SCALE", diag, at);
        checkCount("SCALE", scales.size());
    }
    std::vector<Transform> out;
    out.reserve(count);
    for (size_t i = 0; i < count; ++i) {
        tinygltf::Node trs; // localTransform validates and composes T * R * S
        if (!translations.empty()) {
            trs.translation = {translations[i].x, translations[i].y, translations[i].z};
        }
        if (!rotations.empty()) {
            trs.rotation = {rotations[i][0], rotations[i][1], rotations[i][2], rotations[i][3]};
        }
        if (!scales.empty()) {
            trs.scale = {scales[i].x, scales[i].y, scales[i].z};
        }
        out.push_back(localTransform(trs, diag, fmt::format("instance {} of {}", i, at)));
    }
    return out;
}

} // namespace ls::gltf
