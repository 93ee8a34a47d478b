// Resolves the SCENE argument of the command line: a .gltf/.glb path, or a built-in demo scene.
#pragma once

#include "scene/scene.h"

#include <string>

namespace ls::cli {

// "demo" (= "demo:area") or "demo:point" for the built-in Cornell boxes, otherwise a file path.
Scene loadScene(const std::string& spec);

inline constexpr const char* kSceneHelp =
    "Scene to load: a .gltf or .glb file, or 'demo' (Cornell box with mirror and glass sphere "
    "under "
    "an emissive ceiling light) or 'demo:point' (the same box lit by a point light)";

} // namespace ls::cli
