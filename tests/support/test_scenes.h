// Generated test scenes for physics tests and benchmarks (each a GltfBuilder, so a test can write
// GLB or .gltf or add to it), and writeTemp to put one in a per-process temporary directory.
#pragma once

#include "scene/gltf_builder.h"

#include <cstddef>
#include <filesystem>
#include <string>

namespace ls::test {

// A Lambertian floor quad y = 0, x and z in [-floorHalfSize, floorHalfSize], normal +Y, material
// "floor" (metallic 0, roughness 1, no specular) of the given albedo; a white point light
// "point_light" of `intensityCd` at (0, height, 0); camera "camera" at (0, 2 height, 0) looking
// straight down at the origin (image up = -Z), yfov 60 degrees, aspect 1.
// Direct irradiance at floor point (x, 0, z): E = I h / (h^2 + x^2 + z^2)^(3/2).
// `shadingNormal` (normalised) replaces the floor's vertex normals; the geometry stays flat.
GltfBuilder pointLightOverFloor(float intensityCd, float height, float floorHalfSize, Rgb albedo,
                                Vec3 shadingNormal = {0, 1, 0});

// A closed cube [-1, 1]^3 ("furnace", one mesh of six inward-facing faces, 2 x 2 quads each),
// material "furnace": Lambertian grey `albedo`, emissiveFactor (1,1,1) x strength `emission`.
// Camera "camera" at the centre looking along -Z. Radiance everywhere inside:
// L = emission / (1 - albedo); emitted flux pi * emission * 24 (area 24 m^2).
GltfBuilder furnaceBox(float albedo, float emission);

// Geometry of glassSphereOverFloor().
struct GlassSphereOverFloor {
    static constexpr float kRadius = 0.5f;
    static constexpr Vec3 kCentre{0, 1, 0};
    static constexpr float kIor = 1.5f;
    static constexpr Vec3 kLight{0, 3, 0};
    static constexpr float kIntensityCd = 10.0f;
    static constexpr float kFloorHalfSize = 5.0f;
    static constexpr float kFloorAlbedo = 0.8f;
};

// A glass ball lens over a floor. "floor": y = 0 quad, half size 5, Lambertian grey 0.8.
// "glass_sphere": UV sphere (128 x 64) of radius R = 0.5 centred at (0, 1, 0), material "glass"
// (transmission 1, ior n = 1.5, roughness 0, metallic 0, volume thickness 1). "point_light": white,
// 10 cd at (0, 3, 0), straight above the sphere. Camera "camera" at (0, 1.2, 3) looking at the
// origin (the sphere does not hide the floor below it).
// Focal geometry: the ball's focal length from its centre is f = n R / (2 (n - 1)) = 0.75 m; the
// light is s = 2 m above the centre, so the paraxial image lies s f / (s - f) = 1.2 m below the
// centre, 0.2 m under the floor. Spherical aberration brings the outer zones in: rays through half
// the aperture cross the axis at the floor, so the caustic is concentrated on the floor right
// below the sphere at (0, 0, 0): about half of the refracted flux (two refractions, no Fresnel
// loss) lands within 5 cm of the origin, 80 % within 0.28 m and 95 % within 0.73 m, that is
// inside the sphere's shadow (radius 0.775 m), which no direct light reaches.
GltfBuilder glassSphereOverFloor();

// About `targetTriangles` triangles (within a few per cent above a few thousand; at least about
// 530) in a closed room x, z in [-10, 10], y in [-0.5, 5] ("room", inward, grey 0.7): a displaced
// floor grid "floor" (y = 0.05 sin(2 pi x) cos(2 pi z), half the triangles) and 8 x 8 UV spheres
// "sphere_I_J" of radius 0.5 resting above it (the other half; four diffuse colours, one shared
// mesh per colour); an emissive ceiling quad "ceiling_light" (2 m x 2 m at y = 4.99, strength
// 10) and "point_light" (50 cd at (3, 4, 3)); camera "camera". Deterministic.
GltfBuilder largeTriangleScene(size_t targetTriangles);

// The path of `fileName` in a per-process temporary directory (made if missing).
std::filesystem::path tempPath(const std::string& fileName);

// Writes `builder` (GLB or .gltf by the extension of `fileName`) at tempPath(fileName) and
// returns that path.
std::filesystem::path writeTemp(const GltfBuilder& builder, const std::string& fileName);

} // namespace ls::test
