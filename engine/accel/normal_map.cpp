// Normal mapping; see normal_map.h.
#include "accel/normal_map.h"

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

} // namespace ls
