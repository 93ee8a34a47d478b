// `lightscope demo-scene`: writes the built-in demo scene as a glTF file.
#pragma once

#include <CLI/CLI.hpp>

namespace ls::cli {

// Registers the subcommand; its exit status is written to exitCode when it runs.
void addDemoSceneCommand(CLI::App& app, int& exitCode);

} // namespace ls::cli
