// Unit vectors stored as three 16-bit signed-normalised components (6 bytes). Decoding is three
// conversions and needs no renormalisation: the length is 1 within 1e-4.
#pragma once

#include "core/vec.h"

#include <cstdint>

namespace ls {

struct PackedNormal {
    int16_t x = 0, y = 0, z = 0;
};

inline PackedNormal packNormal(Vec3 n) {
    const auto q = [](float v) {
        return static_cast<int16_t>(std::lround(std::clamp(v, -1.0f, 1.0f) * 32767.0f));
    };
    return {q(n.x), q(n.y), q(n.z)};
}

inline Vec3 unpackNormal(PackedNormal p) {
    constexpr float kScale = 1.0f / 32767.0f;
    return Vec3{float(p.x), float(p.y), float(p.z)} * kScale;
}

} // namespace ls
