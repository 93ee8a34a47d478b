// Tangents from texture coordinates; see tangents.h.
#include "scene/tangents.h"

#include <cmath>

namespace ls {

std::vector<Tangent> computeTangents(const std::vector<Vec3>& positions,
                                     const std::vector<Vec3>& normals, const std::vector<Vec2>& uvs,
                                     const std::vector<uint32_t>& indices) {
    std::vector<Vec3> alongU(positions.size()), upImage(positions.size());
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
        const Vec3 e1 = positions[b] - positions[a], e2 = positions[c] - positions[a];
        const float du1 = uvs[b].x - uvs[a].x, dv1 = uvs[b].y - uvs[a].y;
        const float du2 = uvs[c].x - uvs[a].x, dv2 = uvs[c].y - uvs[a].y;
        const float det = du1 * dv2 - du2 * dv1;
        if (!(std::abs(det) > 1e-20f) || !std::isfinite(det)) {
            continue; // degenerate uvs: this triangle says nothing about the direction
        }
        const Vec3 dPdu = normalize((e1 * dv2 - e2 * dv1) / det);
        const Vec3 dPdv = normalize((e2 * du1 - e1 * du2) / det);
        const float area = length(cross(e1, e2));
        for (const uint32_t v : {a, b, c}) {
            alongU[v] += dPdu * area;
            upImage[v] -= dPdv * area;
        }
    }
    std::vector<Tangent> tangents(positions.size());
    for (size_t i = 0; i < positions.size(); ++i) {
        const Vec3 n = normals[i];
        Vec3 t = normalize(alongU[i] - n * dot(n, alongU[i]));
        if (!(dot(t, t) > 0.5f)) {
            t = Frame(n).t;
        }
        tangents[i].direction = t;
        tangents[i].sign = dot(cross(n, t), upImage[i]) < 0 ? -1.0f : 1.0f;
    }
    return tangents;
}

} // namespace ls
