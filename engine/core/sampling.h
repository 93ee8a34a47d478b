// Warping of uniform random numbers to directions and points, each with its pdf.
#pragma once

#include "core/units.h"
#include "core/vec.h"

namespace ls {

// Cosine-weighted direction around +Z; pdf = cos(theta) / pi.
inline Vec3 sampleCosineHemisphere(float u1, float u2) {
    const float r = std::sqrt(u1);
    const float phi = 2.0f * kPi * u2;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1.0f - u1))};
}

// Uniform direction on the unit sphere; pdf = 1 / (4 pi).
inline Vec3 sampleUniformSphere(float u1, float u2) {
    const float z = 1.0f - 2.0f * u1;
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = 2.0f * kPi * u2;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

// Uniform direction in the cone of half-angle acos(cosMax) around +Z; pdf = 1 / (2 pi (1 -
// cosMax)).
inline Vec3 sampleUniformCone(float u1, float u2, float cosMax) {
    const float z = 1.0f - u1 * (1.0f - cosMax);
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = 2.0f * kPi * u2;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

// Uniform point on the unit disc in the XY plane.
inline Vec2 sampleUniformDisc(float u1, float u2) {
    const float r = std::sqrt(u1);
    const float phi = 2.0f * kPi * u2;
    return {r * std::cos(phi), r * std::sin(phi)};
}

// Uniform barycentrics (b1, b2) on a triangle; b0 = 1 - b1 - b2.
inline Vec2 sampleUniformTriangle(float u1, float u2) {
    const float s = std::sqrt(u1);
    return {1.0f - s, u2 * s};
}

} // namespace ls
