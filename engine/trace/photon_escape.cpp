// Escaped photon end points; see photon_escape.h.
#include "trace/photon_escape.h"

#include <algorithm>
#include <cmath>

namespace ls {

namespace {

// Distance along a ray (origin inside or outside) to where it leaves the box; 0 when it does not
// meet the box ahead.
float exitDistance(const Bounds3& box, Vec3 origin, Vec3 dir) {
    float tExit = INFINITY;
    for (int a = 0; a < 3; ++a) {
        if (dir[a] != 0.0f) {
            const float t0 = (box.lo[a] - origin[a]) / dir[a];
            const float t1 = (box.hi[a] - origin[a]) / dir[a];
            tExit = std::min(tExit, std::max(t0, t1));
        }
    }
    return std::isfinite(tExit) ? std::max(tExit, 0.0f) : 0.0f;
}

} // namespace

PhotonEscape::PhotonEscape(const Scene& scene) : bounds_(scene.bounds) {
    for (const Light& light : scene.lights) {
        if (light.type == LightType::Point || light.type == LightType::Spot) {
            bounds_.add(light.position);
        }
    }
    if (bounds_.empty()) {
        bounds_.add(Vec3{});
    }
    reach_ = kEscapeReach * std::max(1.0f, bounds_.diagonal());
}

Vec3 PhotonEscape::end(Vec3 origin, Vec3 direction) const {
    return origin + direction * (exitDistance(bounds_, origin, direction) + reach_);
}

} // namespace ls
