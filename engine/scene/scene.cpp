// Scene-wide queries; see scene.h.
#include "scene/scene.h"

namespace ls {

size_t Scene::triangleCount() const {
    size_t count = 0;
    for (const auto& shape : shapes) {
        count += shape.triangleCount();
    }
    return count;
}

} // namespace ls
