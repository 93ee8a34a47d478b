// GGX evaluation and sampling; see microfacet.h.
#include "shading/microfacet.h"

#include "core/units.h"

namespace ls {

namespace {

float ggxLambda(Vec3 w, GgxAlpha alpha) {
    const float cos2 = w.z * w.z;
    if (cos2 >= 1.0f) {
        return 0.0f;
    }
    const float tan2Alpha2 =
        (alpha.x * alpha.x * w.x * w.x + alpha.y * alpha.y * w.y * w.y) / std::max(cos2, 1e-12f);
    return 0.5f * (-1.0f + std::sqrt(1.0f + tan2Alpha2));
}

} // namespace

GgxAlpha ggxAlpha(float roughness, float anisotropy) {
    const float alpha = std::max(roughness * roughness, 1e-4f);
    return {alpha + (1.0f - alpha) * anisotropy * anisotropy, alpha};
}

float ggxD(Vec3 h, GgxAlpha alpha) {
    const float x = h.x / alpha.x, y = h.y / alpha.y;
    const float d = x * x + y * y + h.z * h.z;
    return 1.0f / (kPi * alpha.x * alpha.y * d * d);
}

float ggxG1(Vec3 w, GgxAlpha alpha) {
    return 1.0f / (1.0f + ggxLambda(w, alpha));
}

// Heitz 2018, listing 1.
Vec3 sampleGgxVisibleNormal(Vec3 wo, GgxAlpha alpha, float u1, float u2) {
    const Vec3 vh = normalize(Vec3{alpha.x * wo.x, alpha.y * wo.y, wo.z});
    const float lensq = vh.x * vh.x + vh.y * vh.y;
    const Vec3 t1 = lensq > 0 ? Vec3{-vh.y, vh.x, 0} / std::sqrt(lensq) : Vec3{1, 0, 0};
    const Vec3 t2 = cross(vh, t1);
    const float r = std::sqrt(u1);
    const float phi = 2.0f * kPi * u2;
    const float p1 = r * std::cos(phi);
    const float s = 0.5f * (1.0f + vh.z);
    const float p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * r * std::sin(phi);
    const Vec3 nh = t1 * p1 + t2 * p2 + vh * std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2));
    return normalize(Vec3{alpha.x * nh.x, alpha.y * nh.y, std::max(1e-6f, nh.z)});
}

} // namespace ls
