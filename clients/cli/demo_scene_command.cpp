// `lightscope demo-scene`; see demo_scene_command.h.
#include "demo_scene_command.h"

#include "scene/demo_scenes.h"

#include <cstdio>
#include <memory>

namespace ls::cli {

void addDemoSceneCommand(CLI::App& app, int& exitCode) {
    struct Options {
        std::string output = "cornell.glb";
        std::string light = "area";
    };
    auto options = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "demo-scene",
        "Write the built-in demo scene (Cornell box with a mirror box and a glass sphere) as glTF");
    cmd->add_option("-o,--output", options->output,
                    "Output file: .glb (binary) or .gltf (embedded buffers)")
        ->capture_default_str();
    cmd->add_option(
           "--light", options->light,
           "'area': 0.5 m x 0.5 m emissive ceiling light (17 nits); 'point': point light of "
           "1.0625 cd at (0, 1.9, 0), same flux")
        ->capture_default_str()
        ->check(CLI::IsMember({"area", "point"}));
    cmd->callback([options, &exitCode] {
        const CornellLight light =
            options->light == "point" ? CornellLight::Point : CornellLight::Area;
        makeCornellBox(light).writeFile(options->output);
        std::printf("wrote %s\n", options->output.c_str());
        exitCode = 0;
    });
}

} // namespace ls::cli
