// A scene's environment light: the environment itself and its entry in the light list, so that
// selections, light paths and read-outs name it like any other light.
#pragma once

#include "scene/scene.h"

namespace ls {

inline constexpr const char* kEnvironmentLightName = "Environment";

// The id of the scene's environment light; kNoId when it has none.
LightId environmentLight(const Scene& scene);

// Whether the scene has a light other than its environment.
bool hasOwnLights(const Scene& scene);

// Gives the scene `environment`. The first enabled environment appends the light "Environment";
// it keeps its id from then on, emitting nothing while the environment is disabled, so light ids
// in selections stay valid when the environment is switched off and on again.
void setEnvironment(Scene& scene, Environment environment);

} // namespace ls
