// Lobe sampling and evaluation; see bsdf.h. Microfacet lobes sample Heitz's visible normals, so
// a reflection's weight is its layer weight x G1(wi) (and likewise for rough refraction).
#include "shading/bsdf.h"

#include "core/sampling.h"
#include "core/units.h"
#include "shading/bump_shadowing.h"
#include "shading/layers.h"

namespace ls {

namespace {

// Shading normal turned to the side of the geometric normal that `wo` is on.
Vec3 facingNormal(const SurfaceInteraction& si, Vec3 wo) {
    return dot(wo, si.geometricNormal) >= 0 ? si.shadingNormal : -si.shadingNormal;
}

bool sameSide(const SurfaceInteraction& si, Vec3 a, Vec3 b) {
    return dot(a, si.geometricNormal) * dot(b, si.geometricNormal) > 0;
}

float lobeRoughness(Lobe lobe, const ShadingParams& params) {
    return lobe == Lobe::Coat ? params.clearcoatRoughness : params.roughness;
}

bool isSmooth(Lobe lobe, const ShadingParams& params) {
    return lobeRoughness(lobe, params) < kMirrorRoughness &&
           (lobe == Lobe::Coat || params.anisotropy == 0);
}

// GGX alpha of a lobe: the coat's own roughness, or the material's with its anisotropy.
GgxAlpha lobeAlpha(Lobe lobe, const ShadingParams& params) {
    return lobe == Lobe::Coat ? ggxAlpha(params.clearcoatRoughness)
                              : ggxAlpha(params.roughness, params.anisotropy);
}

// The microfacet frame around the facing shading normal `n`, its tangent along the anisotropy
// direction (the coat is isotropic).
Frame lobeFrame(Lobe lobe, const ShadingParams& params, Vec3 n) {
    Frame frame(n);
    if (params.anisotropy > 0 && lobe != Lobe::Coat) {
        const Vec3 t = params.anisotropyDirection - n * dot(n, params.anisotropyDirection);
        const float len = length(t);
        if (len > 1e-6f) {
            frame.t = t / len;
            frame.b = cross(n, frame.t);
        }
    }
    return frame;
}

// Veach's adjoint BSDF factor for shading normals (thesis, eq. 5.17), which makes photons that
// scatter with the shading normal's cosines carry the power that camera paths expect.
float adjointShadingFactor(const SurfaceInteraction& si, Vec3 wo, Vec3 wi) {
    const float den = std::abs(dot(wo, si.geometricNormal)) * std::abs(dot(wi, si.shadingNormal));
    return den > 0
               ? std::abs(dot(wo, si.shadingNormal)) * std::abs(dot(wi, si.geometricNormal)) / den
               : 0.0f;
}

// Snell refraction of `wo` (pointing away, on the side of `n`) through a surface of relative
// index eta = n_incident / n_transmitted; false on total internal reflection.
bool refract(Vec3 wo, Vec3 n, float eta, Vec3& wi) {
    const float cosI = dot(wo, n);
    const float sin2T = eta * eta * std::max(0.0f, 1.0f - cosI * cosI);
    if (sin2T >= 1.0f) {
        return false;
    }
    const float cosT = std::sqrt(1.0f - sin2T);
    wi = normalize(-wo * eta + n * (eta * cosI - cosT));
    return true;
}

// Lambert base: cosine sampled around the shading normal for camera paths, where a direction
// below the geometric surface is turned to -wi (which keeps the pdf |wi.ns| / pi over the whole
// geometric hemisphere, so f |wi.ns| / pdf is the weight exactly); photons sample around the
// geometric normal, where the adjoint factor leaves |wo.ns| / |wo.ng|. On a normal map, the
// light's direction (a photon's wo, a camera path's wi) is shadowed by bumpShadowing.
bool sampleDiffuse(const LobeChoice& choice, const ShadingParams& params,
                   const SurfaceInteraction& si, Vec3 wo, float u1, float u2, Transport transport,
                   BsdfSample& sample) {
    const Vec3 local = sampleCosineHemisphere(u1, u2);
    float shadingFactor = 1.0f;
    if (transport == Transport::Importance) {
        const Vec3 ng = dot(wo, si.geometricNormal) >= 0 ? si.geometricNormal : -si.geometricNormal;
        sample.wi = Frame(ng).toWorld(local);
        const float cosG = std::abs(dot(wo, ng));
        shadingFactor = cosG > 0 ? std::abs(dot(wo, si.shadingNormal)) / cosG : 0.0f;
        shadingFactor *= bumpShadowing(si, wo);
    } else {
        sample.wi = Frame(facingNormal(si, wo)).toWorld(local);
        if (!sameSide(si, wo, sample.wi)) {
            sample.wi = -sample.wi;
        }
        shadingFactor = bumpShadowing(si, sample.wi);
    }
    const LobeAngles angles{std::abs(dot(wo, si.shadingNormal)),
                            std::abs(dot(sample.wi, si.shadingNormal))};
    sample.weight = lobeWeight(Lobe::Diffuse, params, angles, relativeEta(params, si, wo)) *
                    (shadingFactor / choice.probability);
    return sameSide(si, wo, sample.wi);
}

// Metal, dielectric layer or coat: mirror or GGX reflection.
bool sampleReflection(const LobeChoice& choice, const ShadingParams& params,
                      const SurfaceInteraction& si, Vec3 wo, float u1, float u2,
                      BsdfSample& sample) {
    const Vec3 n = facingNormal(si, wo);
    const float eta = relativeEta(params, si, wo);
    if (isSmooth(choice.lobe, params)) {
        sample.wi = reflect(wo, n);
        const float c = std::abs(dot(wo, n));
        sample.weight = lobeWeight(choice.lobe, params, {c, c, c}, eta) / choice.probability;
        return sameSide(si, wo, sample.wi);
    }
    const Frame frame = lobeFrame(choice.lobe, params, n);
    const Vec3 woLocal = frame.toLocal(wo);
    if (woLocal.z <= 0) {
        return false;
    }
    const GgxAlpha alpha = lobeAlpha(choice.lobe, params);
    const Vec3 h = sampleGgxVisibleNormal(woLocal, alpha, u1, u2);
    const Vec3 wiLocal = reflect(woLocal, h);
    if (wiLocal.z <= 0) {
        return false;
    }
    sample.wi = frame.toWorld(wiLocal);
    sample.weight = lobeWeight(choice.lobe, params, {woLocal.z, wiLocal.z, dot(woLocal, h)}, eta) *
                    (ggxG1(wiLocal, alpha) / choice.probability);
    return sameSide(si, wo, sample.wi);
}

// Refraction by Snell's law at the (micro)normal, or straight through a thin wall (which a rough
// wall blurs: the microfacet reflection mirrored to the far side). Radiance refracted into a
// medium of other index scales by eta^2 (pbrt-v4's Radiance mode).
bool sampleTransmission(const LobeChoice& choice, const ShadingParams& params,
                        const SurfaceInteraction& si, Vec3 wo, float u1, float u2,
                        Transport transport, BsdfSample& sample) {
    const Vec3 n = facingNormal(si, wo);
    const float eta = relativeEta(params, si, wo);
    float cosH = std::abs(dot(wo, n));
    float masking = 1.0f;
    if (isSmooth(Lobe::Transmission, params)) {
        if (params.thinWalled) {
            sample.wi = -wo;
        } else if (!refract(wo, n, eta, sample.wi)) {
            return false;
        }
    } else {
        const Frame frame = lobeFrame(Lobe::Transmission, params, n);
        const Vec3 woLocal = frame.toLocal(wo);
        if (woLocal.z <= 0) {
            return false;
        }
        const GgxAlpha alpha = lobeAlpha(Lobe::Transmission, params);
        const Vec3 h = sampleGgxVisibleNormal(woLocal, alpha, u1, u2);
        Vec3 wiLocal = reflect(woLocal, h);
        if (params.thinWalled) {
            wiLocal.z = -wiLocal.z;
        } else if (!refract(woLocal, h, eta, wiLocal)) {
            return false;
        }
        if (wiLocal.z >= 0) {
            return false;
        }
        cosH = dot(woLocal, h);
        masking = ggxG1(-wiLocal, alpha);
        sample.wi = frame.toWorld(wiLocal);
    }
    const float radianceScale =
        transport == Transport::Radiance && !params.thinWalled ? eta * eta : 1.0f;
    sample.weight = lobeWeight(Lobe::Transmission, params, {std::abs(dot(wo, n)), 1, cosH}, eta) *
                    (masking * radianceScale / choice.probability);
    return !sameSide(si, wo, sample.wi);
}

} // namespace

Event lobeEvent(Lobe lobe, const ShadingParams& params) {
    switch (lobe) {
    case Lobe::Diffuse:
        return Event::Diffuse;
    case Lobe::Transmission:
        return Event::Transmission;
    default:
        return isSmooth(lobe, params) ? Event::Specular : Event::Glossy;
    }
}

bool gathersPhotons(Lobe lobe, const ShadingParams& params) {
    return lobe == Lobe::Diffuse || (lobe != Lobe::Transmission && !isSmooth(lobe, params));
}

bool isConstantLobe(Lobe lobe, const ShadingParams& params) {
    return lobe == Lobe::Diffuse && params.clearcoat == 0 &&
           (params.specular == 0 || params.ior == 1.0f);
}

bool sampleLobe(const LobeChoice& choice, const ShadingParams& params, const SurfaceInteraction& si,
                Vec3 wo, float u1, float u2, Transport transport, BsdfSample& sample) {
    sample.event = lobeEvent(choice.lobe, params);
    if (choice.lobe == Lobe::Diffuse) {
        return sampleDiffuse(choice, params, si, wo, u1, u2, transport, sample);
    }
    const bool scattered =
        choice.lobe == Lobe::Transmission
            ? sampleTransmission(choice, params, si, wo, u1, u2, transport, sample)
            : sampleReflection(choice, params, si, wo, u1, u2, sample);
    if (scattered && transport == Transport::Importance) {
        sample.weight *= adjointShadingFactor(si, wo, sample.wi);
    }
    return scattered;
}

Rgb evaluateLobe(const LobeChoice& choice, const ShadingParams& params,
                 const SurfaceInteraction& si, Vec3 wo, Vec3 wi) {
    if (!sameSide(si, wo, wi) || choice.lobe == Lobe::Transmission) {
        return {};
    }
    const float eta = relativeEta(params, si, wo);
    if (choice.lobe == Lobe::Diffuse) {
        const LobeAngles angles{std::abs(dot(wo, si.shadingNormal)),
                                std::abs(dot(wi, si.shadingNormal))};
        return lobeWeight(Lobe::Diffuse, params, angles, eta) * (kInvPi / choice.probability);
    }
    if (isSmooth(choice.lobe, params)) {
        return {};
    }
    const Frame frame = lobeFrame(choice.lobe, params, facingNormal(si, wo));
    const Vec3 woL = frame.toLocal(wo), wiL = frame.toLocal(wi);
    if (woL.z <= 0 || wiL.z <= 0) {
        return {};
    }
    const GgxAlpha alpha = lobeAlpha(choice.lobe, params);
    const Vec3 h = normalize(woL + wiL);
    const float g = ggxG1(woL, alpha) * ggxG1(wiL, alpha);
    return lobeWeight(choice.lobe, params, {woL.z, wiL.z, dot(woL, h)}, eta) *
           (ggxD(h, alpha) * g / (4.0f * woL.z * wiL.z * choice.probability));
}

Rgb mediumAfter(const BsdfSample& sample, const ShadingParams& params, const SurfaceInteraction& si,
                Rgb current) {
    if (sample.event != Event::Transmission || params.thinWalled) {
        return current;
    }
    return dot(sample.wi, si.geometricNormal) < 0 ? params.attenuation : Rgb{};
}

Rgb transmittance(Rgb sigma, float distance) {
    if (maxComponent(sigma) <= 0) {
        return {1, 1, 1};
    }
    return {std::exp(-sigma.x * distance), std::exp(-sigma.y * distance),
            std::exp(-sigma.z * distance)};
}

} // namespace ls
