// textureInfo coordinates and KHR_texture_transform; see gltf_texture_ref.h.
#include "scene/gltf_texture_ref.h"

#include "scene/gltf_values.h"

#include <array>
#include <cmath>
#include <fmt/format.h>
#include <string>

namespace ls::gltf {

namespace {

// Member `key` of `object` as two finite numbers, `fallback` when absent.
std::array<double, 2> pairMember(const tinygltf::Value& object, const std::string& key,
                                 std::array<double, 2> fallback, const Diagnostics& diag,
                                 std::string_view where) {
    if (!object.Has(key)) {
        return fallback;
    }
    const tinygltf::Value& value = object.Get(key);
    if (!value.IsArray() || value.ArrayLen() != 2 || !value.Get(0).IsNumber() ||
        !value.Get(1).IsNumber()) {
        diag.fail(fmt::format("'{}' is not an array of two numbers", key), where);
    }
    const std::array<double, 2> out{value.Get(0).GetNumberAsDouble(),
                                    value.Get(1).GetNumberAsDouble()};
    if (!std::isfinite(out[0]) || !std::isfinite(out[1])) {
        diag.fail(fmt::format("'{}' is not finite", key), where);
    }
    return out;
}

} // namespace

std::optional<TextureRef> textureCoordinates(int texCoord, const tinygltf::ExtensionMap& extensions,
                                             const Diagnostics& diag, std::string_view where) {
    TextureRef ref;
    const tinygltf::Value* transform =
        extensionObject(extensions, "KHR_texture_transform", diag, where);
    const std::string at = fmt::format("KHR_texture_transform of {}", where);
    if (transform) {
        texCoord = static_cast<int>(numberMember(*transform, "texCoord", texCoord, diag, at));
        const auto [ox, oy] = pairMember(*transform, "offset", {0, 0}, diag, at);
        const auto [sx, sy] = pairMember(*transform, "scale", {1, 1}, diag, at);
        const double rotation = numberMember(*transform, "rotation", 0, diag, at);
        // offset * rotation * scale, with the rotation the sample implementations (and the
        // TextureTransformTest model) agree on in glTF's v-down texture space.
        const double c = std::cos(rotation), s = std::sin(rotation);
        ref.transform = {static_cast<float>(c * sx), static_cast<float>(s * sy),
                         static_cast<float>(ox),     static_cast<float>(-s * sx),
                         static_cast<float>(c * sy), static_cast<float>(oy)};
    }
    if (texCoord != 0 && texCoord != 1) {
        diag.warn(
            fmt::format("texCoord {} is not supported (only 0 and 1); texture ignored", texCoord),
            where);
        return std::nullopt;
    }
    ref.texCoord = texCoord;
    return ref;
}

} // namespace ls::gltf
