// Checked reads of the raw JSON values tinygltf leaves to its users: extension objects
// (tinygltf::Value, e.g. KHR_materials_* and the node -> light link) and arrays of numbers.
#pragma once

#include "scene/gltf_diagnostics.h"

#include <span>
#include <string>
#include <string_view>
#include <tiny_gltf.h>

namespace ls::gltf {

// The extension object `name` of `extensions`, or nullptr when absent; fails when it is not an
// object.
const tinygltf::Value* extensionObject(const tinygltf::ExtensionMap& extensions,
                                       const std::string& name, const Diagnostics& diag,
                                       std::string_view where);

// Member `key` of `object` as a finite number, `fallback` when absent; fails for anything else.
double numberMember(const tinygltf::Value& object, const std::string& key, double fallback,
                    const Diagnostics& diag, std::string_view where);

// Member `key` of `object` as a non-negative integer index; fails when absent or not one.
size_t indexMember(const tinygltf::Value& object, const std::string& key, const Diagnostics& diag,
                   std::string_view where);

// Fails unless `values` has one of the two allowed sizes (glTF's "absent or N") and every value
// is finite.
void requireNumbers(std::span<const double> values, size_t sizeA, size_t sizeB,
                    std::string_view what, const Diagnostics& diag, std::string_view where);

} // namespace ls::gltf
