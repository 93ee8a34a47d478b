// Environment radiance look-up and map directions; see environment.h.
#include "scene/environment.h"

#include "core/units.h"

#include <algorithm>
#include <cmath>

namespace ls {

namespace {

// Rotation about +Y by `angle` (right-handed: +X turns towards -Z).
Vec3 rotateY(Vec3 v, float angle) {
    const float c = std::cos(angle), s = std::sin(angle);
    return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}

} // namespace

size_t Environment::texel(Vec3 towards) const {
    const Vec3 d = rotateY(towards, -rotation);
    const float u = 0.5f + std::atan2(d.z, d.x) * (0.5f * kInvPi);
    const float v = std::acos(std::clamp(d.y, -1.0f, 1.0f)) * kInvPi;
    const int column = std::clamp(int(u * float(map->width)), 0, map->width - 1);
    const int row = std::clamp(int(v * float(map->height)), 0, map->height - 1);
    return size_t(row) * size_t(map->width) + size_t(column);
}

Rgb Environment::radiance(Vec3 towards) const {
    if (!enabled()) {
        return {};
    }
    return map->radiance[texel(towards)] * strength;
}

Vec3 Environment::direction(float u, float cosTheta) const {
    const float phi = 2.0f * kPi * (u - 0.5f);
    const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
    return rotateY({sinTheta * std::cos(phi), cosTheta, sinTheta * std::sin(phi)}, rotation);
}

std::shared_ptr<const EnvironmentMap> constantEnvironmentMap(Rgb colour) {
    auto map = std::make_shared<EnvironmentMap>();
    map->radiance = {colour};
    return map;
}

} // namespace ls
