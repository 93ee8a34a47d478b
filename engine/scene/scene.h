// The in-memory scene: everything the engine needs from a glTF file, flattened to world space.
// Objects (mesh nodes) and lights (punctual lights and emissive mesh nodes) carry stable ids and
// their glTF names so every tool and client can name them.
#pragma once

#include "core/vec.h"
#include "scene/environment.h"

#include <array>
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
};

// A material's use of a texture (glTF textureInfo): the image, the TEXCOORD set it reads and the
// KHR_texture_transform of those coordinates.
struct TextureRef {
    int texture = -1; // index into Scene::textures; -1: no texture
    int texCoord = 0; // 0: TEXCOORD_0, 1: TEXCOORD_1
    // Affine map of the coordinates, row-major 2 x 3: u' = m[0] u + m[1] v + m[2],
    // v' = m[3] u + m[4] v + m[5] (KHR_texture_transform's offset * rotation * scale).
    std::array<float, 6> transform{1, 0, 0, 0, 1, 0};

    bool present() const { return texture >= 0; }
    // The transformed coordinates of the set this texture reads.
    Vec2 coordinates(Vec2 uv0, Vec2 uv1) const;
};

enum class AlphaMode : uint8_t { Opaque, Mask, Blend };

// glTF metallic-roughness material with the KHR extensions the engine supports.
// Factors are multiplied by their texture (if any) at the shading point.
struct Material {
    std::string name;
    Rgb baseColor{1, 1, 1};              // linear
    TextureRef baseColorTexture;         // sRGB; its alpha multiplies `alpha`
    float metallic = 1.0f;               // [0, 1]
    float roughness = 1.0f;              // [0, 1], perceptual (alpha = roughness^2)
    TextureRef metallicRoughnessTexture; // G = roughness, B = metallic
    Rgb emission{0, 0, 0};               // emissiveFactor x KHR_materials_emissive_strength, nits
    TextureRef emissiveTexture;          // sRGB
    float transmission = 0.0f;           // KHR_materials_transmission, [0, 1]
    float ior = 1.5f;                    // KHR_materials_ior
    bool thinWalled = true;          // no KHR_materials_volume (or thickness 0): transmission does
                                     // not bend light; a solid volume refracts
    Rgb attenuation{0, 0, 0};        // KHR_materials_volume: absorption coefficient (1/m) inside
    float specular = 1.0f;           // KHR_materials_specular: strength of the dielectric layer
    Rgb specularColor{1, 1, 1};      // and the tint of its normal-incidence reflectance
    TextureRef specularTexture;      // A = specular
    TextureRef specularColorTexture; // sRGB
    float clearcoat = 0.0f;          // KHR_materials_clearcoat
    float clearcoatRoughness = 0.0f;
    float anisotropyStrength = 0.0f; // KHR_materials_anisotropy
    float anisotropyRotation = 0.0f; // radians from the tangent towards the bitangent
    bool doubleSided = false;
    // The normal map and glTF's alpha coverage.
    TextureRef normalTexture; // tangent-space normal map (linear)
    float normalScale = 1.0f; // scales the map's X and Y
    float alpha = 1.0f;       // baseColorFactor's A
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f; // Mask: where alpha is below this there is no surface

    bool isEmissive() const { return maxComponent(emission) > 0; }
    // True when some texture needs texture coordinates at a hit.
    bool isTextured() const {
        return baseColorTexture.present() || metallicRoughnessTexture.present() ||
               emissiveTexture.present() || normalTexture.present() || specularTexture.present() ||
               specularColorTexture.present();
    }
};

// The texel of `ref` at a surface point with texture coordinates uv0 (TEXCOORD_0) and uv1
// (TEXCOORD_1); {1, 1, 1, 1} when `ref` has no texture.
Texture::Sample sampleTexture(const std::vector<Texture>& textures, const TextureRef& ref, Vec2 uv0,
                              Vec2 uv1);

// A vertex tangent of a normal-mapped mesh: the unit direction of increasing u, and the sign that
// gives the bitangent (direction of decreasing v, up in the image) as sign * cross(normal, t).
struct Tangent {
    Vec3 direction;
    float sign = 1.0f;
};

// One triangle primitive of one mesh node, in world space.
struct Shape {
    ObjectId object = kNoId;
    MaterialId material = 0;
    std::vector<Vec3> positions;   // world space
    std::vector<Vec3> normals;     // world space, unit length, one per position
    std::vector<Vec2> uvs;         // TEXCOORD_0, empty when the primitive has none
    std::vector<Vec2> uvs1;        // TEXCOORD_1, empty when the primitive has none
    std::vector<Tangent> tangents; // world space, one per position: the file's TANGENT, else
                                   // computed for a normal map; empty when neither
    std::vector<uint32_t> indices; // three per triangle, into positions

    size_t triangleCount() const { return indices.size() / 3; }
    // Texture coordinates of set `set` (0 or 1) at barycentrics (b1, b2) of `triangle`; (0, 0)
    // when the shape has none.
    Vec2 texCoord(int set, uint32_t triangle, float b1, float b2) const;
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

// A perspective or orthographic camera in world space.
struct Camera {
    std::string name;
    Vec3 position{0, 0, 0};
    Vec3 forward{0, 0, -1};  // unit
    Vec3 up{0, 1, 0};        // unit, orthogonal to forward
    float yfov = 0.6981317f; // radians (perspective)
    float aspectRatio = 0;   // width / height; 0 = take it from the image
    float znear = 0.01f;     // metres
    bool orthographic = false;
    float ymag = 1; // orthographic: half the height of the view (metres); xmag = ymag x aspect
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
