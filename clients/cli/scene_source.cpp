// Scene argument resolution; see scene_source.h.
#include "scene_source.h"

#include "scene/demo_scenes.h"
#include "scene/gltf_loader.h"
#include "session/environment_setting.h"

#include <spdlog/spdlog.h>

namespace ls::cli {

namespace {

Scene loadSpec(const std::string& spec) {
    if (spec == "demo" || spec == "demo:area" || spec == "demo:point") {
        const CornellLight light = spec == "demo:point" ? CornellLight::Point : CornellLight::Area;
        const std::vector<uint8_t> glb = makeCornellBox(light).toGlb();
        return loadGltfMemory(glb, spec);
    }
    return loadGltfFile(spec);
}

} // namespace

void SceneSource::addOptions(CLI::App& command) {
    command
        .add_option("scene", spec,
                    "Scene to load: a .gltf or .glb file, or 'demo' (Cornell box with mirror and "
                    "glass sphere under an emissive ceiling light) or 'demo:point' (the same box "
                    "lit by a point light)")
        ->capture_default_str();
    command
        .add_option("--environment", environment,
                    "Light from afar: 'none', 'auto' (a uniform white 1 cd/m^2 when the scene has "
                    "no lights), a colour R,G,B or one grey value in cd/m^2, or an "
                    "equirectangular .hdr/.exr map (values in cd/m^2, the centre looks along +X)")
        ->capture_default_str();
    command
        .add_option("--environment-strength", environmentStrength,
                    "Multiplies the environment's colour or map (cd/m^2 per unit)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    command
        .add_option("--environment-rotation", environmentRotation,
                    "Turns the environment about +Y (degrees, right-handed)")
        ->capture_default_str();
}

Scene loadScene(const SceneSource& source) {
    Scene scene = loadSpec(source.spec);
    EnvironmentSetting setting;
    parseEnvironmentSpec(source.environment, setting);
    setting.strength = source.environmentStrength;
    setting.rotationDegrees = source.environmentRotation;
    const std::string note = applyEnvironment(scene, setting);
    if (!note.empty()) {
        spdlog::info("{}: {}", scene.source, note);
    }
    return scene;
}

} // namespace ls::cli
