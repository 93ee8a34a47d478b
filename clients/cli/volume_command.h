// `lightscope volume`: the light in a box of the scene as a voxel grid (paper §4.4), written as
// OpenVDB, as a raw float grid with a JSON sidecar, and as a ray-marched preview image.
#pragma once

#include <CLI/CLI.hpp>

namespace ls::cli {

// Registers the subcommand; its exit status is written to exitCode when it runs.
void addVolumeCommand(CLI::App& app, int& exitCode);

} // namespace ls::cli
