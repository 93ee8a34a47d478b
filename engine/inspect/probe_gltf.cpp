// glTF export of spherical plots and light-path arrows; see probe_gltf.h.
#include "inspect/probe_gltf.h"

#include "core/units.h"

#include <string>

namespace ls {

namespace {

MaterialDesc vertexColoured(const std::string& name) {
    MaterialDesc m = MaterialDesc::lambert(name, {1, 1, 1}); // glTF multiplies by COLOR_0
    m.doubleSided = true;
    return m;
}

// Appends the triangle (a, b, c) with its own vertices and flat normal.
void addTriangle(MeshData& mesh, Vec3 a, Vec3 b, Vec3 c, Rgb colour) {
    const Vec3 n = normalize(cross(b - a, c - a));
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    for (const Vec3& p : {a, b, c}) {
        mesh.positions.push_back(p);
        mesh.normals.push_back(n);
        mesh.colours.push_back(colour);
    }
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2});
}

} // namespace

MeshData arrowMesh(Vec3 from, Vec3 to, float radius, Rgb colour) {
    constexpr int kSides = 8;
    const Vec3 axis = to - from;
    const Frame frame(normalize(axis));
    const Vec3 neck = from + axis * 0.85f;
    MeshData mesh;
    for (int k = 0; k < kSides; ++k) {
        const float a0 = 2 * kPi * float(k) / kSides, a1 = 2 * kPi * float(k + 1) / kSides;
        const Vec3 r0 = (frame.t * std::cos(a0) + frame.b * std::sin(a0)) * radius;
        const Vec3 r1 = (frame.t * std::cos(a1) + frame.b * std::sin(a1)) * radius;
        addTriangle(mesh, from + r0, from + r1, neck + r1, colour); // shaft
        addTriangle(mesh, from + r0, neck + r1, neck + r0, colour);
        addTriangle(mesh, neck + r0 * 2.0f, neck + r1 * 2.0f, to, colour); // head
        addTriangle(mesh, neck + r1 * 2.0f, neck + r0 * 2.0f, neck, colour);
        addTriangle(mesh, from + r1, from + r0, from, colour); // base cap
    }
    return mesh;
}

GltfBuilder sphericalPlotGltf(const SphericalPlot& plot) {
    GltfBuilder b("spherical plot");
    MeshData mesh;
    mesh.positions = plot.positions;
    mesh.normals = plot.directions;
    mesh.colours = plot.colours;
    mesh.indices = plot.indices;
    b.addMeshNode("spherical_plot", mesh, b.addMaterial(vertexColoured("spherical_plot")));
    return b;
}

GltfBuilder lightPathArrowsGltf(const std::vector<LightPath>& paths, float maxRadius) {
    GltfBuilder b("light paths");
    const int material = b.addMaterial(vertexColoured("light_path"));
    for (size_t p = 0; p < paths.size(); ++p) {
        const LightPath& path = paths[p];
        const float radius = maxRadius * std::sqrt(path.share);
        for (size_t s = 0; s + 1 < path.points.size(); ++s) {
            const Vec3 from = path.points[s].position, to = path.points[s + 1].position;
            if (!(length(to - from) > 0)) {
                continue;
            }
            b.addMeshNode("path_" + std::to_string(p) + "_segment_" + std::to_string(s),
                          arrowMesh(from, to, radius, path.segmentChroma[s]), material);
        }
    }
    return b;
}

} // namespace ls
