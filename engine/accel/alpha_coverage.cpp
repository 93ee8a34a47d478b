// alphaMode MASK and BLEND as an Embree filter; see alpha_coverage.h.
#include "accel/alpha_coverage.h"

#include <bit>
#include <cstdint>
#include <embree3/rtcore.h>

namespace ls {

namespace {

uint64_t mix(uint64_t h, uint64_t value) {
    // splitmix64's finaliser over the running state.
    h += value + 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
    return h ^ (h >> 31);
}

// A uniform number in [0, 1) for ray `i` of the filter call meeting its triangle.
float rayUniform(const RTCFilterFunctionNArguments* args, unsigned i) {
    RTCRayN* ray = args->ray;
    const unsigned n = args->N;
    const float values[] = {RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i),
                            RTCRayN_org_z(ray, n, i), RTCRayN_dir_x(ray, n, i),
                            RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i)};
    uint64_t h = RTCHitN_primID(args->hit, n, i);
    for (const float v : values) {
        h = mix(h, std::bit_cast<uint32_t>(v));
    }
    return static_cast<float>(h >> 40) * 0x1p-24f;
}

// Alpha of baseColorFactor times the base colour texture's (sampleTexture gives 1 without one).
float materialAlpha(const Scene& scene, const Material& m, Vec2 uv0, Vec2 uv1) {
    return m.alpha * sampleTexture(scene.textures, m.baseColorTexture, uv0, uv1).a;
}

} // namespace

bool needsAlphaFilter(const Material& material) {
    const bool textured = material.baseColorTexture.present();
    switch (material.alphaMode) {
    case AlphaMode::Mask:
        return textured || material.alpha < material.alphaCutoff;
    case AlphaMode::Blend:
        return textured || material.alpha < 1.0f;
    case AlphaMode::Opaque:
        break;
    }
    return false;
}

float surfaceAlpha(const AlphaSurface& surface, uint32_t triangle, float b1, float b2) {
    const Material& m = *surface.material;
    if (!m.baseColorTexture.present()) {
        return m.alpha; // no coordinates to interpolate on every candidate hit
    }
    // Only the set the texture reads (the other one is not looked at).
    const Vec2 uv = surface.shape->texCoord(m.baseColorTexture.texCoord, triangle, b1, b2);
    return materialAlpha(*surface.scene, m, uv, uv);
}

float presentShare(const Scene& scene, const Shape& shape, uint32_t triangle, float b1, float b2) {
    const Material& m = scene.materials[shape.material];
    if (!needsAlphaFilter(m)) {
        return 1.0f;
    }
    const float alpha = surfaceAlpha({&scene, &shape, &m}, triangle, b1, b2);
    return m.alphaMode == AlphaMode::Mask ? (alpha >= m.alphaCutoff ? 1.0f : 0.0f) : alpha;
}

float blendCoverage(const Scene& scene, const SurfaceInteraction& si) {
    const Material& m = scene.materials[si.material];
    return m.alphaMode == AlphaMode::Blend ? materialAlpha(scene, m, si.uv, si.uv1) : 1.0f;
}

void alphaFilter(const RTCFilterFunctionNArguments* args) {
    const auto& surface = *static_cast<const AlphaSurface*>(args->geometryUserPtr);
    const Material& m = *surface.material;
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) {
            continue;
        }
        const uint32_t triangle = RTCHitN_primID(args->hit, args->N, i);
        const float alpha = surfaceAlpha(surface, triangle, RTCHitN_u(args->hit, args->N, i),
                                         RTCHitN_v(args->hit, args->N, i));
        const bool present =
            m.alphaMode == AlphaMode::Mask ? alpha >= m.alphaCutoff : rayUniform(args, i) < alpha;
        if (!present) {
            args->valid[i] = 0;
        }
    }
}

} // namespace ls
