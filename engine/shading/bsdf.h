// Scattering at a surface: the lobes of the glTF metallic-roughness model as the engine implements
// them (Lambert diffuse, GGX glossy metal, perfect mirror, smooth Fresnel dielectric, solid or
// thin-walled as KHR_materials_volume says) and the
// stochastic choice between them. Directions are world-space unit vectors pointing away from the
// surface.
#pragma once

#include "accel/accel.h"
#include "shading/event.h"
#include "shading/material_eval.h"

namespace ls {

enum class Lobe : uint8_t { Diffuse, Glossy, Mirror, Dielectric };

// Metals rougher than this are glossy (GGX); smoother ones are treated as perfect mirrors.
inline constexpr float kMirrorRoughness = 0.08f;

constexpr bool isDelta(Lobe lobe) {
    return lobe == Lobe::Mirror || lobe == Lobe::Dielectric;
}

// Picks a lobe with probability transmission (dielectric), (1 - transmission) x metallic (metal)
// or the rest (diffuse). The lobe's weight equals its selection probability, so the choice needs
// no correction factor.
Lobe chooseLobe(const ShadingParams& params, float u);

struct BsdfSample {
    Vec3 wi;    // sampled direction
    Rgb weight; // f x |cos| / pdf
    Event event = Event::None;
};

// Samples the lobe for light arriving from `wo`. Returns false when the sample is absorbed (for
// example a glossy reflection below the surface).
bool sampleLobe(Lobe lobe, const ShadingParams& params, const SurfaceInteraction& si, Vec3 wo,
                float u1, float u2, float u3, BsdfSample& sample);

// The BSDF value f(wo, wi) of a non-delta lobe (per steradian, without the cosine).
Rgb evaluateLobe(Lobe lobe, const ShadingParams& params, const SurfaceInteraction& si, Vec3 wo,
                 Vec3 wi);

// Unpolarised Fresnel reflectance of a smooth dielectric; eta = n_incident / n_transmitted.
float fresnelDielectric(float cosIncident, float eta);

} // namespace ls
