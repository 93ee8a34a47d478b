// The view options of every command that renders: a camera of the scene by name or index
// (--camera), a view given by points (--look-from, --look-at, --up, --fov), or the scene's first
// camera, or for a scene without one the default view framing it (framingCamera); and a line
// saying which view was chosen, so the user always knows what the image shows.
#pragma once

#include "scene/scene.h"

#include <CLI/CLI.hpp>
#include <string>

namespace ls::cli {

struct CameraOptions {
    std::string camera;   // name or index among the scene's cameras; empty: the default
    std::string lookFrom; // X,Y,Z (m); with lookAt, a view of its own
    std::string lookAt;   // X,Y,Z (m)
    std::string up = "0,1,0";
    float fovDegrees = 0; // vertical field of view; 0: the camera's own (40 degrees for a view)
};

void addCameraOptions(CLI::App& cmd, CameraOptions& options);

struct ChosenView {
    Camera camera;
    std::string description; // "view: ..." for the command's output
};

// The view the options choose; throws std::runtime_error naming the option for a bad one (no
// such camera, coincident points, an up along the view, a field of view outside (0, 180)).
ChosenView chooseView(const CameraOptions& options, const Scene& scene);

} // namespace ls::cli
