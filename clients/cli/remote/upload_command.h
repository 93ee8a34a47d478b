// `lightscope upload FILE [MORE_FILES...]`: a scene (and, for a .gltf, its external buffers and
// images) sent to the server in checksummed parts, resumed after failed parts, then stored.
#pragma once

#include <CLI/CLI.hpp>

namespace ls::cli {

// Registers the subcommand; its exit status is written to exitCode when it runs.
void addUploadCommand(CLI::App& app, int& exitCode);

} // namespace ls::cli
