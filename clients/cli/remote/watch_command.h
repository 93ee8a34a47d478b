// `lightscope watch SESSION`: one Watch stream of a session on the server, showing its progress
// and saving its frames and the latest probe, light-path, volume and particle results as files
// until an iteration, a number of frames or a time is reached (or the server ends the stream).
#pragma once

#include <CLI/CLI.hpp>

namespace ls::cli {

// Registers the subcommand; its exit status is written to exitCode when it runs.
void addWatchCommand(CLI::App& app, int& exitCode);

} // namespace ls::cli
