// glTF normalTexture at a hit: the tangent-space normal of the map (scaled in X and Y by the
// material's normalScale) turned into world space with the shape's vertex tangents, bitangents
// sign * cross(normal, tangent) and the interpolated shading normal; and the bend that keeps a
// mapped normal's mirror reflection of the arriving ray above the surface.
#pragma once

#include "scene/scene.h"

namespace ls {

// The mapped shading normal at barycentrics (b1, b2) of `triangle`; `shadingNormal` itself when
// the shape has no tangents or the mapped normal would point below the surface.
Vec3 mappedNormal(const Scene& scene, const Shape& shape, uint32_t triangle, float b1, float b2,
                  Vec3 shadingNormal, Vec3 geometricNormal, Vec2 uv0, Vec2 uv1);

// `n` turned towards `ng` (in their common plane) just far enough that the mirror reflection of
// `wo` leaves the surface at least min(0.9 wo.ng, 0.01) above it, as Blender's normal-map node
// does (Cycles' ensure_valid_reflection): near a silhouette a mapped normal may face away from
// the viewer, and its reflection (or a diffuse gather around it) would then fall below the
// geometric surface, where nothing can come from. `ng` is on `wo`'s side, `n` on `ng`'s; `n`
// itself when its reflection is above the threshold already or `wo` grazes the surface.
Vec3 reflectionSafeNormal(Vec3 n, Vec3 ng, Vec3 wo);

} // namespace ls
