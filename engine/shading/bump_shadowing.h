// The shadowing term of normal-mapped diffuse surfaces (Chiang, Li and Burley, "Taming the Shadow
// Terminator", SIGGRAPH 2019 talk), as Blender's Cycles applies it to every diffuse closure whose
// normal a bump or normal map bent. A normal map stands for relief too small to model; light that
// grazes the unmapped surface is shadowed by that relief, so a bent normal must not light the
// surface beyond the unmapped one's terminator. Not energy conserving by design: it only darkens.
#pragma once

#include "accel/accel.h"

namespace ls {

// The term for g = (wi.n0) / ((wi.n)(n0.n)), n0 the unmapped normal and n the mapped one: 1 where
// g >= 1 (light that the unmapped surface sees at least as squarely as the mapped one), 0 where
// g < 0 (light from beyond the unmapped surface), the smooth step g + g^2 - g^3 between. For a
// float or for lanes of floats.
template <class F> F terminatorSmoothing(F g) {
    const F g2 = g * g;
    return g >= 1.0f ? F{} + 1.0f : (g < 0.0f ? F{} : g + g2 - g2 * g);
}

inline bool isBumped(const SurfaceInteraction& si) {
    return dot(si.unmappedNormal, si.unmappedNormal) > 0;
}

// The term for light from `wLight` (unit, pointing away from the surface): 1 where no normal map
// applies.
inline float bumpShadowing(const SurfaceInteraction& si, Vec3 wLight) {
    if (!isBumped(si)) {
        return 1.0f;
    }
    const float den = dot(wLight, si.shadingNormal) * dot(si.unmappedNormal, si.shadingNormal);
    return den != 0 ? terminatorSmoothing(dot(wLight, si.unmappedNormal) / den) : 0.0f;
}

} // namespace ls
