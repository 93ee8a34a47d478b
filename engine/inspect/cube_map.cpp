// Cube-map texel geometry; see cube_map.h.
#include "inspect/cube_map.h"

#include <stdexcept>
#include <string>

namespace ls {

namespace {

// Solid angle of the face region [0, x] x [0, y] at distance 1 (Girard's theorem form).
double cornerArea(double x, double y) {
    return std::atan2(x * y, std::sqrt(x * x + y * y + 1));
}

} // namespace

CubeMapLayout::CubeMapLayout(int resolution) : n_(resolution) {
    if (resolution < kMinResolution || resolution > kMaxResolution) {
        throw std::invalid_argument("cube map resolution " + std::to_string(resolution) +
                                    " is outside [" + std::to_string(kMinResolution) + ", " +
                                    std::to_string(kMaxResolution) + "]");
    }
}

uint32_t CubeMapLayout::texel(Vec3 d) const {
    const float ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
    int face;
    float sc, tc, ma;
    if (ax >= ay && ax >= az) {
        face = d.x >= 0 ? 0 : 1;
        sc = d.x >= 0 ? -d.z : d.z, tc = -d.y, ma = ax;
    } else if (ay >= az) {
        face = d.y >= 0 ? 2 : 3;
        sc = d.x, tc = d.y >= 0 ? d.z : -d.z, ma = ay;
    } else {
        face = d.z >= 0 ? 4 : 5;
        sc = d.z >= 0 ? d.x : -d.x, tc = -d.y, ma = az;
    }
    const float u = sc / ma, v = tc / ma;
    const int i = std::clamp(int((u + 1) * 0.5f * float(n_)), 0, n_ - 1);
    const int j = std::clamp(int((v + 1) * 0.5f * float(n_)), 0, n_ - 1);
    return uint32_t((face * n_ + j) * n_ + i);
}

Vec3 CubeMapLayout::direction(uint32_t texel, float di, float dj) const {
    const int i = int(texel % uint32_t(n_)), j = int((texel / uint32_t(n_)) % uint32_t(n_));
    const int face = int(texel / uint32_t(n_ * n_));
    const float u = 2.0f * (float(i) + di) / float(n_) - 1.0f;
    const float v = 2.0f * (float(j) + dj) / float(n_) - 1.0f;
    switch (face) {
    case 0:
        return normalize(Vec3{1, -v, -u});
    case 1:
        return normalize(Vec3{-1, -v, u});
    case 2:
        return normalize(Vec3{u, 1, v});
    case 3:
        return normalize(Vec3{u, -1, -v});
    case 4:
        return normalize(Vec3{u, -v, 1});
    default:
        return normalize(Vec3{-u, -v, -1});
    }
}

float CubeMapLayout::solidAngle(uint32_t texel) const {
    const int i = int(texel % uint32_t(n_)), j = int((texel / uint32_t(n_)) % uint32_t(n_));
    const double step = 2.0 / n_;
    const double u0 = -1 + i * step, u1 = u0 + step, v0 = -1 + j * step, v1 = v0 + step;
    return static_cast<float>(cornerArea(u0, v0) - cornerArea(u0, v1) - cornerArea(u1, v0) +
                              cornerArea(u1, v1));
}

} // namespace ls
