// `lightscope particles`: particle flow (paper §4.5): particles spawned in a sphere drift with the
// selected light for a number of steps; their final state and trails are written as JSON and drawn
// over the scene seen from its camera.
#pragma once

#include <CLI/CLI.hpp>

namespace ls::cli {

// Registers the subcommand; its exit status is written to exitCode when it runs.
void addParticlesCommand(CLI::App& app, int& exitCode);

} // namespace ls::cli
