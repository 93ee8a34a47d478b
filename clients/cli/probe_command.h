// `lightscope probe`: a light probe in a scene, answered from photon passes: the cube map, the
// light paths and a readable summary.
#pragma once

#include <CLI/CLI.hpp>

namespace ls::cli {

// Registers the subcommand; its exit status is written to exitCode when it runs.
void addProbeCommand(CLI::App& app, int& exitCode);

} // namespace ls::cli
