// Bounds-checked reads of glTF accessors and buffer views. Every offset, stride and count is
// validated against the real buffer size before a byte is read; tinygltf is not trusted for that.
#pragma once

#include "core/vec.h"
#include "scene/gltf_diagnostics.h"

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <tiny_gltf.h>
#include <vector>

namespace ls::gltf {

// Accessors with more elements than this are refused.
inline constexpr size_t kMaxAccessorCount = size_t{1} << 31;

// The bytes of buffer view `view`; fails when it or its buffer range does not exist.
std::span<const uint8_t> bufferViewBytes(const tinygltf::Model& model, int view,
                                         const Diagnostics& diag, std::string_view where);

// Vertex attributes as floats: float components, or integers (normalized or not) converted.
// `attribute` (e.g. "POSITION") and `where` locate errors.
std::vector<Vec3> readVec3Accessor(const tinygltf::Model& model, int accessor,
                                   std::string_view attribute, const Diagnostics& diag,
                                   std::string_view where);
std::vector<Vec2> readVec2Accessor(const tinygltf::Model& model, int accessor,
                                   std::string_view attribute, const Diagnostics& diag,
                                   std::string_view where);
std::vector<std::array<float, 4>> readVec4Accessor(const tinygltf::Model& model, int accessor,
                                                   std::string_view attribute,
                                                   const Diagnostics& diag, std::string_view where);

// Vertex indices (unsigned byte, short or int scalars).
std::vector<uint32_t> readIndexAccessor(const tinygltf::Model& model, int accessor,
                                        const Diagnostics& diag, std::string_view where);

} // namespace ls::gltf
