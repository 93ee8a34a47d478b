// Programmatic glTF 2.0 writer and mesh generators; see gltf_builder.h.
#include "scene/gltf_builder.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <tiny_gltf.h>
#include <utility>

namespace ls {

namespace {

using tinygltf::Value;

// The shortest decimal that reads back as `f`, as a double, so JSON shows 0.725 rather than
// 0.72500002384185791. -0 becomes 0; non-finite values cannot be written to glTF.
double widen(float f) {
    if (!std::isfinite(f)) {
        throw std::invalid_argument("GltfBuilder: non-finite value");
    }
    f += 0.0f;
    std::array<char, 32> text{};
    const auto written = std::to_chars(text.data(), text.data() + text.size(), f);
    double d = 0;
    std::from_chars(text.data(), written.ptr, d);
    return d;
}

std::vector<double> widen(Vec3 v) {
    return {widen(v.x), widen(v.y), widen(v.z)};
}

Value number(float f) {
    return Value(widen(f));
}

Value numbers(Vec3 v) {
    return Value(Value::Array{number(v.x), number(v.y), number(v.z)});
}

void checkIndex(int index, size_t size, const char* what) {
    if (index < -1 || index >= static_cast<int>(size)) {
        throw std::invalid_argument(std::string("GltfBuilder: bad ") + what + " index " +
                                    std::to_string(index));
    }
}

// Appends `bytes` to the single buffer (4-byte aligned) and returns a new accessor over them.
int addAccessor(tinygltf::Model& model, const void* data, size_t bytes, size_t count,
                int componentType, int type, int target) {
    if (model.buffers.empty()) {
        model.buffers.emplace_back();
    }
    auto& buffer = model.buffers.front().data;
    buffer.resize((buffer.size() + 3) / 4 * 4, 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* begin = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), begin, begin + bytes);
    model.bufferViews.push_back(view);

    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model.bufferViews.size()) - 1;
    accessor.componentType = componentType;
    accessor.count = count;
    accessor.type = type;
    model.accessors.push_back(accessor);
    return static_cast<int>(model.accessors.size()) - 1;
}

template <typename T>
int addVertexAccessor(tinygltf::Model& model, const std::vector<T>& values, int type) {
    return addAccessor(model, values.data(), values.size() * sizeof(T), values.size(),
                       TINYGLTF_COMPONENT_TYPE_FLOAT, type, TINYGLTF_TARGET_ARRAY_BUFFER);
}

std::string lightType(PunctualType type) {
    switch (type) {
    case PunctualType::Point:
        return "point";
    case PunctualType::Spot:
        return "spot";
    case PunctualType::Directional:
        return "directional";
    }
    throw std::invalid_argument("GltfBuilder: bad light type");
}

// Any up vector not parallel to `direction` (lights are symmetric about their axis).
Vec3 upFor(Vec3 direction) {
    return std::abs(normalize(direction).y) < 0.9f ? Vec3{0, 1, 0} : Vec3{0, 0, -1};
}

// Keeps extensionsUsed sorted and unique (deterministic output whatever the call order).
void useExtension(tinygltf::Model& model, const std::string& name) {
    auto& used = model.extensionsUsed;
    const auto at = std::lower_bound(used.begin(), used.end(), name);
    if (at == used.end() || *at != name) {
        used.insert(at, name);
    }
}

std::string serialize(const tinygltf::Model& model, bool binary) {
    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/true, binary)) {
        throw std::runtime_error("GltfBuilder: tinygltf could not serialise the model");
    }
    return std::move(out).str();
}

} // namespace

Quat Quat::axisAngle(Vec3 axis, float radians) {
    const Vec3 a = normalize(axis);
    const double half = 0.5 * radians;
    const auto s = static_cast<float>(std::sin(half));
    return {a.x * s, a.y * s, a.z * s, static_cast<float>(std::cos(half))};
}

Quat Quat::lookRotation(Vec3 forward, Vec3 up) {
    const Vec3 f = normalize(forward);
    const Vec3 side = cross(f, up);
    if (length(side) <= 1e-6f * length(up)) {
        throw std::invalid_argument("Quat::lookRotation: forward is zero or parallel to up");
    }
    // Columns of the rotation matrix: local +X = right, +Y = up, +Z = -forward.
    const Vec3 r = normalize(side);
    const Vec3 u = cross(r, f);
    const Vec3 b = -f;
    const double m00 = r.x, m01 = u.x, m02 = b.x;
    const double m10 = r.y, m11 = u.y, m12 = b.y;
    const double m20 = r.z, m21 = u.z, m22 = b.z;
    const double trace = m00 + m11 + m22;
    double x, y, z, w;
    if (trace > 0) {
        const double s = 0.5 / std::sqrt(trace + 1.0);
        w = 0.25 / s, x = (m21 - m12) * s, y = (m02 - m20) * s, z = (m10 - m01) * s;
    } else if (m00 > m11 && m00 > m22) {
        const double s = 2.0 * std::sqrt(1.0 + m00 - m11 - m22);
        w = (m21 - m12) / s, x = 0.25 * s, y = (m01 + m10) / s, z = (m02 + m20) / s;
    } else if (m11 > m22) {
        const double s = 2.0 * std::sqrt(1.0 + m11 - m00 - m22);
        w = (m02 - m20) / s, x = (m01 + m10) / s, y = 0.25 * s, z = (m12 + m21) / s;
    } else {
        const double s = 2.0 * std::sqrt(1.0 + m22 - m00 - m11);
        w = (m10 - m01) / s, x = (m02 + m20) / s, y = (m12 + m21) / s, z = 0.25 * s;
    }
    return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z),
            static_cast<float>(w)};
}

Vec3 Quat::rotate(Vec3 v) const {
    const Vec3 q{x, y, z};
    const Vec3 t = 2.0f * cross(q, v);
    return v + w * t + cross(q, t);
}

MeshData& MeshData::append(const MeshData& other) {
    if (positions.empty()) {
        return *this = other;
    }
    if (normals.empty() != other.normals.empty() || uvs.empty() != other.uvs.empty() ||
        colours.empty() != other.colours.empty()) {
        throw std::invalid_argument("MeshData::append: meshes differ in normals, uvs or colours");
    }
    const auto base = static_cast<uint32_t>(positions.size());
    positions.insert(positions.end(), other.positions.begin(), other.positions.end());
    normals.insert(normals.end(), other.normals.begin(), other.normals.end());
    uvs.insert(uvs.end(), other.uvs.begin(), other.uvs.end());
    colours.insert(colours.end(), other.colours.begin(), other.colours.end());
    for (const uint32_t index : other.indices) {
        indices.push_back(base + index);
    }
    return *this;
}

namespace mesh {

MeshData grid(Vec3 corner, Vec3 e1, Vec3 e2, int n) {
    if (n < 1) {
        throw std::invalid_argument("mesh::grid: n must be at least 1");
    }
    MeshData out;
    const Vec3 normal = normalize(cross(e1, e2));
    const auto side = static_cast<uint32_t>(n) + 1;
    for (uint32_t j = 0; j < side; ++j) {
        for (uint32_t i = 0; i < side; ++i) {
            const float u = static_cast<float>(i) / static_cast<float>(n);
            const float v = static_cast<float>(j) / static_cast<float>(n);
            out.positions.push_back(corner + e1 * u + e2 * v);
            out.normals.push_back(normal);
            out.uvs.push_back({u, v});
        }
    }
    for (uint32_t j = 0; j + 1 < side; ++j) {
        for (uint32_t i = 0; i + 1 < side; ++i) {
            const uint32_t a = j * side + i, b = a + 1, c = b + side, d = a + side;
            out.indices.insert(out.indices.end(), {a, b, c, a, c, d});
        }
    }
    return out;
}

MeshData quad(Vec3 corner, Vec3 e1, Vec3 e2) {
    return grid(corner, e1, e2, 1);
}

MeshData box(Vec3 lo, Vec3 hi, Facing facing, int n) {
    if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) {
        throw std::invalid_argument("mesh::box: lo must be below hi on every axis");
    }
    const Vec3 extent = hi - lo;
    MeshData out;
    for (int axis = 0; axis < 3; ++axis) {
        // (axis, u, v) cyclic, so cross(eu, ev) points along +axis.
        Vec3 eu{}, ev{};
        eu[(axis + 1) % 3] = extent[(axis + 1) % 3];
        ev[(axis + 2) % 3] = extent[(axis + 2) % 3];
        for (const bool high : {false, true}) {
            Vec3 corner = lo;
            corner[axis] = high ? hi[axis] : lo[axis];
            const bool alongAxis = high == (facing == Facing::Outward);
            out.append(alongAxis ? grid(corner, eu, ev, n) : grid(corner, ev, eu, n));
        }
    }
    return out;
}

MeshData unitCube() {
    return box({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f});
}

MeshData uvSphere(float radius, int segments, int rings) {
    if (segments < 3 || rings < 2) {
        throw std::invalid_argument("mesh::uvSphere: needs at least 3 segments and 2 rings");
    }
    MeshData out;
    for (int r = 0; r <= rings; ++r) {
        const double theta = std::numbers::pi * r / rings; // 0 at the +Y pole
        for (int s = 0; s <= segments; ++s) {
            const double phi = 2.0 * std::numbers::pi * (s % segments) / segments;
            std::array<double, 3> n = {std::sin(theta) * std::sin(phi), std::cos(theta),
                                       std::sin(theta) * std::cos(phi)};
            if (r == 0 || r == rings) {
                n = {0, r == 0 ? 1.0 : -1.0, 0};
            }
            const auto scaled = [&](double scale) {
                return Vec3{static_cast<float>(scale * n[0]), static_cast<float>(scale * n[1]),
                            static_cast<float>(scale * n[2])};
            };
            out.positions.push_back(scaled(radius));
            out.normals.push_back(scaled(1.0));
            out.uvs.push_back({static_cast<float>(s) / static_cast<float>(segments),
                               static_cast<float>(r) / static_cast<float>(rings)});
        }
    }
    const auto w = static_cast<uint32_t>(segments) + 1;
    for (uint32_t r = 0; r < static_cast<uint32_t>(rings); ++r) {
        for (uint32_t s = 0; s < static_cast<uint32_t>(segments); ++s) {
            const uint32_t a = r * w + s, b = a + 1, c = b + w, d = a + w;
            if (r != 0) {
                out.indices.insert(out.indices.end(), {a, d, b});
            }
            if (r + 1 != static_cast<uint32_t>(rings)) {
                out.indices.insert(out.indices.end(), {b, d, c});
            }
        }
    }
    return out;
}

MeshData icosphere(float radius, int subdivisions) {
    if (subdivisions < 0) {
        throw std::invalid_argument("mesh::icosphere: subdivisions must not be negative");
    }
    const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
    std::vector<Vec3> unit = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                              {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                              {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (Vec3& p : unit) {
        p = normalize(p);
    }
    std::vector<uint32_t> faces = {0, 11, 5, 0, 5,  1,  0,  1,  7,  0,  7, 10, 0, 10, 11,
                                   1, 5,  9, 5, 11, 4,  11, 10, 2,  10, 7, 6,  7, 1,  8,
                                   3, 9,  4, 3, 4,  2,  3,  2,  6,  3,  6, 8,  3, 8,  9,
                                   4, 9,  5, 2, 4,  11, 6,  2,  10, 8,  6, 7,  9, 8,  1};
    for (int level = 0; level < subdivisions; ++level) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoints;
        const auto midpoint = [&](uint32_t a, uint32_t b) {
            const auto [it, added] =
                midpoints.try_emplace(std::minmax(a, b), static_cast<uint32_t>(unit.size()));
            if (added) {
                unit.push_back(normalize(unit[a] + unit[b]));
            }
            return it->second;
        };
        std::vector<uint32_t> finer;
        finer.reserve(faces.size() * 4);
        for (size_t f = 0; f < faces.size(); f += 3) {
            const uint32_t a = faces[f], b = faces[f + 1], c = faces[f + 2];
            const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            finer.insert(finer.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        faces = std::move(finer);
    }
    MeshData out;
    out.normals = unit;
    for (const Vec3& p : unit) {
        out.positions.push_back(p * radius);
    }
    out.indices = std::move(faces);
    return out;
}

} // namespace mesh

MaterialDesc MaterialDesc::lambert(std::string name, Rgb albedo) {
    MaterialDesc m;
    m.name = std::move(name);
    m.baseColor = albedo;
    m.metallic = 0.0f;
    m.roughness = 1.0f;
    m.specular = 0.0f;
    m.specularColor = Rgb{0, 0, 0};
    return m;
}

MaterialDesc MaterialDesc::emitter(std::string name, float strength, Rgb albedo) {
    MaterialDesc m = lambert(std::move(name), albedo);
    m.emissiveFactor = {1, 1, 1};
    m.emissiveStrength = strength;
    return m;
}

MaterialDesc MaterialDesc::mirror(std::string name, Rgb reflectance) {
    MaterialDesc m;
    m.name = std::move(name);
    m.baseColor = reflectance;
    m.metallic = 1.0f;
    m.roughness = 0.0f;
    return m;
}

MaterialDesc MaterialDesc::glass(std::string name, float ior, float thickness) {
    MaterialDesc m;
    m.name = std::move(name);
    m.metallic = 0.0f;
    m.roughness = 0.0f;
    m.transmission = 1.0f;
    m.ior = ior;
    m.volumeThickness = thickness;
    return m;
}

GltfBuilder::GltfBuilder(std::string sceneName) : model_(std::make_unique<tinygltf::Model>()) {
    model_->asset.version = "2.0";
    model_->asset.generator = "lightscope GltfBuilder";
    model_->defaultScene = 0;
    model_->scenes.emplace_back().name = std::move(sceneName);
}

GltfBuilder::~GltfBuilder() = default;
GltfBuilder::GltfBuilder(GltfBuilder&&) noexcept = default;
GltfBuilder& GltfBuilder::operator=(GltfBuilder&&) noexcept = default;

int GltfBuilder::addMaterial(const MaterialDesc& desc) {
    tinygltf::Material m;
    m.name = desc.name;
    m.pbrMetallicRoughness.baseColorFactor = widen(desc.baseColor);
    m.pbrMetallicRoughness.baseColorFactor.push_back(1.0);
    m.pbrMetallicRoughness.metallicFactor = widen(desc.metallic);
    m.pbrMetallicRoughness.roughnessFactor = widen(desc.roughness);
    m.emissiveFactor = widen(desc.emissiveFactor);
    m.doubleSided = desc.doubleSided;
    const auto extension = [&](const std::string& name, Value::Object fields) {
        m.extensions[name] = Value(std::move(fields));
        useExtension(*model_, name);
    };
    if (desc.emissiveStrength != 1.0f) {
        extension("KHR_materials_emissive_strength",
                  {{"emissiveStrength", number(desc.emissiveStrength)}});
    }
    if (desc.transmission > 0.0f) {
        extension("KHR_materials_transmission",
                  {{"transmissionFactor", number(desc.transmission)}});
    }
    if (desc.ior) {
        extension("KHR_materials_ior", {{"ior", number(*desc.ior)}});
    }
    if (desc.volumeThickness > 0.0f) {
        extension("KHR_materials_volume", {{"thicknessFactor", number(desc.volumeThickness)}});
    }
    if (desc.specular || desc.specularColor) {
        Value::Object fields;
        if (desc.specular) {
            fields["specularFactor"] = number(*desc.specular);
        }
        if (desc.specularColor) {
            fields["specularColorFactor"] = numbers(*desc.specularColor);
        }
        extension("KHR_materials_specular", std::move(fields));
    }
    model_->materials.push_back(std::move(m));
    return static_cast<int>(model_->materials.size()) - 1;
}

int GltfBuilder::addMesh(const std::string& name, const MeshData& data, int material) {
    checkIndex(material, model_->materials.size(), "material");
    const size_t count = data.positions.size();
    if (count == 0 || data.indices.empty() || data.indices.size() % 3 != 0 ||
        (!data.normals.empty() && data.normals.size() != count) ||
        (!data.uvs.empty() && data.uvs.size() != count) ||
        (!data.colours.empty() && data.colours.size() != count)) {
        throw std::invalid_argument("GltfBuilder::addMesh: inconsistent mesh data for " + name);
    }
    for (const uint32_t index : data.indices) {
        if (index >= count) {
            throw std::invalid_argument("GltfBuilder::addMesh: index out of range in " + name);
        }
    }
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.material = material;

    const int position = addVertexAccessor(*model_, data.positions, TINYGLTF_TYPE_VEC3);
    Bounds3 bounds;
    for (const Vec3& p : data.positions) {
        bounds.add(p);
    }
    // Exact float values: validators compare min/max with the stored float32 data.
    model_->accessors[position].minValues = {bounds.lo.x, bounds.lo.y, bounds.lo.z};
    model_->accessors[position].maxValues = {bounds.hi.x, bounds.hi.y, bounds.hi.z};
    primitive.attributes["POSITION"] = position;
    if (!data.normals.empty()) {
        primitive.attributes["NORMAL"] =
            addVertexAccessor(*model_, data.normals, TINYGLTF_TYPE_VEC3);
    }
    if (!data.uvs.empty()) {
        primitive.attributes["TEXCOORD_0"] =
            addVertexAccessor(*model_, data.uvs, TINYGLTF_TYPE_VEC2);
    }
    if (!data.colours.empty()) {
        primitive.attributes["COLOR_0"] =
            addVertexAccessor(*model_, data.colours, TINYGLTF_TYPE_VEC3);
    }
    primitive.indices =
        addAccessor(*model_, data.indices.data(), data.indices.size() * sizeof(uint32_t),
                    data.indices.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                    TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    tinygltf::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(std::move(primitive));
    model_->meshes.push_back(std::move(mesh));
    return static_cast<int>(model_->meshes.size()) - 1;
}

int GltfBuilder::addLight(const LightDesc& desc) {
    tinygltf::Light light;
    light.name = desc.name;
    light.type = lightType(desc.type);
    light.color = widen(desc.color);
    light.intensity = widen(desc.intensity);
    light.range = widen(desc.range);
    if (desc.type == PunctualType::Spot) {
        light.spot.innerConeAngle = widen(desc.innerConeAngle);
        light.spot.outerConeAngle = widen(desc.outerConeAngle);
    }
    model_->lights.push_back(std::move(light));
    useExtension(*model_, "KHR_lights_punctual");
    return static_cast<int>(model_->lights.size()) - 1;
}

int GltfBuilder::addCamera(const CameraDesc& desc) {
    tinygltf::Camera camera;
    camera.name = desc.name;
    camera.type = "perspective";
    camera.perspective.yfov = widen(desc.yfov);
    camera.perspective.aspectRatio = widen(desc.aspectRatio);
    camera.perspective.znear = widen(desc.znear);
    camera.perspective.zfar = widen(desc.zfar);
    model_->cameras.push_back(std::move(camera));
    return static_cast<int>(model_->cameras.size()) - 1;
}

int GltfBuilder::addNode(const NodeDesc& desc) {
    checkIndex(desc.mesh, model_->meshes.size(), "mesh");
    checkIndex(desc.camera, model_->cameras.size(), "camera");
    checkIndex(desc.light, model_->lights.size(), "light");
    checkIndex(desc.parent, model_->nodes.size(), "parent node");
    tinygltf::Node node;
    node.name = desc.name;
    node.mesh = desc.mesh;
    node.camera = desc.camera;
    const Trs& trs = desc.trs;
    const Quat& q = trs.rotation;
    if (trs.translation.x != 0 || trs.translation.y != 0 || trs.translation.z != 0) {
        node.translation = widen(trs.translation);
    }
    if (q.x != 0 || q.y != 0 || q.z != 0 || q.w != 1) {
        node.rotation = {widen(q.x), widen(q.y), widen(q.z), widen(q.w)};
    }
    if (trs.scale.x != 1 || trs.scale.y != 1 || trs.scale.z != 1) {
        node.scale = widen(trs.scale);
    }
    if (desc.light >= 0) {
        node.extensions["KHR_lights_punctual"] = Value(Value::Object{{"light", Value(desc.light)}});
    }
    model_->nodes.push_back(std::move(node));
    const int index = static_cast<int>(model_->nodes.size()) - 1;
    auto& siblings =
        desc.parent < 0 ? model_->scenes.front().nodes : model_->nodes[desc.parent].children;
    siblings.push_back(index);
    return index;
}

int GltfBuilder::addMeshNode(const std::string& name, const MeshData& data, int material,
                             const Trs& trs, int parent) {
    return addNode(
        {.name = name, .trs = trs, .mesh = addMesh(name, data, material), .parent = parent});
}

int GltfBuilder::addPointLight(const std::string& name, Vec3 position, float intensityCd,
                               Rgb color) {
    const int light = addLight({.name = name, .color = color, .intensity = intensityCd});
    return addNode({.name = name, .trs = {.translation = position}, .light = light});
}

int GltfBuilder::addSpotLight(const std::string& name, Vec3 position, Vec3 direction,
                              float intensityCd, float innerConeAngle, float outerConeAngle,
                              Rgb color) {
    const int light = addLight({.name = name,
                                .type = PunctualType::Spot,
                                .color = color,
                                .intensity = intensityCd,
                                .innerConeAngle = innerConeAngle,
                                .outerConeAngle = outerConeAngle});
    const Trs trs{.translation = position,
                  .rotation = Quat::lookRotation(direction, upFor(direction))};
    return addNode({.name = name, .trs = trs, .light = light});
}

int GltfBuilder::addDirectionalLight(const std::string& name, Vec3 direction, float illuminanceLx,
                                     Rgb color) {
    const int light = addLight({.name = name,
                                .type = PunctualType::Directional,
                                .color = color,
                                .intensity = illuminanceLx});
    const Trs trs{.rotation = Quat::lookRotation(direction, upFor(direction))};
    return addNode({.name = name, .trs = trs, .light = light});
}

int GltfBuilder::addCameraNode(const CameraDesc& camera, Vec3 eye, Vec3 target, Vec3 up) {
    const Trs trs{.translation = eye, .rotation = Quat::lookRotation(target - eye, up)};
    return addNode({.name = camera.name, .trs = trs, .camera = addCamera(camera)});
}

std::vector<uint8_t> GltfBuilder::toGlb() const {
    const std::string bytes = serialize(*model_, true);
    return {bytes.begin(), bytes.end()};
}

std::string GltfBuilder::toGltfJson() const {
    return serialize(*model_, false);
}

void GltfBuilder::writeFile(const std::filesystem::path& path) const {
    const auto extension = path.extension();
    if (extension != ".glb" && extension != ".gltf") {
        throw std::runtime_error("GltfBuilder::writeFile: extension must be .glb or .gltf: " +
                                 path.string());
    }
    const std::string bytes = serialize(*model_, extension == ".glb");
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    file.close();
    if (!file) {
        throw std::runtime_error("GltfBuilder::writeFile: cannot write " + path.string());
    }
}

} // namespace ls
