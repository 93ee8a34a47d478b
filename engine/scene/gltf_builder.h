// Programmatic glTF 2.0 writer (on tinygltf) and the mesh generators that feed it; used by the demo
// scenes, the tests and the benchmarks. The builder appends materials, meshes, nodes, punctual
// lights and cameras, and writes GLB or .gltf (buffer embedded as a base64 data URI). Output is
// deterministic: the same calls give the same bytes. Float inputs are written as the shortest
// decimal that reads back as the same float (0.725f is written as 0.725).
#pragma once

#include "core/units.h"
#include "core/vec.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace ls {

// Unit quaternion (x, y, z, w), glTF order.
struct Quat {
    float x = 0, y = 0, z = 0, w = 1;

    // Rotation by `radians` about `axis` (normalised here), right-handed.
    static Quat axisAngle(Vec3 axis, float radians);
    // Rotation that turns local -Z onto `forward` and local +Y towards `up` (glTF cameras and
    // spot/directional lights look along local -Z). Throws std::invalid_argument when `forward` is
    // zero or parallel to `up`.
    static Quat lookRotation(Vec3 forward, Vec3 up);
    Vec3 rotate(Vec3 v) const;
};

// Node transform: translation, rotation, scale (applied as T * R * S).
struct Trs {
    Vec3 translation{0, 0, 0};
    Quat rotation{};
    Vec3 scale{1, 1, 1};
};

// Triangle mesh data of one primitive. normals and uvs are either empty or one per position.
struct MeshData {
    std::vector<Vec3> positions;
    std::vector<Vec3> normals;
    std::vector<Vec2> uvs;
    std::vector<Rgb> colours;      // COLOR_0 (linear RGB), optional
    std::vector<uint32_t> indices; // three per triangle

    size_t triangleCount() const { return indices.size() / 3; }
    // Appends `other`, offsetting its indices. Both must agree on having normals, uvs and colours.
    MeshData& append(const MeshData& other);
};

// Mesh generators. Triangles are counter-clockwise seen from the side their normals point to.
namespace mesh {

// Parallelogram corner, corner + e1, corner + e1 + e2, corner + e2 split into n x n quads
// (2 n^2 triangles); flat normal normalize(cross(e1, e2)); uv (0,0) at corner, (1,1) opposite.
MeshData grid(Vec3 corner, Vec3 e1, Vec3 e2, int n);
// A single quad: grid(corner, e1, e2, 1).
MeshData quad(Vec3 corner, Vec3 e1, Vec3 e2);

enum class Facing { Outward, Inward };
// Axis-aligned box [lo, hi] of six flat faces, each an n x n grid (12 n^2 triangles).
MeshData box(Vec3 lo, Vec3 hi, Facing facing = Facing::Outward, int n = 1);
// The unit cube [-0.5, 0.5]^3, outward normals, 24 vertices, 12 triangles.
MeshData unitCube();
// UV sphere centred at the origin: (rings + 1) x (segments + 1) vertices (the seam column is
// duplicated), smooth normals, uv = (segment / segments, ring / rings) with ring 0 at +Y;
// 2 * segments * (rings - 1) triangles (one row of triangles at each pole).
MeshData uvSphere(float radius, int segments, int rings);
// Icosahedron subdivided `subdivisions` times and pushed onto the sphere: 20 * 4^subdivisions
// triangles, shared vertices, smooth normals, no uvs. For triangle-count stress tests.
MeshData icosphere(float radius, int subdivisions);

} // namespace mesh

// glTF metallic-roughness material plus the KHR extensions the engine reads. Defaults are glTF's.
// Extensions are written only when they say something: emissive strength when != 1, transmission
// when > 0, volume thickness when > 0, ior and specular when set.
struct MaterialDesc {
    std::string name;
    Rgb baseColor{1, 1, 1}; // linear
    float metallic = 1.0f;
    float roughness = 1.0f;
    Rgb emissiveFactor{0, 0, 0};
    float emissiveStrength = 1.0f;      // KHR_materials_emissive_strength (nits with factor 1)
    float transmission = 0.0f;          // KHR_materials_transmission transmissionFactor
    std::optional<float> ior{};         // KHR_materials_ior
    float volumeThickness = 0.0f;       // KHR_materials_volume thicknessFactor (0 = thin-walled)
    std::optional<float> specular{};    // KHR_materials_specular specularFactor
    std::optional<Rgb> specularColor{}; // KHR_materials_specular specularColorFactor
    bool doubleSided = false;

    // Pure Lambertian: metallic 0, roughness 1, specular and specular colour 0.
    static MaterialDesc lambert(std::string name, Rgb albedo);
    // Lambertian emitter: radiance emissiveFactor (1,1,1) x `strength`, base colour `albedo`.
    static MaterialDesc emitter(std::string name, float strength, Rgb albedo = {0, 0, 0});
    // Ideal mirror: base colour `reflectance`, metallic 1, roughness 0.
    static MaterialDesc mirror(std::string name, Rgb reflectance = {1, 1, 1});
    // Smooth dielectric: metallic 0, roughness 0, transmission 1, the given ior; a solid volume of
    // the given thickness (the object's size) when thickness > 0.
    static MaterialDesc glass(std::string name, float ior, float thickness);
};

enum class PunctualType { Point, Spot, Directional };

// KHR_lights_punctual light: intensity in cd (point, spot) or lx (directional).
struct LightDesc {
    std::string name;
    PunctualType type = PunctualType::Point;
    Rgb color{1, 1, 1};
    float intensity = 1.0f;
    float range = 0.0f;                // 0 = unlimited (not written)
    float innerConeAngle = 0.0f;       // radians, spot only
    float outerConeAngle = kPi / 4.0f; // radians, spot only
};

// Perspective camera.
struct CameraDesc {
    std::string name;
    float yfov = 0.6981317f; // radians (40 degrees)
    float aspectRatio = 0;   // 0 = not written (take it from the image)
    float znear = 0.01f;
    float zfar = 1000.0f;
};

// A node; mesh, camera and light are indices returned by the builder, -1 for none. `parent` must
// be an existing node, or -1 for a root of the (single) scene.
struct NodeDesc {
    std::string name;
    Trs trs{};
    int mesh = -1;
    int camera = -1;
    int light = -1;
    int parent = -1;
};

class GltfBuilder {
public:
    explicit GltfBuilder(std::string sceneName = "scene");
    ~GltfBuilder();
    GltfBuilder(GltfBuilder&&) noexcept;
    GltfBuilder& operator=(GltfBuilder&&) noexcept;

    // Each add returns the index of what it added. Bad input throws std::invalid_argument.
    int addMaterial(const MaterialDesc& material);
    // One triangle primitive with u32 indices; its data goes into the single buffer.
    int addMesh(const std::string& name, const MeshData& data, int material);
    int addLight(const LightDesc& light);
    int addCamera(const CameraDesc& camera);
    int addNode(const NodeDesc& node);

    // Conveniences that add a node and return the node index.
    // A mesh named `name` on a node named `name`.
    int addMeshNode(const std::string& name, const MeshData& data, int material,
                    const Trs& trs = {}, int parent = -1);
    int addPointLight(const std::string& name, Vec3 position, float intensityCd,
                      Rgb color = {1, 1, 1});
    int addSpotLight(const std::string& name, Vec3 position, Vec3 direction, float intensityCd,
                     float innerConeAngle, float outerConeAngle, Rgb color = {1, 1, 1});
    int addDirectionalLight(const std::string& name, Vec3 direction, float illuminanceLx,
                            Rgb color = {1, 1, 1});
    // A camera node at `eye` looking at `target` (rotation from Quat::lookRotation).
    int addCameraNode(const CameraDesc& camera, Vec3 eye, Vec3 target, Vec3 up = {0, 1, 0});

    std::vector<uint8_t> toGlb() const;
    std::string toGltfJson() const;
    // Writes GLB for ".glb" and JSON for ".gltf"; throws std::runtime_error naming the path when
    // the extension is neither or the file cannot be written.
    void writeFile(const std::filesystem::path& path) const;

private:
    std::unique_ptr<tinygltf::Model> model_;
};

} // namespace ls
