// `lightscope`: the command-line front end. Each subcommand lives in its own file.
#include "demo_scene_command.h"
#include "particles_command.h"
#include "probe_command.h"
#include "remote/scenes_command.h"
#include "remote/sessions_command.h"
#include "remote/tools_commands.h"
#include "remote/upload_command.h"
#include "remote/watch_command.h"
#include "render_command.h"
#include "volume_command.h"

#include <exception>
#include <spdlog/spdlog.h>

int main(int argc, char** argv) {
    CLI::App app{
        "Lightscope: see how light travels through a 3D scene (photon mapping of glTF scenes)"};
    app.require_subcommand(1);
    int exitCode = 0;
    ls::cli::addRenderCommand(app, exitCode);
    ls::cli::addDemoSceneCommand(app, exitCode);
    ls::cli::addProbeCommand(app, exitCode);
    ls::cli::addVolumeCommand(app, exitCode);
    ls::cli::addParticlesCommand(app, exitCode);
    // Against a lightscope-server (clients/cli/remote/).
    ls::cli::addUploadCommand(app, exitCode);
    ls::cli::addScenesCommand(app, exitCode);
    ls::cli::addSessionsCommand(app, exitCode);
    ls::cli::addToolsCommands(app, exitCode);
    ls::cli::addWatchCommand(app, exitCode);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const std::exception& e) {
        spdlog::error("{}", e.what());
        return 1;
    }
    return exitCode;
}
