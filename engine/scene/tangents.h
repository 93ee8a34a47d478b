// Vertex tangents computed from texture coordinates, for normal-mapped meshes that come without
// TANGENT. Each triangle's tangent (dP/du) and bitangent (-dP/dv: glTF's v points down the image)
// are solved from its edges and uv differences, normalised, accumulated per vertex weighted by
// the triangle's area, then made orthogonal to the vertex normal (Gram-Schmidt); the sign says
// which way the bitangent turns.
#pragma once

#include "scene/scene.h"

#include <vector>

namespace ls {

// One tangent per vertex of the indexed triangles. Vertices whose triangles have no usable uv
// parametrisation get an arbitrary tangent perpendicular to their normal.
std::vector<Tangent> computeTangents(const std::vector<Vec3>& positions,
                                     const std::vector<Vec3>& normals, const std::vector<Vec2>& uvs,
                                     const std::vector<uint32_t>& indices);

} // namespace ls
