// glTF normalTexture at a hit: the tangent-space normal of the map (scaled in X and Y by the
// material's normalScale) turned into world space with the shape's vertex tangents, bitangents
// sign * cross(normal, tangent) and the interpolated shading normal.
#pragma once

#include "scene/scene.h"

namespace ls {

// The mapped shading normal at barycentrics (b1, b2) of `triangle`; `shadingNormal` itself when
// the shape has no tangents or the mapped normal would point below the surface.
Vec3 mappedNormal(const Scene& scene, const Shape& shape, uint32_t triangle, float b1, float b2,
                  Vec3 shadingNormal, Vec3 geometricNormal, Vec2 uv0, Vec2 uv1);

} // namespace ls
