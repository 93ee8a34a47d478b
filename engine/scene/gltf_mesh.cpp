// Triangle primitives to world-space Shapes; see gltf_mesh.h.
#include "scene/gltf_mesh.h"

#include "scene/gltf_accessor.h"
#include "scene/tangents.h"

#include <array>
#include <fmt/format.h>
#include <numeric>
#include <optional>
#include <utility>

namespace ls::gltf {

namespace {

// The triangles of `mode` over the vertex sequence `order` (glTF 2.0, section 3.7.2.1), with the
// winding reversed when `flip` is set.
std::vector<uint32_t> triangulate(std::vector<uint32_t> order, int mode, bool flip) {
    std::vector<uint32_t> triangles;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        triangles = std::move(order);
    } else {
        triangles.reserve(order.size() < 3 ? 0 : 3 * (order.size() - 2));
        for (size_t i = 0; i + 2 < order.size(); ++i) {
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                const size_t odd = i % 2;
                triangles.insert(triangles.end(),
                                 {order[i], order[i + 1 + odd], order[i + 2 - odd]});
            } else {
                triangles.insert(triangles.end(), {order[i + 1], order[i + 2], order[0]});
            }
        }
    }
    if (flip) {
        for (size_t t = 0; t < triangles.size(); t += 3) {
            std::swap(triangles[t + 1], triangles[t + 2]);
        }
    }
    return triangles;
}

// Area-weighted vertex normals (unnormalised sums of the triangles' cross products).
std::vector<Vec3> normalSums(const std::vector<Vec3>& positions,
                             const std::vector<uint32_t>& indices) {
    std::vector<Vec3> sums(positions.size());
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
        const Vec3 n = cross(positions[b] - positions[a], positions[c] - positions[a]);
        sums[a] += n;
        sums[b] += n;
        sums[c] += n;
    }
    return sums;
}

// Replaces every normal that is not unit length (missing, zero or non-finite) by the smooth
// normal of the triangles around its vertex, or +Z where those have no area.
void repairNormals(const Shape& shape, std::vector<Vec3>& normals) {
    std::vector<Vec3> sums;
    for (size_t i = 0; i < normals.size(); ++i) {
        if (isUnitVector(normals[i])) {
            continue;
        }
        if (sums.empty()) {
            sums = normalSums(shape.positions, shape.indices);
        }
        const Vec3 smooth = normalize(sums[i]);
        normals[i] = isUnitVector(smooth) ? smooth : Vec3{0, 0, 1};
    }
}

// Flat normals, as glTF asks for when NORMAL is absent: every corner gets its triangle's normal.
// A vertex shared by triangles facing different ways is copied once per direction; coplanar
// neighbours keep sharing it. Degenerate triangles face +Z.
void makeFlat(Shape& shape) {
    constexpr uint32_t kNone = 0xFFFFFFFFu;
    const size_t original = shape.positions.size();
    shape.normals.assign(original, Vec3{});
    std::vector<uint32_t> nextCopy(original, kNone); // chains of copies of one vertex
    std::vector<bool> assigned(original, false);
    const auto copyVertex = [&](uint32_t v) {
        const auto copy = static_cast<uint32_t>(shape.positions.size());
        shape.positions.push_back(shape.positions[v]);
        if (!shape.uvs.empty()) {
            shape.uvs.push_back(shape.uvs[v]);
        }
        if (!shape.uvs1.empty()) {
            shape.uvs1.push_back(shape.uvs1[v]);
        }
        shape.normals.emplace_back();
        nextCopy.push_back(kNone);
        return copy;
    };
    for (size_t t = 0; t + 2 < shape.indices.size(); t += 3) {
        uint32_t* tri = &shape.indices[t];
        const Vec3 n = normalize(cross(shape.positions[tri[1]] - shape.positions[tri[0]],
                                       shape.positions[tri[2]] - shape.positions[tri[0]]));
        const Vec3 face = isUnitVector(n) ? n : Vec3{0, 0, 1};
        for (int k = 0; k < 3; ++k) {
            uint32_t v = tri[k];
            if (!assigned[v]) {
                assigned[v] = true;
                shape.normals[v] = face;
                continue;
            }
            uint32_t last = v;
            while (v != kNone && dot(shape.normals[v], face) < 1 - 1e-6f) {
                last = v;
                v = nextCopy[v];
            }
            if (v == kNone) {
                v = copyVertex(tri[k]);
                nextCopy[last] = v;
                shape.normals[v] = face;
            }
            tri[k] = v;
        }
    }
}

int attribute(const tinygltf::Primitive& primitive, const std::string& name) {
    const auto it = primitive.attributes.find(name);
    return it == primitive.attributes.end() ? -1 : it->second;
}

std::vector<Vec3> worldPositions(const tinygltf::Model& model, int accessor, const Transform& world,
                                 const Diagnostics& diag, std::string_view where) {
    std::vector<Vec3> positions = readVec3Accessor(model, accessor, "POSITION", diag, where);
    for (size_t i = 0; i < positions.size(); ++i) {
        const Vec3 p = positions[i];
        if (!isFinite(p)) {
            diag.fail(fmt::format("position {} is not finite ({}, {}, {})", i, p.x, p.y, p.z),
                      fmt::format("accessor {} (POSITION), {}", accessor, where));
        }
        positions[i] = world.point(p);
        if (!isFinite(positions[i])) {
            diag.fail(fmt::format("position {} overflows in world space", i),
                      fmt::format("accessor {} (POSITION), {}", accessor, where));
        }
    }
    return positions;
}

// The vertex sequence of the primitive: its indices, checked against the vertex count, or
// 0..count-1 when it has none.
std::vector<uint32_t> vertexOrder(const tinygltf::Model& model,
                                  const tinygltf::Primitive& primitive, size_t vertexCount,
                                  const Diagnostics& diag, std::string_view where) {
    if (primitive.indices < 0) {
        std::vector<uint32_t> order(vertexCount);
        std::iota(order.begin(), order.end(), 0u);
        return order;
    }
    std::vector<uint32_t> order = readIndexAccessor(model, primitive.indices, diag, where);
    for (size_t i = 0; i < order.size(); ++i) {
        if (order[i] >= vertexCount) {
            diag.fail(fmt::format("index {} at position {} is out of range for {} vertices",
                                  order[i], i, vertexCount),
                      fmt::format("accessor {} (indices), {}", primitive.indices, where));
        }
    }
    return order;
}

// A Shape for one triangle primitive; nothing (with a warning) when it has nothing to draw.
std::optional<Shape> convertPrimitive(const tinygltf::Model& model,
                                      const tinygltf::Primitive& primitive, const Transform& world,
                                      const Diagnostics& diag, std::string_view where) {
    Shape shape;
    const int position = attribute(primitive, "POSITION");
    if (position < 0) {
        diag.warn("primitive without POSITION skipped", where);
        return std::nullopt;
    }
    shape.positions = worldPositions(model, position, world, diag, where);
    const size_t vertexCount = shape.positions.size();

    std::vector<uint32_t> order = vertexOrder(model, primitive, vertexCount, diag, where);
    if (primitive.mode == TINYGLTF_MODE_TRIANGLES && order.size() % 3 != 0) {
        diag.fail(fmt::format("triangle list of {} vertices is not a multiple of 3", order.size()),
                  where);
    }
    shape.indices = triangulate(std::move(order), primitive.mode, world.determinant() < 0);
    if (shape.indices.empty()) {
        diag.warn("primitive has no triangles; skipped", where);
        return std::nullopt;
    }

    const auto checkCount = [&](const char* name, size_t count) {
        if (count != vertexCount) {
            diag.fail(
                fmt::format("{} has {} elements but POSITION has {}", name, count, vertexCount),
                where);
        }
    };
    if (const int uv = attribute(primitive, "TEXCOORD_0"); uv >= 0) {
        shape.uvs = readVec2Accessor(model, uv, "TEXCOORD_0", diag, where);
        checkCount("TEXCOORD_0", shape.uvs.size());
    }
    if (const int uv = attribute(primitive, "TEXCOORD_1"); uv >= 0) {
        shape.uvs1 = readVec2Accessor(model, uv, "TEXCOORD_1", diag, where);
        checkCount("TEXCOORD_1", shape.uvs1.size());
    }
    const int normal = attribute(primitive, "NORMAL");
    if (normal < 0) {
        makeFlat(shape);
        return shape;
    }
    const std::vector<Vec3> local = readVec3Accessor(model, normal, "NORMAL", diag, where);
    checkCount("NORMAL", local.size());
    const Mat3d normalMatrix = world.normalMatrix();
    shape.normals.resize(vertexCount);
    for (size_t i = 0; i < vertexCount; ++i) {
        shape.normals[i] = normalize(normalMatrix(local[i]));
    }
    repairNormals(shape, shape.normals);
    return shape;
}

// The file's TANGENT in world space (a mirroring transform flips the bitangent sign), or nothing
// when the primitive has none or its normals were computed (glTF then ignores TANGENT).
std::optional<std::vector<Tangent>> fileTangents(const tinygltf::Model& model,
                                                 const tinygltf::Primitive& primitive,
                                                 const Transform& world, const Shape& shape,
                                                 const Diagnostics& diag, std::string_view where) {
    const int tangent = attribute(primitive, "TANGENT");
    if (tangent < 0 || attribute(primitive, "NORMAL") < 0) {
        return std::nullopt;
    }
    const std::vector<std::array<float, 4>> local =
        readVec4Accessor(model, tangent, "TANGENT", diag, where);
    if (local.size() != shape.positions.size()) {
        diag.fail(fmt::format("TANGENT has {} elements but POSITION has {}", local.size(),
                              shape.positions.size()),
                  where);
    }
    const Mat3d linear = world.linear();
    const float mirror = world.determinant() < 0 ? -1.0f : 1.0f;
    std::vector<Tangent> out(local.size());
    for (size_t i = 0; i < local.size(); ++i) {
        const Vec3 n = shape.normals[i];
        const Vec3 t = linear(Vec3{local[i][0], local[i][1], local[i][2]});
        // Gram-Schmidt: quantised or transformed tangents need not be orthogonal to the normal.
        out[i].direction = normalize(t - n * dot(n, t));
        if (!isUnitVector(out[i].direction)) {
            out[i].direction = Frame(n).t;
        }
        out[i].sign = (local[i][3] < 0 ? -1.0f : 1.0f) * mirror;
    }
    return out;
}

// The shape's tangents: the file's whenever it has them (normal maps and anisotropy read them),
// else computed from the texture coordinates a normal map reads. Without those the map cannot
// be used (warned; no tangents).
void addTangents(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                 const Transform& world, const Material& material, const Diagnostics& diag,
                 std::string_view where, Shape& shape) {
    if (auto tangents = fileTangents(model, primitive, world, shape, diag, where)) {
        shape.tangents = std::move(*tangents);
        return;
    }
    if (!material.normalTexture.present()) {
        return;
    }
    const int set = material.normalTexture.texCoord;
    const std::vector<Vec2>& uvs = set == 1 ? shape.uvs1 : shape.uvs;
    if (uvs.empty()) {
        diag.warn(fmt::format("normalTexture reads TEXCOORD_{}, which the primitive lacks; "
                              "normal map ignored",
                              set),
                  where);
        return;
    }
    shape.tangents = computeTangents(shape.positions, shape.normals, uvs, shape.indices);
}

} // namespace

void appendMeshShapes(const tinygltf::Model& model, size_t mesh, const Transform& world,
                      ObjectId object, MaterialId defaultMaterial, const Diagnostics& diag,
                      std::string_view where, Scene& scene) {
    const tinygltf::Mesh& gltfMesh = model.meshes[mesh];
    for (size_t p = 0; p < gltfMesh.primitives.size(); ++p) {
        const tinygltf::Primitive& primitive = gltfMesh.primitives[p];
        const std::string at =
            fmt::format("{} primitive {}, {}", describe("mesh", mesh, gltfMesh.name), p, where);
        if (primitive.mode < TINYGLTF_MODE_POINTS || primitive.mode > TINYGLTF_MODE_TRIANGLE_FAN) {
            diag.fail(fmt::format("unknown primitive mode {}", primitive.mode), at);
        }
        if (primitive.mode < TINYGLTF_MODE_TRIANGLES) {
            diag.warn("point and line primitives are skipped", at);
            continue;
        }
        if (primitive.material >= 0 &&
            static_cast<size_t>(primitive.material) >= model.materials.size()) {
            diag.fail(fmt::format("material {} does not exist", primitive.material), at);
        }
        std::optional<Shape> shape = convertPrimitive(model, primitive, world, diag, at);
        if (!shape) {
            continue;
        }
        shape->object = object;
        shape->material =
            primitive.material < 0 ? defaultMaterial : static_cast<MaterialId>(primitive.material);
        const Material none;
        addTangents(model, primitive, world,
                    primitive.material >= 0 ? scene.materials[shape->material] : none, diag, at,
                    *shape);
        scene.objects[object].shapes.push_back(static_cast<uint32_t>(scene.shapes.size()));
        scene.shapes.push_back(std::move(*shape));
    }
}

} // namespace ls::gltf
