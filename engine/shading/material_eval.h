// Material parameters at one surface point: the glTF factors multiplied by their textures.
#pragma once

#include "accel/accel.h"

namespace ls {

struct ShadingParams {
    Rgb baseColor{1, 1, 1};
    float metallic = 0;
    float roughness = 1;
    float transmission = 0;
    float ior = 1.5f;
    bool thinWalled = true;
    float specular = 1;         // KHR_materials_specular: strength of the dielectric layer
    Rgb specularColor{1, 1, 1}; // and the tint of its normal-incidence reflectance
    float clearcoat = 0;        // KHR_materials_clearcoat: weight of the coat (ior 1.5)
    float clearcoatRoughness = 0;
    float anisotropy = 0;              // KHR_materials_anisotropy strength
    Vec3 anisotropyDirection{1, 0, 0}; // world-space direction of the stretched roughness
    Rgb attenuation{0, 0, 0}; // KHR_materials_volume absorption coefficient (1/m) inside a solid
    Rgb emission{0, 0, 0};    // nits (glTF units), front side only unless doubleSided
    bool doubleSided = false;
};

ShadingParams evaluateMaterial(const Scene& scene, const SurfaceInteraction& si);

// Emitted radiance leaving the surface towards `wo` (unit, pointing away from the surface), in
// glTF units (nits).
Rgb emittedRadiance(const ShadingParams& params, const SurfaceInteraction& si, Vec3 wo);

} // namespace ls
