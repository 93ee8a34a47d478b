// Four-wide float and int lanes (GCC's and Clang's vector types) for the loops that test several
// photons, segments or particles at once: the types, an unaligned load, |x| and a mask test.
#pragma once

#include <cstdint>
#include <cstring>

namespace ls::lanes {

inline constexpr unsigned kLanes = 4;
using Floats = float __attribute__((vector_size(kLanes * sizeof(float))));
using Ints = int32_t __attribute__((vector_size(kLanes * sizeof(int32_t))));

// kLanes consecutive floats from v (no alignment needed).
inline Floats load(const float* v) {
    Floats f;
    std::memcpy(&f, v, sizeof f);
    return f;
}

// |f| in each lane (the sign bit cleared).
inline Floats abs(Floats f) {
    return (Floats)((Ints)f & (Ints{} + 0x7fffffff));
}

// Whether any lane of a comparison mask is set.
inline bool any(Ints mask) {
    uint64_t halves[2];
    std::memcpy(halves, &mask, sizeof halves);
    return (halves[0] | halves[1]) != 0;
}

} // namespace ls::lanes
