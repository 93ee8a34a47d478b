// Unit conventions. glTF light quantities are photometric (cd, lx, nits); the engine works in
// radiometric units (W, W/m², W/(m²·sr)) using the luminous efficacy below, and converts back only
// for photometric read-outs (lux, cd/m²).
#pragma once

namespace ls {

// Luminous efficacy used for every photometric <-> radiometric conversion (lm/W).
inline constexpr float kLumensPerWatt = 683.0f;

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kInvPi = 1.0f / kPi;
// One degree in radians.
inline constexpr float kDegree = kPi / 180.0f;

} // namespace ls
