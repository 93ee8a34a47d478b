// Layer weights and the lobe choice; see layers.h and bsdf.h.
#include "shading/layers.h"

namespace ls {

namespace {

inline constexpr float kCoatEta = 1.0f / 1.5f; // KHR_materials_clearcoat: a coat of ior 1.5

// Largest probability given to a layer over a base that is still seen through it (a coat, or
// the dielectric layer over diffuse), so the base keeps a share where the layer's Fresnel tends
// to one at grazing angles and its weight over probability stays bounded.
inline constexpr float kMaxLayerProbability = 0.9f;

// Share of the light the coat reflects at cosine `c`; zero seen from inside a solid (the coat is
// on its outer surface).
float coatShare(const ShadingParams& p, float c, float eta) {
    return p.clearcoat > 0 && eta < 1.0f ? p.clearcoat * fresnelDielectric(c, kCoatEta) : 0.0f;
}

Rgb layerFresnel(const ShadingParams& p, float c, float eta) {
    return p.specular > 0 ? fresnelSpecularLayer(c, eta, p.ior, p.specular, p.specularColor)
                          : Rgb{};
}

// (1 - F(o)) (1 - F(i)) / (1 - Favg) per channel: the diffuse base seen through the layer.
Rgb throughLayerTwice(const ShadingParams& p, const LobeAngles& a, float eta) {
    if (p.specular <= 0) {
        return {1, 1, 1};
    }
    const Rgb one{1, 1, 1};
    const Rgb average = fresnelSpecularLayerAverage(eta, p.ior, p.specular, p.specularColor);
    const Rgb through = (one - layerFresnel(p, a.cosO, eta)) * (one - layerFresnel(p, a.cosI, eta));
    return {through.x / std::max(1e-6f, 1 - average.x), through.y / std::max(1e-6f, 1 - average.y),
            through.z / std::max(1e-6f, 1 - average.z)};
}

} // namespace

float relativeEta(const ShadingParams& params, const SurfaceInteraction& si, Vec3 wo) {
    const bool inside =
        !params.thinWalled && params.transmission > 0 && dot(wo, si.geometricNormal) < 0;
    return inside ? params.ior : 1.0f / params.ior;
}

Rgb lobeWeight(Lobe lobe, const ShadingParams& params, const LobeAngles& angles, float eta) {
    if (lobe == Lobe::Diffuse && params.clearcoat == 0 && params.specular <= 0) {
        return params.baseColor * ((1 - params.metallic) * (1 - params.transmission)); // Lambert
    }
    const float coatO = coatShare(params, angles.cosO, eta);
    if (lobe == Lobe::Coat) {
        const float coat = coatShare(params, angles.cosH, eta);
        return {coat, coat, coat};
    }
    if (lobe == Lobe::Transmission) {
        const float share = (1 - coatO) * (1 - params.metallic) * params.transmission *
                            (1 - maxComponent(layerFresnel(params, angles.cosH, eta)));
        return params.baseColor * share;
    }
    const float coat = (1 - coatO) * (1 - coatShare(params, angles.cosI, eta));
    switch (lobe) {
    case Lobe::Metal:
        return fresnelSchlick(params.baseColor, angles.cosH) * (coat * params.metallic);
    case Lobe::Specular:
        return layerFresnel(params, angles.cosH, eta) * (coat * (1 - params.metallic));
    default: // Lobe::Diffuse
        return params.baseColor * throughLayerTwice(params, angles, eta) *
               (coat * (1 - params.metallic) * (1 - params.transmission));
    }
}

LobeChoice chooseLobe(const ShadingParams& params, const SurfaceInteraction& si, Vec3 wo, float u) {
    if (params.clearcoat == 0 && params.specular <= 0 && params.metallic == 0 &&
        params.transmission == 0) {
        return {Lobe::Diffuse, 1}; // Lambert
    }
    const float eta = relativeEta(params, si, wo);
    const float cosO = std::abs(dot(wo, si.shadingNormal));
    // Probabilities follow the weights for wo, with the layers capped (kMaxLayerProbability);
    // transmission keeps its exact share so that glass beyond the critical angle always
    // reflects.
    const float coat = std::min(coatShare(params, cosO, eta), kMaxLayerProbability);
    const float metal = (1 - coat) * params.metallic;
    const float dielectric = (1 - coat) * (1 - params.metallic);
    const float fresnel = dielectric > 0 ? maxComponent(layerFresnel(params, cosO, eta)) : 0.0f;
    const float transmission = dielectric * (1 - fresnel) * params.transmission;
    const float diffuse =
        dielectric * std::max(1 - fresnel, 1 - kMaxLayerProbability) * (1 - params.transmission);
    const float specular = std::max(0.0f, dielectric - transmission - diffuse);
    const std::pair<Lobe, float> lobes[] = {{Lobe::Coat, coat},
                                            {Lobe::Metal, metal},
                                            {Lobe::Specular, specular},
                                            {Lobe::Transmission, transmission},
                                            {Lobe::Diffuse, diffuse}};
    float cumulative = 0;
    LobeChoice last;
    for (const auto& [lobe, probability] : lobes) {
        if (probability <= 0) {
            continue;
        }
        last = {lobe, probability};
        cumulative += probability;
        if (u < cumulative) {
            break;
        }
    }
    return last;
}

} // namespace ls
