// libFuzzer target for the glTF loader: any bytes given to loadGltfMemory must load or raise
// SceneError. Any other exception, a crash, a hang or a sanitizer report is a bug.
#include "scene/gltf_loader.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const ls::Scene scene = ls::loadGltfMemory({data, size}, "fuzz.gltf");
        for (const ls::Texture& texture : scene.textures) {
            static_cast<void>(texture.sample({0.3f, -1.7f}));
        }
    } catch (const ls::SceneError&) {
        // malformed input, reported properly
    }
    return 0;
}
