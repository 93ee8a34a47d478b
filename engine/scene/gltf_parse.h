// The first loader stage: validates the container (GLB chunks, JSON nesting depth) and hands the
// bytes to tinygltf with file access confined to the base directory. Images are not decoded here
// (gltf_image.h does it for the textures materials use).
#pragma once

#include "scene/gltf_diagnostics.h"

#include <cstdint>
#include <span>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace ls::gltf {

// True when `bytes` start with the GLB magic "glTF".
bool isGlb(std::span<const uint8_t> bytes);

// Parses glTF JSON or GLB. External URIs are read only from inside `baseDir` (none when empty).
// Images given by URI keep their encoded bytes in Image::image (as_is = true).
tinygltf::Model parseGltf(std::span<const uint8_t> bytes, const std::string& baseDir,
                          const Diagnostics& diag);

// Reads a whole regular file of at most 4 GiB into `out`; on failure returns false and says why.
bool readFile(const std::string& path, std::vector<uint8_t>& out, std::string& reason);

} // namespace ls::gltf
