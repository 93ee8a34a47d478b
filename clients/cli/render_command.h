// `lightscope render` (progressive SPPM render of a scene to an EXR or PNG file) and
// `lightscope falsecolor` (the same render shown as false colour with a legend).
#pragma once

#include <CLI/CLI.hpp>

namespace ls::cli {

// Registers both subcommands; the exit status is written to exitCode when one runs.
void addRenderCommand(CLI::App& app, int& exitCode);

} // namespace ls::cli
