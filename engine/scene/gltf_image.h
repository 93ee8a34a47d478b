// glTF textures to Textures: the PNG or JPEG image checked for size from its header, decoded by
// tinygltf (stb_image), converted to linear float RGBA (the exact sRGB EOTF for colour textures)
// and given the sampler's wrap modes.
#pragma once

#include "scene/gltf_diagnostics.h"
#include "scene/scene.h"

#include <optional>
#include <string_view>
#include <tiny_gltf.h>

namespace ls::gltf {

// Images larger than this (per side, and in texels) are refused.
inline constexpr uint32_t kMaxImageSide = 16384;
inline constexpr uint64_t kMaxImageTexels = uint64_t{1} << 26;

// Texture `texture` in linear float RGBA, its RGB linearised from sRGB when `srgb` is set.
// Nothing (with a warning) when its image is missing, not PNG or JPEG, too large or undecodable;
// fails when the texture, image or sampler index does not exist.
std::optional<Texture> decodeTexture(const tinygltf::Model& model, int texture, bool srgb,
                                     const Diagnostics& diag, std::string_view where);

} // namespace ls::gltf
