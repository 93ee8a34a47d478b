// The in-memory scene: everything the engine needs from a glTF file, flattened to world space.
// Objects (mesh nodes) and lights (punctual lights and emissive mesh nodes) carry stable ids and
// their glTF names so every tool and client can name them.
#pragma once

#include "core/vec.h"
#include "scene/environment.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ls {

using ObjectId = uint32_t;
using LightId = uint32_t;
using MaterialId = uint32_t;
inline constexpr uint32_t kNoId = 0xFFFFFFFFu;

enum class TextureWrap : uint8_t { Repeat, ClampToEdge, MirroredRepeat };

// A decoded image. Texels are linear RGBA floats (sRGB-encoded images are linearised on load when
// `srgb` is set); sampling is bilinear with the glTF sampler's wrap modes.
struct Texture {
    std::string name;
    int width = 0;
    int height = 0;
    bool srgb = false;
    TextureWrap wrapS = TextureWrap::Repeat;
    TextureWrap wrapT = TextureWrap::Repeat;
    std::vector<float> rgba; // width * height * 4, row 0 is the top of the image (glTF v = 0)

    // Bilinear lookup at glTF texture coordinates.
    struct Sample {
        float r, g, b, a;
    };
    Sample sample(Vec2 uv) const;
    // Mean of the RGB channels over the whole image (used to estimate emitter power).
    Rgb average() const;
};

// glTF metallic-roughness material with the KHR extensions the engine supports.
// Factors are multiplied by their texture (if any) at the shading point.
struct Material {
    std::string name;
    Rgb baseColor{1, 1, 1};            // linear
    int baseColorTexture = -1;         // index into Scene::textures, sRGB
    float metallic = 1.0f;             // [0, 1]
    float roughness = 1.0f;            // [0, 1], perceptual (alpha = roughness^2)
    int metallicRoughnessTexture = -1; // G = roughness, B = metallic
    Rgb emission{0, 0, 0};             // emissiveFactor x KHR_materials_emissive_strength, nits
    int emissiveTexture = -1;          // sRGB
    float transmission = 0.0f;         // KHR_materials_transmission, [0, 1]
    float ior = 1.5f;                  // KHR_materials_ior
    bool thinWalled = true; // no KHR_materials_volume (or thickness 0): transmission does
                            // not bend light; a solid volume refracts
    bool doubleSided = false;

    bool isEmissive() const { return maxComponent(emission) > 0; }
};

// One triangle primitive of one mesh node, in world space.
struct Shape {
    ObjectId object = kNoId;
    MaterialId material = 0;
    std::vector<Vec3> positions;   // world space
    std::vector<Vec3> normals;     // world space, unit length, one per position
    std::vector<Vec2> uvs;         // TEXCOORD_0, empty when the primitive has none
    std::vector<uint32_t> indices; // three per triangle, into positions

    size_t triangleCount() const { return indices.size() / 3; }
};

// A node that holds a mesh.
struct Object {
    std::string name; // glTF node name (or mesh name, or "object N" when both are empty)
    int gltfNode = -1;
    std::vector<uint32_t> shapes; // indices into Scene::shapes
    LightId light = kNoId;        // set when the object emits (it is then also a light)
};

enum class LightType : uint8_t { Point, Spot, Directional, Emissive, Environment };

// A light. Punctual values are kept in glTF units (intensity x colour: cd for point and spot,
// lx for directional); emissive lights take their radiance from their object's materials, the
// environment light (at most one, named "Environment") from Scene::environment.
struct Light {
    std::string name;
    LightType type = LightType::Point;
    Rgb intensity{0, 0, 0};   // colour x intensity, glTF units (not for Emissive)
    Vec3 position{};          // world space (Point, Spot)
    Vec3 direction{0, 0, -1}; // world space unit vector the light travels along (Spot, Directional)
    float innerConeAngle = 0.0f;        // radians (Spot)
    float outerConeAngle = 0.78539816f; // radians (Spot), glTF default pi/4
    float range = 0.0f;      // glTF range, 0 = unlimited (kept for clients; physics ignores it)
    ObjectId object = kNoId; // Emissive: the emitting object
    int gltfNode = -1;
};

// A perspective camera in world space.
struct Camera {
    std::string name;
    Vec3 position{0, 0, 0};
    Vec3 forward{0, 0, -1};  // unit
    Vec3 up{0, 1, 0};        // unit, orthogonal to forward
    float yfov = 0.6981317f; // radians
    float aspectRatio = 0;   // width / height; 0 = take it from the image
    float znear = 0.01f;     // metres
};

struct Scene {
    std::string source;          // file the scene came from (for messages)
    std::vector<Object> objects; // index = ObjectId
    std::vector<Shape> shapes;
    std::vector<Material> materials; // index = MaterialId; never empty (a default is added)
    std::vector<Texture> textures;
    std::vector<Light> lights; // index = LightId
    Environment environment;   // light from afar; its light is the one of type Environment
    std::vector<Camera> cameras;
    std::vector<std::string> warnings; // things skipped or approximated while loading
    Bounds3 bounds;                    // world bounds of all shapes

    size_t triangleCount() const;
};

} // namespace ls
