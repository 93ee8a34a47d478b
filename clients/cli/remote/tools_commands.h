// `lightscope probes | volumes | emitters`: the inspection tools of a session on the server:
// adding and removing them, a probe's light paths, and exports of a probe's cube map or a
// volume's grid as raw float32 files with JSON sidecars.
#pragma once

#include <CLI/CLI.hpp>

namespace ls::cli {

// Registers the three subcommand groups; the exit status is written to exitCode when one runs.
void addToolsCommands(CLI::App& app, int& exitCode);

} // namespace ls::cli
