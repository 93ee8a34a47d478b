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
