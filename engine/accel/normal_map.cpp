// Normal mapping; see normal_map.h.
#include "accel/normal_map.h"

#include <algorithm>
#include <cmath>

namespace ls {

Vec3 mappedNormal(const Scene& scene, const Shape& shape, uint32_t triangle, float b1, float b2,
                  Vec3 shadingNormal, Vec3 geometricNormal, Vec2 uv0, Vec2 uv1) {
    const Material& m = scene.materials[shape.material];
    if (shape.tangents.empty() || !m.normalTexture.present()) {
        return shadingNormal;
    }
    const uint32_t* tri = &shape.indices[3 * size_t(triangle)];
    const Tangent& t0 = shape.tangents[tri[0]];
    const Tangent& t1 = shape.tangents[tri[1]];
    const Tangent& t2 = shape.tangents[tri[2]];
    const float b0 = 1.0f - b1 - b2;
    const Vec3 n = shadingNormal;
    const Vec3 along = t0.direction * b0 + t1.direction * b1 + t2.direction * b2;
    const Vec3 tangent = normalize(along - n * dot(n, along));
    if (!(dot(tangent, tangent) > 0.5f)) {
        return shadingNormal;
    }
    const float sign = t0.sign * b0 + t1.sign * b1 + t2.sign * b2 < 0 ? -1.0f : 1.0f;
    const Vec3 bitangent = cross(n, tangent) * sign;
    const Texture::Sample texel = sampleTexture(scene.textures, m.normalTexture, uv0, uv1);
    const Vec3 local{(2 * texel.r - 1) * m.normalScale, (2 * texel.g - 1) * m.normalScale,
                     2 * texel.b - 1};
    const Vec3 mapped = normalize(tangent * local.x + bitangent * local.y + n * local.z);
    if (!(dot(mapped, geometricNormal) > 1e-3f)) {
        return shadingNormal;
    }
    return mapped;
}

// In the frame (X, ng), X the direction `n` leans towards, a normal at angle phi from ng
// reflects wo = (Ix, Iz) to a height Ix sin 2phi + Iz cos 2phi = A cos(2phi - delta) above the
// surface, A = |(Ix, Iz)|, delta = atan2(Ix, Iz). That height is Iz > threshold at phi = 0 and
// under it at n's own angle, so the largest phi that keeps it at the threshold is the upper edge
// of the arc around 0: 2phi = delta + acos(threshold / A).
Vec3 reflectionSafeNormal(Vec3 n, Vec3 ng, Vec3 wo) {
    const float iz = dot(wo, ng);
    const float threshold = std::min(0.9f * iz, 0.01f);
    if (!(iz > 0) || dot(ng, reflect(wo, n)) >= threshold) {
        return n;
    }
    const Vec3 lean = n - ng * dot(n, ng);
    if (!(dot(lean, lean) > 1e-12f)) {
        return n;
    }
    const Vec3 x = normalize(lean);
    const float ix = dot(wo, x);
    const float a = std::sqrt(ix * ix + iz * iz);
    const float phi = 0.5f * (std::atan2(ix, iz) + std::acos(std::min(1.0f, threshold / a)));
    return normalize(ng * std::cos(phi) + x * std::sin(phi));
}

} // namespace ls
