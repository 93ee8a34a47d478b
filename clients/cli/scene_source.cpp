// Scene argument resolution; see scene_source.h.
#include "scene_source.h"

#include "scene/demo_scenes.h"
#include "scene/gltf_loader.h"

namespace ls::cli {

Scene loadScene(const std::string& spec) {
    if (spec == "demo" || spec == "demo:area" || spec == "demo:point") {
        const CornellLight light = spec == "demo:point" ? CornellLight::Point : CornellLight::Area;
        const std::vector<uint8_t> glb = makeCornellBox(light).toGlb();
        return loadGltfMemory(glb, spec);
    }
    return loadGltfFile(spec);
}

} // namespace ls::cli
