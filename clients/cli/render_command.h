// `lightscope render`: progressive SPPM render of a scene to an EXR or PNG file.
#pragma once

#include <CLI/CLI.hpp>

namespace ls::cli {

// Registers the subcommand; its exit status is written to exitCode when it runs.
void addRenderCommand(CLI::App& app, int& exitCode);

} // namespace ls::cli
