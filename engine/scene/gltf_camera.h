// Cameras of a glTF scene: perspective cameras placed by their nodes (orthographic ones are
// skipped with a warning).
#pragma once

#include "scene/gltf_diagnostics.h"
#include "scene/gltf_transform.h"
#include "scene/scene.h"

#include <optional>
#include <string_view>
#include <tiny_gltf.h>

namespace ls::gltf {

// The camera of `node` placed by `world`: position, forward (local -Z) and up (local +Y,
// orthonormalised). Nothing for an orthographic camera; fails on invalid values.
std::optional<Camera> nodeCamera(const tinygltf::Model& model, const tinygltf::Node& node,
                                 const Transform& world, const Diagnostics& diag,
                                 std::string_view where);

} // namespace ls::gltf
