// glTF 2.0 loading: the public entry points that turn a .gltf/.glb file (or uploaded bytes) into a
// world-space Scene, and the one error type every malformed or unsupported input raises.
#pragma once

#include "scene/scene.h"

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace ls {

// Thrown for any malformed or unsupported input. what() is one line:
// "<file>: <what is wrong> (<where: accessor 3, mesh 0 'floor' primitive 0, node 5 'floor'>)".
class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Loads a .gltf (embedded base64 or external buffers/images relative to the file) or a .glb
// (detected by its "glTF" magic; a .glb extension without the magic is an error).
Scene loadGltfFile(const std::string& path);

// Loads glTF JSON or GLB (detected by the magic "glTF") from memory, e.g. an upload. `name` is used
// in messages and as Scene::source. External URIs resolve only inside `baseDir`; with an empty
// `baseDir` every external URI is refused.
Scene loadGltfMemory(std::span<const uint8_t> bytes, const std::string& name,
                     const std::string& baseDir = "");

} // namespace ls
