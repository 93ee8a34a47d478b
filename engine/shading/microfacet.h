// The GGX (Trowbridge-Reitz) microfacet distribution, anisotropic, with the separable Smith
// masking term, in a local frame whose +Z is the (shading) normal and +X the tangent of the
// roughness alpha.x, and Heitz's visible-normal sampling (JCGT 2018).
#pragma once

#include "core/vec.h"

namespace ls {

// Metals and layers rougher than this are glossy (GGX); smoother ones are perfect mirrors.
inline constexpr float kMirrorRoughness = 0.08f;

// GGX alpha along the tangent (x) and the bitangent (y).
struct GgxAlpha {
    float x = 1, y = 1;
};

// Isotropic GGX alpha of a glTF perceptual roughness (alpha = roughness^2, kept away from zero);
// KHR_materials_anisotropy stretches it along the tangent to mix(alpha, 1, strength^2).
GgxAlpha ggxAlpha(float roughness, float anisotropy = 0);

// Normal distribution D(h) for a local unit half vector h.
float ggxD(Vec3 h, GgxAlpha alpha);

// Smith masking G1(w) of a local direction w.
float ggxG1(Vec3 w, GgxAlpha alpha);

// A normal visible from the local direction `wo` (wo.z > 0), distributed as
// G1(wo) max(0, wo.h) D(h) / wo.z.
Vec3 sampleGgxVisibleNormal(Vec3 wo, GgxAlpha alpha, float u1, float u2);

} // namespace ls
