// Generated test scenes; see test_scenes.h.
#include "support/test_scenes.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unistd.h>

namespace ls::test {

namespace {

// A Lambertian floor quad y = 0 of half size `half`, normal +Y.
MeshData floorQuad(float half) {
    return mesh::quad({-half, 0, -half}, {0, 0, 2 * half}, {2 * half, 0, 0});
}

Rgb grey(float albedo) {
    return {albedo, albedo, albedo};
}

} // namespace

GltfBuilder pointLightOverFloor(float intensityCd, float height, float floorHalfSize, Rgb albedo,
                                Vec3 shadingNormal) {
    GltfBuilder b("point_light_over_floor");
    MeshData floor = floorQuad(floorHalfSize);
    floor.normals.assign(floor.positions.size(), normalize(shadingNormal));
    b.addMeshNode("floor", floor, b.addMaterial(MaterialDesc::lambert("floor", albedo)));
    b.addPointLight("point_light", {0, height, 0}, intensityCd);
    b.addCameraNode({.name = "camera", .yfov = 60.0f * kDegree, .aspectRatio = 1.0f},
                    {0, 2 * height, 0}, {0, 0, 0}, {0, 0, -1});
    return b;
}

GltfBuilder furnaceBox(float albedo, float emission) {
    GltfBuilder b("furnace_box");
    b.addMeshNode("furnace", mesh::box({-1, -1, -1}, {1, 1, 1}, mesh::Facing::Inward, 2),
                  b.addMaterial(MaterialDesc::emitter("furnace", emission, grey(albedo))));
    b.addCameraNode({.name = "camera", .yfov = 60.0f * kDegree, .aspectRatio = 1.0f}, {0, 0, 0},
                    {0, 0, -1});
    return b;
}

GltfBuilder glassSphereOverFloor() {
    using G = GlassSphereOverFloor;
    GltfBuilder b("glass_sphere_over_floor");
    b.addMeshNode("floor", floorQuad(G::kFloorHalfSize),
                  b.addMaterial(MaterialDesc::lambert("floor", grey(G::kFloorAlbedo))));
    b.addMeshNode("glass_sphere", mesh::uvSphere(G::kRadius, 128, 64),
                  b.addMaterial(MaterialDesc::glass("glass", G::kIor, 2 * G::kRadius)),
                  {.translation = G::kCentre});
    b.addPointLight("point_light", G::kLight, G::kIntensityCd);
    b.addCameraNode({.name = "camera", .aspectRatio = 1.0f}, {0, 1.2f, 3}, {0, 0, 0});
    return b;
}

GltfBuilder largeTriangleScene(size_t targetTriangles) {
    constexpr float kWall = 10, kHeight = 5, kAmplitude = 0.05f, kSphereRadius = 0.5f;
    constexpr int kSpheresPerSide = 8, kColours = 4;
    constexpr size_t kFixedTriangles = 12 + 2; // room box and ceiling light
    GltfBuilder b("large_triangle_scene");

    b.addMeshNode("room",
                  mesh::box({-kWall, -0.5f, -kWall}, {kWall, kHeight, kWall}, mesh::Facing::Inward),
                  b.addMaterial(MaterialDesc::lambert("walls", grey(0.7f))));

    // Half the budget for the floor: an n x n grid displaced by a smooth height field.
    const double budget =
        targetTriangles > kFixedTriangles ? double(targetTriangles - kFixedTriangles) : 0.0;
    const int n = std::max(1, static_cast<int>(std::lround(std::sqrt(budget / 4))));
    MeshData floor = mesh::grid({-kWall, 0, -kWall}, {0, 0, 2 * kWall}, {2 * kWall, 0, 0}, n);
    const float k = 2 * kPi; // one bump per metre
    for (size_t i = 0; i < floor.positions.size(); ++i) {
        Vec3& p = floor.positions[i];
        p.y = kAmplitude * std::sin(k * p.x) * std::cos(k * p.z);
        const float dx = kAmplitude * k * std::cos(k * p.x) * std::cos(k * p.z);
        const float dz = -kAmplitude * k * std::sin(k * p.x) * std::sin(k * p.z);
        floor.normals[i] = normalize(Vec3{-dx, 1, -dz});
    }
    b.addMeshNode("floor", floor, b.addMaterial(MaterialDesc::lambert("floor", grey(0.5f))));

    // The rest for the spheres: 2 s (s/2 - 1) = s^2 - 2 s triangles each, s even.
    const double perSphere =
        std::max(0.0, budget - 2.0 * n * n) / (kSpheresPerSide * kSpheresPerSide);
    const int segments =
        std::max(4, 2 * static_cast<int>(std::lround((1 + std::sqrt(1 + perSphere)) / 2)));
    const MeshData sphere = mesh::uvSphere(kSphereRadius, segments, segments / 2);
    const Rgb colours[kColours] = {
        {0.8f, 0.2f, 0.2f}, {0.2f, 0.7f, 0.2f}, {0.2f, 0.3f, 0.8f}, {0.8f, 0.8f, 0.3f}};
    int meshes[kColours];
    for (int c = 0; c < kColours; ++c) {
        const std::string name = "sphere_" + std::to_string(c);
        meshes[c] = b.addMesh(name, sphere, b.addMaterial(MaterialDesc::lambert(name, colours[c])));
    }
    const float spacing = 2 * kWall / kSpheresPerSide;
    for (int i = 0; i < kSpheresPerSide; ++i) {
        for (int j = 0; j < kSpheresPerSide; ++j) {
            const Vec3 centre{-kWall + (i + 0.5f) * spacing, kSphereRadius + 2 * kAmplitude,
                              -kWall + (j + 0.5f) * spacing};
            b.addNode({.name = "sphere_" + std::to_string(i) + "_" + std::to_string(j),
                       .trs = {.translation = centre},
                       .mesh = meshes[(i + j) % kColours]});
        }
    }

    b.addMeshNode("ceiling_light", mesh::quad({-1, kHeight - 0.01f, -1}, {2, 0, 0}, {0, 0, 2}),
                  b.addMaterial(MaterialDesc::emitter("ceiling_light", 10.0f)));
    b.addPointLight("point_light", {3, 4, 3}, 50.0f);
    b.addCameraNode({.name = "camera", .yfov = 60.0f * kDegree, .aspectRatio = 16.0f / 9.0f},
                    {0, 2.5f, 9.5f}, {0, 0.5f, 0});
    return b;
}

std::filesystem::path tempPath(const std::string& fileName) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("lightscope-tests-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir / fileName;
}

std::filesystem::path writeTemp(const GltfBuilder& builder, const std::string& fileName) {
    const auto path = tempPath(fileName);
    builder.writeFile(path);
    return path;
}

} // namespace ls::test
