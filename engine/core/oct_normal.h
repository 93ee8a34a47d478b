// Unit vectors packed into 32 bits by the octahedral mapping (Cigolle et al., JCGT 2014), two
// 16-bit signed-normalised coordinates; the decoded direction is within about 0.005 degrees.
#pragma once

#include "core/vec.h"

#include <cstdint>

namespace ls {

inline uint32_t encodeOctNormal(Vec3 n) {
    const float l1 = std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
    float u = n.x / l1, v = n.y / l1;
    if (n.z < 0) {
        const float pu = (1.0f - std::abs(v)) * (u >= 0 ? 1.0f : -1.0f);
        const float pv = (1.0f - std::abs(u)) * (v >= 0 ? 1.0f : -1.0f);
        u = pu, v = pv;
    }
    const auto quantise = [](float x) {
        return static_cast<uint32_t>(static_cast<uint16_t>(static_cast<int16_t>(std::lround(std::clamp(x, -1.0f, 1.0f) * 32767.0f))));
    };
    return quantise(u) | (quantise(v) << 16);
}

inline Vec3 decodeOctNormal(uint32_t packed) {
    const float u = float(static_cast<int16_t>(packed & 0xFFFFu)) / 32767.0f;
    const float v = float(static_cast<int16_t>(packed >> 16)) / 32767.0f;
    Vec3 n{u, v, 1.0f - std::abs(u) - std::abs(v)};
    if (n.z < 0) {
        const float x = (1.0f - std::abs(n.y)) * (n.x >= 0 ? 1.0f : -1.0f);
        const float y = (1.0f - std::abs(n.x)) * (n.y >= 0 ? 1.0f : -1.0f);
        n.x = x, n.y = y;
    }
    return normalize(n);
}

} // namespace ls
