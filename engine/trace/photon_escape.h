// Where an escaped photon's last segment ends. A tool (probe, volume, particle emitter) may lie
// anywhere, inside or far outside the scene's bounds, and must see every segment that crosses it,
// so the escaped segment runs on far past the box around the geometry and the punctual lights:
// kEscapeReach times that box's size (at least kEscapeReach metres) beyond where it leaves the
// box. Consumers clip segments to their own bounds; float precision at that distance keeps the
// direction to about 1e-7 rad. Every tracer backend ends escaped photons by this rule.
#pragma once

#include "scene/scene.h"

namespace ls {

inline constexpr float kEscapeReach = 1000.0f;

class PhotonEscape {
public:
    explicit PhotonEscape(const Scene& scene);

    // The end point of a photon leaving from `origin` along unit `direction` without a hit.
    Vec3 end(Vec3 origin, Vec3 direction) const;
    // The box and the reach past it (m), for backends that apply the rule themselves.
    const Bounds3& bounds() const { return bounds_; }
    float reach() const { return reach_; }

private:
    Bounds3 bounds_; // geometry and punctual lights
    float reach_ = kEscapeReach;
};

} // namespace ls
