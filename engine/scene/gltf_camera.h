// Cameras of a glTF scene, perspective and orthographic, placed by their nodes.
#pragma once

#include "scene/gltf_diagnostics.h"
#include "scene/gltf_transform.h"
#include "scene/scene.h"

#include <string_view>
#include <tiny_gltf.h>

namespace ls::gltf {

// The camera of `node` placed by `world`: position, forward (local -Z) and up (local +Y,
// orthonormalised); an orthographic camera's aspect ratio is xmag / ymag. Fails on invalid values.
Camera nodeCamera(const tinygltf::Model& model, const tinygltf::Node& node, const Transform& world,
                  const Diagnostics& diag, std::string_view where);

} // namespace ls::gltf
