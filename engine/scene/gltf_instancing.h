// EXT_mesh_gpu_instancing: the per-instance local transforms a node's TRANSLATION, ROTATION and
// SCALE accessors give its mesh (each T * R * S, applied before the node's own world transform).
#pragma once

#include "scene/gltf_diagnostics.h"
#include "scene/gltf_transform.h"

#include <optional>
#include <string_view>
#include <tiny_gltf.h>
#include <vector>

namespace ls::gltf {

// The instances' transforms, or nothing when the node has no EXT_mesh_gpu_instancing. Fails when
// the attributes disagree in count or are malformed.
std::optional<std::vector<Transform>> instanceTransforms(const tinygltf::Model& model,
                                                         const tinygltf::Node& node,
                                                         const Diagnostics& diag,
                                                         std::string_view where);

} // namespace ls::gltf
