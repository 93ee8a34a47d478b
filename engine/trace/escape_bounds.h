// Where escaping photons end: the box around the geometry and the punctual lights, with a margin,
// so that their last segment still crosses every probe placed in the scene. Shared by the tracer
// backends so that both end escaping paths at the same place.
#pragma once

#include "scene/scene.h"

#include <algorithm>

namespace ls {

inline Bounds3 photonEscapeBounds(const Scene& scene) {
    Bounds3 box = scene.bounds;
    for (const Light& light : scene.lights) {
        if (light.type == LightType::Point || light.type == LightType::Spot) {
            box.add(light.position);
        }
    }
    if (box.empty()) {
        box.add(Vec3{});
    }
    const float margin = 0.01f * std::max(1.0f, box.diagonal());
    box.lo -= Vec3{margin, margin, margin};
    box.hi += Vec3{margin, margin, margin};
    return box;
}

} // namespace ls
