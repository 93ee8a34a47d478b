// Texture lookups that turn a Material into ShadingParams; see material_eval.h.
#include "shading/material_eval.h"

namespace ls {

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
    p.emission = m.emission;
    p.doubleSided = m.doubleSided;
    if (m.baseColorTexture >= 0) {
        const auto t = scene.textures[size_t(m.baseColorTexture)].sample(si.uv);
        p.baseColor *= Rgb{t.r, t.g, t.b};
    }
    if (m.metallicRoughnessTexture >= 0) {
        const auto t = scene.textures[size_t(m.metallicRoughnessTexture)].sample(si.uv);
        p.roughness *= t.g;
        p.metallic *= t.b;
    }
    if (m.emissiveTexture >= 0 && m.isEmissive()) {
        const auto t = scene.textures[size_t(m.emissiveTexture)].sample(si.uv);
        p.emission *= Rgb{t.r, t.g, t.b};
    }
    if (m.specularTexture >= 0) {
        p.specular *= scene.textures[size_t(m.specularTexture)].sample(si.uv).a;
    }
    if (m.specularColorTexture >= 0) {
        const auto t = scene.textures[size_t(m.specularColorTexture)].sample(si.uv);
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
