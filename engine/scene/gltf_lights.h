// Lights of a glTF scene: KHR_lights_punctual lights (point, spot, directional) placed by their
// nodes, and emissive objects as Emissive lights.
#pragma once

#include "scene/gltf_diagnostics.h"
#include "scene/gltf_transform.h"
#include "scene/scene.h"

#include <optional>
#include <string_view>
#include <tiny_gltf.h>

namespace ls::gltf {

// The light node `node` (index `nodeIndex`) links with KHR_lights_punctual, placed by `world`;
// nothing when it links none. Fails on a bad link or invalid light values.
std::optional<Light> punctualLight(const tinygltf::Model& model, const tinygltf::Node& node,
                                   int nodeIndex, const Transform& world, const Diagnostics& diag,
                                   std::string_view where);

// Appends an Emissive light, in object order, for every object that is no light yet and has a
// shape whose material emits, and sets that object's light id. Used at load time and again after
// an edit gives a material emission.
void appendEmissiveLights(Scene& scene);

} // namespace ls::gltf
