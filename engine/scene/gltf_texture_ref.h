// glTF textureInfo to TextureRef coordinates: the TEXCOORD set a texture reads (texCoord, or the
// KHR_texture_transform override) and the KHR_texture_transform offset, rotation and scale as one
// affine map.
#pragma once

#include "scene/gltf_diagnostics.h"
#include "scene/scene.h"

#include <optional>
#include <string_view>
#include <tiny_gltf.h>

namespace ls::gltf {

// A TextureRef without its image: texCoord and transform of a textureInfo with the given
// `texCoord` and `extensions`. Nothing (with a warning) for a set other than 0 or 1; fails on a
// malformed KHR_texture_transform.
std::optional<TextureRef> textureCoordinates(int texCoord, const tinygltf::ExtensionMap& extensions,
                                             const Diagnostics& diag, std::string_view where);

} // namespace ls::gltf
