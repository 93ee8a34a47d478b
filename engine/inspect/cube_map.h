// Cube-map layout of probe directions: 6 faces of N x N texels in the OpenGL convention
// (faces +X, -X, +Y, -Y, +Z, -Z; texel (i, j) of a face covers u, v in [-1, 1] with i along u
// and j along v), direction <-> texel, and the exact solid angle of each texel.
#pragma once

#include "core/vec.h"

#include <cstdint>

namespace ls {

class CubeMapLayout {
public:
    static constexpr int kMinResolution = 8;
    static constexpr int kMaxResolution = 512;

    // resolution: texels per face edge, in [kMinResolution, kMaxResolution].
    explicit CubeMapLayout(int resolution);

    int resolution() const { return n_; }
    uint32_t texelCount() const { return uint32_t(6 * n_ * n_); }
    // Index = (face * N + j) * N + i.
    uint32_t texel(Vec3 direction) const;
    // Unit direction through the centre of a texel, or through (i + di, j + dj) in texel units.
    Vec3 direction(uint32_t texel, float di = 0.5f, float dj = 0.5f) const;
    // Solid angle of a texel (sr); the texels of all faces sum to 4 pi.
    float solidAngle(uint32_t texel) const;

private:
    int n_;
};

} // namespace ls
