// glTF alphaMode at ray hits, as an Embree intersection filter so that every ray query (photons,
// camera paths, particles) sees the same surfaces. MASK: a hit where the alpha (baseColorFactor's
// A times the base colour texture's A) is below alphaCutoff is no hit. BLEND: a hit is kept with
// probability alpha, so 1 - alpha of the light passes straight through, unrefracted. The random
// number is a hash of the ray and the triangle: rays differ from photon to photon and from pass to
// pass, and one ray meets each triangle with one decision however often Embree reports it.
#pragma once

#include "accel/accel.h"
#include "scene/scene.h"

struct RTCFilterFunctionNArguments; // embree3/rtcore_geometry.h

namespace ls {

// What the filter needs of one shape; Embree's geometry user data.
struct AlphaSurface {
    const Scene* scene = nullptr;
    const Shape* shape = nullptr;
    const Material* material = nullptr;
};

// True when the material's alpha mode can remove hits, so its shapes need the filter.
bool needsAlphaFilter(const Material& material);

// The alpha of the shape's surface at barycentrics (b1, b2) of `triangle`.
float surfaceAlpha(const AlphaSurface& surface, uint32_t triangle, float b1, float b2);

// The probability that a ray meeting the surface at `si` stops there: alpha for BLEND, else 1.
// Photons stop at a BLEND surface with this probability too, so a density estimate made there
// (per unit of the whole area) is divided by it to give what the surface itself receives.
float blendCoverage(const Scene& scene, const SurfaceInteraction& si);

// The share of the shape's surface that is there at barycentrics (b1, b2) of `triangle`, as rays
// find it: 0 or 1 by the cut-off for MASK, alpha for BLEND, else 1. An emissive surface emits
// this share of its emission, so that a cut-out part emits no photons, as camera rays see no
// light there.
float presentShare(const Scene& scene, const Shape& shape, uint32_t triangle, float b1, float b2);

// Embree intersection (and occlusion) filter for shapes with needsAlphaFilter().
void alphaFilter(const RTCFilterFunctionNArguments* args);

} // namespace ls
