// The layer weights of the material model (internal to shading): how much of the light each lobe
// takes for given angles, and the relative index of refraction a path sees.
#pragma once

#include "shading/bsdf.h"

namespace ls {

// n_incident / n_transmitted for a path arriving from `wo`: 1 / ior from outside and from both
// sides of a thin wall (air on both sides), ior from inside a solid transmissive volume.
float relativeEta(const ShadingParams& params, const SurfaceInteraction& si, Vec3 wo);

// Cosines of a scattering: of wo and wi to the shading normal, and of wo to the microfacet normal
// (glTF's VdotH; the shading normal itself for smooth lobes).
struct LobeAngles {
    float cosO = 1, cosI = 1, cosH = 1;
};

// The lobe's weight in the material:
//   coat          clearcoat x Fc(h)                    (Fc: Fresnel of ior 1.5)
//   metal         C x metallic x Schlick(baseColor, h)
//   specular      C x (1 - metallic) x F(h)             (F: the dielectric layer, fresnel.h)
//   diffuse       C x (1 - metallic) x (1 - transmission) x baseColor
//                   x (1 - F(o)) (1 - F(i)) / (1 - Favg)
//   transmission  (1 - clearcoat Fc(o)) x (1 - metallic) x transmission x baseColor x (1 - F(h))
// where C = (1 - clearcoat Fc(o)) (1 - clearcoat Fc(i)) is the light that passes the coat in and
// out. This is glTF's mix order, with the base seen through its layers at the macro angles in and
// out (reciprocal), and the diffuse base renormalised by the layer's diffuse Fresnel average
// Favg for the light the layer sends back down to it: a white base under a smooth layer then
// reflects all light at every angle. (glTF's own 1 - F(VdotH) would gain up to 40 % at grazing
// angles, which photon transport must not.)
Rgb lobeWeight(Lobe lobe, const ShadingParams& params, const LobeAngles& angles, float eta);

} // namespace ls
