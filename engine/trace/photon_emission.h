// One photon as a light emits it: where, which way, with what flux, from which light.
#pragma once

#include "scene/scene.h"

namespace ls {

struct PhotonEmission {
    Vec3 origin;
    Vec3 direction;     // unit
    Rgb flux;           // W carried by this photon if it were the only one emitted
    Vec3 surfaceNormal; // emitting surface's geometric normal (zero for punctual lights)
    LightId light = kNoId;
    ObjectId object = kNoId; // emitting object (kNoId for punctual lights)
};

} // namespace ls
