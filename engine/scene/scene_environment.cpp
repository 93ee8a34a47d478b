// The environment's light entry; see scene_environment.h.
#include "scene/scene_environment.h"

#include <algorithm>

namespace ls {

LightId environmentLight(const Scene& scene) {
    const auto it = std::find_if(scene.lights.begin(), scene.lights.end(),
                                 [](const Light& l) { return l.type == LightType::Environment; });
    return it == scene.lights.end() ? kNoId : LightId(it - scene.lights.begin());
}

bool hasOwnLights(const Scene& scene) {
    return std::any_of(scene.lights.begin(), scene.lights.end(),
                       [](const Light& l) { return l.type != LightType::Environment; });
}

void setEnvironment(Scene& scene, Environment environment) {
    if (environment.enabled() && environmentLight(scene) == kNoId) {
        Light light;
        light.name = kEnvironmentLightName;
        light.type = LightType::Environment;
        scene.lights.push_back(std::move(light));
    }
    scene.environment = std::move(environment);
}

} // namespace ls
