// Scattering at a surface: the glTF metallic-roughness BRDF (specification appendix B) with
// KHR_materials_transmission, _ior, _specular, _clearcoat, _anisotropy and _volume, as lobes chosen
// stochastically:
//   coat over mix(dielectric layer over mix(diffuse, transmission, transmission), metal, metallic)
// Metal, dielectric layer and coat reflect by GGX (perfect mirrors below kMirrorRoughness); the
// transmission refracts by Snell (rough: a GGX BTDF), or passes straight through a thin wall.
// Directions are world-space unit vectors pointing away from the surface. `wo` is the direction
// the path arrived from: towards the camera for camera paths, towards the light for photons.
#pragma once

#include "accel/accel.h"
#include "shading/event.h"
#include "shading/fresnel.h"
#include "shading/material_eval.h"
#include "shading/microfacet.h"

namespace ls {

enum class Lobe : uint8_t { Diffuse, Metal, Specular, Coat, Transmission };

// What a path carries through the surface, as pbrt-v4's TransportMode: camera paths carry
// radiance (refraction scales it by 1/eta^2), photons carry power (and Veach's adjoint factor for
// shading normals).
enum class Transport : uint8_t { Radiance, Importance };

// A lobe picked for `wo` and the probability it was picked with. Sampling and evaluation divide
// by the probability, so their results estimate the whole BSDF.
struct LobeChoice {
    Lobe lobe = Lobe::Diffuse;
    float probability = 1;
};

// Picks a lobe by the layer weights of the material for `wo`: the coat by its Fresnel (ior 1.5),
// then metallic, then the dielectric layer by its Fresnel, then transmission against diffuse.
LobeChoice chooseLobe(const ShadingParams& params, const SurfaceInteraction& si, Vec3 wo, float u);

// The path-notation event of a lobe: D, G (rough reflection), S (smooth reflection) or T.
Event lobeEvent(Lobe lobe, const ShadingParams& params);

// Whether a camera path ends on this lobe and gathers photons there (diffuse and glossy
// reflection) rather than sampling it and going on (mirrors and all transmission).
bool gathersPhotons(Lobe lobe, const ShadingParams& params);

// Whether evaluateLobe is the same for every pair of directions on one side (a Lambert base with
// no layer over it), so a gather can apply it once to the summed flux.
bool isConstantLobe(Lobe lobe, const ShadingParams& params);

struct BsdfSample {
    Vec3 wi;    // sampled direction
    Rgb weight; // f x |cos(wi, shading normal)| / (pdf x choice probability), x the transport
                // factors
    Event event = Event::None;
};

// Samples the chosen lobe for a path arriving from `wo`. Returns false when the sample is absorbed
// (for example a glossy reflection below the surface); sample.event is set either way.
bool sampleLobe(const LobeChoice& choice, const ShadingParams& params, const SurfaceInteraction& si,
                Vec3 wo, float u1, float u2, Transport transport, BsdfSample& sample);

// The absorption coefficient (KHR_materials_volume) of the medium the sampled direction travels
// through: the material's own once a path refracts into a solid, zero once it refracts out, and
// `current` after a reflection or a thin wall.
Rgb mediumAfter(const BsdfSample& sample, const ShadingParams& params, const SurfaceInteraction& si,
                Rgb current);

// Beer-Lambert transmittance exp(-sigma d) of `distance` through a medium of coefficient sigma.
Rgb transmittance(Rgb sigma, float distance);

// The chosen reflection lobe's share of f(wo, wi) (per steradian, without the cosine) over its
// choice probability; zero for transmission and for the delta lobes.
Rgb evaluateLobe(const LobeChoice& choice, const ShadingParams& params,
                 const SurfaceInteraction& si, Vec3 wo, Vec3 wi);

} // namespace ls
