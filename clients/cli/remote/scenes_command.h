// `lightscope scenes [list | show ID | delete ID]`: the server's scene library, and the scene
// summary `upload` prints too.
#pragma once

#include "lightscope/v1/scenes.pb.h"

#include <CLI/CLI.hpp>

namespace ls::cli {

// The scene id, files, triangles, objects and lights (names and ids) and the loader's warnings;
// `full` adds bounds, materials and cameras.
void printScene(const lightscope::v1::SceneInfo& scene, bool full);

// Registers the subcommand; its exit status is written to exitCode when it runs.
void addScenesCommand(CLI::App& app, int& exitCode);

} // namespace ls::cli
