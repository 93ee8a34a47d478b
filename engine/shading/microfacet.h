// The GGX (Trowbridge-Reitz) microfacet distribution with the separable Smith masking term, in a
// local frame whose +Z is the (shading) normal, and Heitz's visible-normal sampling (JCGT 2018).
#pragma once

#include "core/vec.h"

namespace ls {

// Metals and layers rougher than this are glossy (GGX); smoother ones are perfect mirrors.
inline constexpr float kMirrorRoughness = 0.08f;

// GGX alpha of a glTF perceptual roughness (alpha = roughness^2, kept away from zero).
float ggxAlpha(float roughness);

// Normal distribution D(h) for a local unit half vector h.
float ggxD(Vec3 h, float alpha);

// Smith masking G1(w) of a local direction w.
float ggxG1(Vec3 w, float alpha);

// A normal visible from the local direction `wo` (wo.z > 0), distributed as
// G1(wo) max(0, wo.h) D(h) / wo.z.
Vec3 sampleGgxVisibleNormal(Vec3 wo, float alpha, float u1, float u2);

} // namespace ls
