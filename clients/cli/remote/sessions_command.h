// `lightscope sessions list | create SCENE_ID | show ID | close ID | pause ID | resume ID |
// camera ID`: rendering sessions on the server, their settings, state, progress and camera.
#pragma once

#include "lightscope/v1/sessions.pb.h"

#include <CLI/CLI.hpp>

namespace ls::cli {

// State, scene, settings, camera, progress, tools and watchers, with units.
void printSession(const lightscope::v1::SessionInfo& session);

// Registers the subcommand group; the exit status is written to exitCode when one runs.
void addSessionsCommand(CLI::App& app, int& exitCode);

} // namespace ls::cli
