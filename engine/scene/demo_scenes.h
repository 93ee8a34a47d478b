// The built-in demo scene: the Cornell box specified at the top of shared/scenes/make_cornell.py,
// built with GltfBuilder (same specification, names and units; not byte-identical to its output).
//
// Lengths in metres, glTF axes (+Y up). Interior x in [-1, 1], y in [0, 2], z in [-1, 1]; the side
// z = +1 is open. Walls are single-sided, normals into the box, pure Lambertian (metallic 0,
// roughness 1, KHR_materials_specular factor and colour 0):
//   floor (y = 0, one quad), ceiling (y = 2, 3 x 3 grid with breakpoints -1, -0.25, 0.25, 1; the
//   centre cell is left out in Area mode), back_wall (z = -1), all "white" (0.725, 0.71, 0.68);
//   left_wall_red (x = -1) "red" (0.63, 0.065, 0.05); right_wall_green (x = +1) "green"
//   (0.14, 0.45, 0.091).
// Area mode: "area_light", the 0.5 m x 0.5 m ceiling cell (0.25 m^2) at y = 2 facing -Y, material
//   "area_light": emissiveFactor (1,1,1) x KHR_materials_emissive_strength 17, base colour black;
//   flux (one side) pi * 17 * 0.25 = 13.35.
// Point mode: the centre cell is white ceiling and "point_light" (KHR_lights_punctual, white) sits
//   at (0, 1.9, 0) with intensity 17 * 0.25 / 4 = 1.0625, so its flux 4 pi I is the same 13.35.
//   Both are in the scene's one unit system (glTF nominally says nits and candela).
// "mirror_box": unit cube on a node with translation (-0.4, 0.6, -0.35), rotation -20 degrees
//   about +Y, scale (0.6, 1.2, 0.6) (stands on the floor, top at y = 1.2); material "mirror"
//   (base colour 1, metallic 1, roughness 0).
// "glass_sphere": UV sphere of radius 0.3 baked into the vertices (128 segments x 64 rings by
//   default) on a node at (0.4, 0.5, 0.3); material "glass" (metallic 0, roughness 0,
//   transmission 1, ior 1.5, volume thickness 0.6). Its paraxial focus is 0.45 m from its centre:
//   the ceiling light's caustic lands on the floor near (0.53, 0, 0.40).
// "camera": at (0, 1, 3.8) looking along -Z (at (0, 1, 0)), up +Y, yfov 40 degrees, aspect 1,
//   znear 0.01, zfar 100. No environment light.
// Counts: Area mode 8 mesh nodes, 6 materials, 1 light (the emissive area_light); Point mode
//   7 mesh nodes, 5 materials, 1 light (point_light); 9 nodes in either mode (with the camera).
//   Either mode has 26 wall (and light) triangles + 12 mirror + 2 * segments * (rings - 1) sphere
//   triangles, 16166 with the default sphere. Scene names "cornell_area" and "cornell_point".
#pragma once

#include "scene/gltf_builder.h"

namespace ls {

enum class CornellLight { Area, Point };

inline constexpr float kCornellEmissiveStrength = 17.0f; // nits, area light radiance
inline constexpr float kCornellLightArea = 0.25f;        // m^2
inline constexpr float kCornellPointIntensity = kCornellEmissiveStrength * kCornellLightArea / 4;
inline constexpr float kCornellFlux = kPi * kCornellEmissiveStrength * kCornellLightArea; // 13.35

GltfBuilder makeCornellBox(CornellLight light, int sphereSegments = 128, int sphereRings = 64);

} // namespace ls
