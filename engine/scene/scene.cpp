// Scene-wide queries; see scene.h.
#include "scene/scene.h"

namespace ls {

Vec2 Shape::texCoord(int set, uint32_t triangle, float b1, float b2) const {
    const std::vector<Vec2>& coordinates = set == 1 ? uvs1 : uvs;
    if (coordinates.empty()) {
        return {};
    }
    const uint32_t* t = &indices[3 * size_t(triangle)];
    return coordinates[t[0]] * (1.0f - b1 - b2) + coordinates[t[1]] * b1 + coordinates[t[2]] * b2;
}

size_t Scene::triangleCount() const {
    size_t count = 0;
    for (const auto& shape : shapes) {
        count += shape.triangleCount();
    }
    return count;
}

} // namespace ls
