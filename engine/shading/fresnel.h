// Fresnel reflectances of the glTF material model: the exact unpolarised dielectric formula,
// Schlick's conductor approximation (glTF's metal), and the dielectric specular layer as
// KHR_materials_specular scales it.
#pragma once

#include "core/vec.h"

namespace ls {

// Unpolarised Fresnel reflectance of a smooth dielectric; eta = n_incident / n_transmitted. One
// beyond the critical angle (total internal reflection).
float fresnelDielectric(float cosIncident, float eta);

// Schlick's approximation with normal-incidence reflectance f0 (glTF's conductor_fresnel).
Rgb fresnelSchlick(Rgb f0, float cosTheta);

// Reflectance of the dielectric specular layer of a material of index of refraction `ior`, seen
// with relative index `eta` (n_incident / n_transmitted) at cosine `cosTheta` to the (micro)normal.
// KHR_materials_specular sets its normal-incidence value to min(F0 x specularColor, 1) x specular
// and its grazing value to specular; between the two it follows the exact Fresnel curve
// (rescaled), so without the extension it is fresnelDielectric exactly, total internal
// reflection included.
Rgb fresnelSpecularLayer(float cosTheta, float eta, float ior, float specular, Rgb specularColor);

// Cosine-weighted hemispherical average of fresnelDielectric for relative index eta (the diffuse
// Fresnel reflectance: 0.092 for air to glass, 0.596 from inside glass), tabulated for
// 1/4 <= eta <= 4.
float fresnelDiffuseAverage(float eta);

// The same average of fresnelSpecularLayer.
Rgb fresnelSpecularLayerAverage(float eta, float ior, float specular, Rgb specularColor);

} // namespace ls
