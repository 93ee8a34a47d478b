// The built-in Cornell box demo scene; see demo_scenes.h.
#include "scene/demo_scenes.h"

namespace ls {

namespace {

constexpr Rgb kWhite{0.725f, 0.71f, 0.68f};
constexpr Rgb kRed{0.63f, 0.065f, 0.05f};
constexpr Rgb kGreen{0.14f, 0.45f, 0.091f};
constexpr float kHalf = 1.0f;       // box half-width in x and z
constexpr float kHeight = 2.0f;     // box height
constexpr float kLightHalf = 0.25f; // area light half-size

// A ceiling cell x in [x0, x1], z in [z0, z1] at y = kHeight, facing down.
MeshData ceilingCell(float x0, float x1, float z0, float z1) {
    return mesh::quad({x0, kHeight, z0}, {x1 - x0, 0, 0}, {0, 0, z1 - z0});
}

} // namespace

GltfBuilder makeCornellBox(CornellLight light, int sphereSegments, int sphereRings) {
    const bool area = light == CornellLight::Area;
    GltfBuilder b(area ? "cornell_area" : "cornell_point");
    const int white = b.addMaterial(MaterialDesc::lambert("white", kWhite));
    const int red = b.addMaterial(MaterialDesc::lambert("red", kRed));
    const int green = b.addMaterial(MaterialDesc::lambert("green", kGreen));
    const int mirror = b.addMaterial(MaterialDesc::mirror("mirror"));
    const float radius = 0.3f;
    const int glass = b.addMaterial(MaterialDesc::glass("glass", 1.5f, 2 * radius));

    const float h = kHalf, y = kHeight;
    b.addMeshNode("floor", mesh::quad({-h, 0, -h}, {0, 0, 2 * h}, {2 * h, 0, 0}), white);
    const float cuts[] = {-h, -kLightHalf, kLightHalf, h};
    MeshData ceiling;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            if (!(area && i == 1 && j == 1)) {
                ceiling.append(ceilingCell(cuts[i], cuts[i + 1], cuts[j], cuts[j + 1]));
            }
        }
    }
    b.addMeshNode("ceiling", ceiling, white);
    b.addMeshNode("back_wall", mesh::quad({-h, 0, -h}, {2 * h, 0, 0}, {0, y, 0}), white);
    b.addMeshNode("left_wall_red", mesh::quad({-h, 0, -h}, {0, y, 0}, {0, 0, 2 * h}), red);
    b.addMeshNode("right_wall_green", mesh::quad({h, 0, -h}, {0, 0, 2 * h}, {0, y, 0}), green);
    if (area) {
        const int emitter =
            b.addMaterial(MaterialDesc::emitter("area_light", kCornellEmissiveStrength));
        b.addMeshNode("area_light", ceilingCell(-kLightHalf, kLightHalf, -kLightHalf, kLightHalf),
                      emitter);
    }
    b.addMeshNode("mirror_box", mesh::unitCube(), mirror,
                  {.translation = {-0.4f, 0.6f, -0.35f},
                   .rotation = Quat::axisAngle({0, 1, 0}, -20.0f * kDegree),
                   .scale = {0.6f, 1.2f, 0.6f}});
    b.addMeshNode("glass_sphere", mesh::uvSphere(radius, sphereSegments, sphereRings), glass,
                  {.translation = {0.4f, 0.5f, 0.3f}});
    b.addCameraNode({.name = "camera",
                     .yfov = 40.0f * kDegree,
                     .aspectRatio = 1.0f,
                     .znear = 0.01f,
                     .zfar = 100.0f},
                    {0, 1, 3.8f}, {0, 1, 0});
    if (!area) {
        b.addPointLight("point_light", {0, 1.9f, 0}, kCornellPointIntensity);
    }
    return b;
}

} // namespace ls
