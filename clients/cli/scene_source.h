// Resolves the SCENE argument of the command line (a .gltf/.glb path, or a built-in demo scene)
// and the environment options every command that loads a scene shares.
#pragma once

#include "scene/scene.h"

#include <CLI/CLI.hpp>
#include <string>

namespace ls::cli {

struct SceneSource {
    // "demo" (= "demo:area") or "demo:point" for the built-in Cornell boxes, otherwise a file path.
    std::string spec = "demo";
    std::string environment = "auto"; // --environment: none, auto, R,G,B or an .hdr/.exr file
    float environmentStrength = 1.0f; // nits
    float environmentRotation = 0.0f; // degrees about +Y

    // Adds the positional SCENE argument and the --environment options to `command`.
    void addOptions(CLI::App& command);
};

// Loads the scene and gives it the environment the options ask for; prints the note when a scene
// without lights gets the automatic white environment.
Scene loadScene(const SceneSource& source);

} // namespace ls::cli
