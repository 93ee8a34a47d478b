// Lobe sampling and evaluation; see bsdf.h. GGX uses Heitz's visible-normal sampling (JCGT 2018)
// with the separable Smith masking term.
#include "shading/bsdf.h"

#include "core/sampling.h"
#include "core/units.h"

namespace ls {

namespace {

float ggxAlpha(float roughness) {
    return std::max(roughness * roughness, 1e-4f);
}

float ggxLambda(Vec3 w, float alpha) {
    const float cos2 = w.z * w.z;
    if (cos2 >= 1.0f) {
        return 0.0f;
    }
    const float tan2 = (1.0f - cos2) / std::max(cos2, 1e-12f);
    return 0.5f * (-1.0f + std::sqrt(1.0f + alpha * alpha * tan2));
}

float ggxG1(Vec3 w, float alpha) {
    return 1.0f / (1.0f + ggxLambda(w, alpha));
}

float ggxD(Vec3 h, float alpha) {
    const float a2 = alpha * alpha;
    const float d = h.z * h.z * (a2 - 1.0f) + 1.0f;
    return a2 / (kPi * d * d);
}

Rgb schlick(Rgb f0, float cosTheta) {
    const float m = std::clamp(1.0f - cosTheta, 0.0f, 1.0f);
    const float m5 = (m * m) * (m * m) * m;
    return f0 + (Rgb{1, 1, 1} - f0) * m5;
}

// Visible normal of GGX around +Z for the local direction `wo` (Heitz 2018, listing 1).
Vec3 sampleGgxVisibleNormal(Vec3 wo, float alpha, float u1, float u2) {
    const Vec3 vh = normalize(Vec3{alpha * wo.x, alpha * wo.y, wo.z});
    const float lensq = vh.x * vh.x + vh.y * vh.y;
    const Vec3 t1 = lensq > 0 ? Vec3{-vh.y, vh.x, 0} / std::sqrt(lensq) : Vec3{1, 0, 0};
    const Vec3 t2 = cross(vh, t1);
    const float r = std::sqrt(u1);
    const float phi = 2.0f * kPi * u2;
    const float p1 = r * std::cos(phi);
    const float s = 0.5f * (1.0f + vh.z);
    const float p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * r * std::sin(phi);
    const Vec3 nh = t1 * p1 + t2 * p2 + vh * std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2));
    return normalize(Vec3{alpha * nh.x, alpha * nh.y, std::max(1e-6f, nh.z)});
}

// Shading normal turned to the side of the geometric normal that `wo` is on.
Vec3 facingNormal(const SurfaceInteraction& si, Vec3 wo) {
    return dot(wo, si.geometricNormal) >= 0 ? si.shadingNormal : -si.shadingNormal;
}

bool sameSide(const SurfaceInteraction& si, Vec3 a, Vec3 b) {
    return dot(a, si.geometricNormal) * dot(b, si.geometricNormal) > 0;
}

} // namespace

Lobe chooseLobe(const ShadingParams& params, float u) {
    if (u < params.transmission) {
        return Lobe::Dielectric;
    }
    const float rest = (u - params.transmission) / std::max(1e-6f, 1.0f - params.transmission);
    if (rest < params.metallic) {
        return params.roughness < kMirrorRoughness ? Lobe::Mirror : Lobe::Glossy;
    }
    return Lobe::Diffuse;
}

float fresnelDielectric(float cosIncident, float eta) {
    cosIncident = std::clamp(cosIncident, 0.0f, 1.0f);
    const float sin2T = eta * eta * (1.0f - cosIncident * cosIncident);
    if (sin2T >= 1.0f) {
        return 1.0f;
    }
    const float cosT = std::sqrt(1.0f - sin2T);
    const float rs = (eta * cosIncident - cosT) / (eta * cosIncident + cosT);
    const float rp = (cosIncident - eta * cosT) / (cosIncident + eta * cosT);
    return 0.5f * (rs * rs + rp * rp);
}

bool sampleLobe(Lobe lobe, const ShadingParams& params, const SurfaceInteraction& si, Vec3 wo,
                float u1, float u2, float u3, BsdfSample& sample) {
    const Vec3 n = facingNormal(si, wo);
    switch (lobe) {
    case Lobe::Diffuse: {
        sample.wi = Frame(n).toWorld(sampleCosineHemisphere(u1, u2));
        sample.weight = params.baseColor;
        sample.event = Event::Diffuse;
        return sameSide(si, wo, sample.wi);
    }
    case Lobe::Mirror: {
        sample.wi = reflect(wo, n);
        sample.weight = schlick(params.baseColor, std::abs(dot(wo, n)));
        sample.event = Event::Specular;
        return sameSide(si, wo, sample.wi);
    }
    case Lobe::Glossy: {
        const Frame frame(n);
        const Vec3 woLocal = frame.toLocal(wo);
        if (woLocal.z <= 0) {
            return false;
        }
        const float alpha = ggxAlpha(params.roughness);
        const Vec3 h = sampleGgxVisibleNormal(woLocal, alpha, u1, u2);
        const Vec3 wiLocal = reflect(woLocal, h);
        if (wiLocal.z <= 0) {
            return false;
        }
        sample.wi = frame.toWorld(wiLocal);
        sample.weight = schlick(params.baseColor, dot(woLocal, h)) * ggxG1(wiLocal, alpha);
        sample.event = Event::Glossy;
        return sameSide(si, wo, sample.wi);
    }
    case Lobe::Dielectric: {
        const bool entering = dot(wo, si.geometricNormal) > 0;
        const float eta = entering ? 1.0f / params.ior : params.ior;
        const float cosI = std::abs(dot(wo, n));
        const float reflectance = fresnelDielectric(cosI, eta);
        if (u3 < reflectance) {
            sample.wi = reflect(wo, n);
            sample.weight = {1, 1, 1};
            sample.event = Event::Specular;
            return true;
        }
        if (params.thinWalled) {
            sample.wi = -wo; // a thin sheet: through and out again without bending
        } else {
            const float sin2T = eta * eta * (1.0f - cosI * cosI);
            const float cosT = std::sqrt(std::max(0.0f, 1.0f - sin2T));
            sample.wi = normalize(-wo * eta + n * (eta * cosI - cosT));
        }
        sample.weight = params.baseColor;
        sample.event = Event::Transmission;
        return true;
    }
    }
    return false;
}

Rgb evaluateLobe(Lobe lobe, const ShadingParams& params, const SurfaceInteraction& si, Vec3 wo,
                 Vec3 wi) {
    if (!sameSide(si, wo, wi)) {
        return {};
    }
    const Vec3 n = facingNormal(si, wo);
    if (lobe == Lobe::Diffuse) {
        return params.baseColor * kInvPi;
    }
    if (lobe != Lobe::Glossy) {
        return {};
    }
    const Frame frame(n);
    const Vec3 woL = frame.toLocal(wo), wiL = frame.toLocal(wi);
    if (woL.z <= 0 || wiL.z <= 0) {
        return {};
    }
    const float alpha = ggxAlpha(params.roughness);
    const Vec3 h = normalize(woL + wiL);
    const float g = ggxG1(woL, alpha) * ggxG1(wiL, alpha);
    return schlick(params.baseColor, dot(woL, h)) * (ggxD(h, alpha) * g / (4.0f * woL.z * wiL.z));
}

} // namespace ls
