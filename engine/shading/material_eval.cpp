// Texture lookups that turn a Material into ShadingParams; see material_eval.h.
#include "shading/material_eval.h"

namespace ls {

namespace {

// Unit tangent of the triangle along increasing u (dp/du, in the plane of `n`): the tangent glTF
// derives from the texture coordinates when a mesh has none; any tangent without coordinates.
Vec3 uvTangent(const Scene& scene, const SurfaceInteraction& si, Vec3 n) {
    const Shape& shape = scene.shapes[si.shape];
    if (!shape.uvs.empty()) {
        const uint32_t* t = &shape.indices[3 * size_t(si.triangle)];
        const Vec3 e1 = shape.positions[t[1]] - shape.positions[t[0]];
        const Vec3 e2 = shape.positions[t[2]] - shape.positions[t[0]];
        const Vec2 uv0 = shape.uvs[t[0]], uv1 = shape.uvs[t[1]], uv2 = shape.uvs[t[2]];
        const float du1 = uv1.x - uv0.x, dv1 = uv1.y - uv0.y;
        const float du2 = uv2.x - uv0.x, dv2 = uv2.y - uv0.y;
        const float det = du1 * dv2 - du2 * dv1;
        if (std::abs(det) > 1e-12f) {
            const Vec3 dpdu = (e1 * dv2 - e2 * dv1) / det;
            const Vec3 inPlane = dpdu - n * dot(n, dpdu);
            if (length(inPlane) > 1e-6f * length(dpdu)) {
                return normalize(inPlane);
            }
        }
    }
    return Frame(n).t;
}

} // namespace

ShadingParams evaluateMaterial(const Scene& scene, const SurfaceInteraction& si) {
    const Material& m = scene.materials[si.material];
    ShadingParams p;
    p.baseColor = m.baseColor;
    p.metallic = m.metallic;
    p.roughness = m.roughness;
    p.transmission = m.transmission;
    p.ior = m.ior;
    p.thinWalled = m.thinWalled;
    p.attenuation = m.attenuation;
    p.specular = m.specular;
    p.specularColor = m.specularColor;
    p.clearcoat = m.clearcoat;
    p.clearcoatRoughness = m.clearcoatRoughness;
    p.anisotropy = m.anisotropyStrength;
    if (p.anisotropy > 0 && si.shape != kNoId) {
        const Vec3 t = uvTangent(scene, si, si.shadingNormal);
        const Vec3 b = cross(si.shadingNormal, t);
        p.anisotropyDirection =
            t * std::cos(m.anisotropyRotation) + b * std::sin(m.anisotropyRotation);
    }
    p.emission = m.emission;
    p.doubleSided = m.doubleSided;
    if (m.baseColorTexture.present()) {
        const auto t = sampleTexture(scene.textures, m.baseColorTexture, si.uv, si.uv1);
        p.baseColor *= Rgb{t.r, t.g, t.b};
    }
    if (m.metallicRoughnessTexture.present()) {
        const auto t = sampleTexture(scene.textures, m.metallicRoughnessTexture, si.uv, si.uv1);
        p.roughness *= t.g;
        p.metallic *= t.b;
    }
    if (m.emissiveTexture.present() && m.isEmissive()) {
        const auto t = sampleTexture(scene.textures, m.emissiveTexture, si.uv, si.uv1);
        p.emission *= Rgb{t.r, t.g, t.b};
    }
    if (m.specularTexture.present()) {
        p.specular *= sampleTexture(scene.textures, m.specularTexture, si.uv, si.uv1).a;
    }
    if (m.specularColorTexture.present()) {
        const auto t = sampleTexture(scene.textures, m.specularColorTexture, si.uv, si.uv1);
        p.specularColor *= Rgb{t.r, t.g, t.b};
    }
    p.baseColor = min(max(p.baseColor, Rgb{}), Rgb{1, 1, 1});
    p.metallic = std::clamp(p.metallic, 0.0f, 1.0f);
    p.roughness = std::clamp(p.roughness, 0.0f, 1.0f);
    p.transmission = std::clamp(p.transmission, 0.0f, 1.0f);
    return p;
}

Rgb emittedRadiance(const ShadingParams& params, const SurfaceInteraction& si, Vec3 wo) {
    if (!params.doubleSided && dot(wo, si.geometricNormal) <= 0) {
        return {};
    }
    return params.emission;
}

} // namespace ls
