// The glTF loader's entry points and the node walk: parse, check extensions, convert materials,
// then visit the scene's node trees in order, turning mesh nodes into Objects and Shapes, light
// links into Lights and camera links into Cameras; emissive objects become lights last.
#include "scene/gltf_loader.h"

#include "scene/gltf_camera.h"
#include "scene/gltf_diagnostics.h"
#include "scene/gltf_instancing.h"
#include "scene/gltf_lights.h"
#include "scene/gltf_material.h"
#include "scene/gltf_mesh.h"
#include "scene/gltf_parse.h"
#include "scene/gltf_transform.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <new>
#include <string_view>

namespace ls {

namespace {

using gltf::describe;
using gltf::Diagnostics;
using gltf::Transform;

// The one list of the extensions the loader applies. KHR_mesh_quantization needs nothing more than
// the accessor reader's integer and normalized components (gltf_accessor.h).
constexpr std::string_view kSupportedExtensions[] = {
    "KHR_lights_punctual",        "KHR_materials_emissive_strength",
    "KHR_materials_transmission", "KHR_materials_ior",
    "KHR_materials_volume",       "KHR_materials_specular",
    "KHR_texture_transform",      "KHR_mesh_quantization",
    "EXT_mesh_gpu_instancing",    "KHR_materials_clearcoat",
    "KHR_materials_anisotropy",
};

bool isSupported(std::string_view extension) {
    return std::find(std::begin(kSupportedExtensions), std::end(kSupportedExtensions), extension) !=
           std::end(kSupportedExtensions);
}

// The unsupported names of `names`, each once, in file order.
std::vector<std::string> unsupported(const std::vector<std::string>& names) {
    std::vector<std::string> out;
    for (const std::string& name : names) {
        if (!isSupported(name) && std::find(out.begin(), out.end(), name) == out.end()) {
            out.push_back(name);
        }
    }
    return out;
}

// Refuses a file that requires what the loader cannot apply (one line naming every such
// extension) and warns once per unsupported extension it merely uses.
void checkExtensions(const tinygltf::Model& model, const Diagnostics& diag) {
    if (const std::vector<std::string> required = unsupported(model.extensionsRequired);
        !required.empty()) {
        diag.fail(fmt::format("requires the unsupported extension{} {}",
                              required.size() == 1 ? "" : "s", fmt::join(required, ", ")),
                  "extensionsRequired");
    }
    for (const std::string& name : unsupported(model.extensionsUsed)) {
        diag.warn(fmt::format("extension {} is not supported; ignored", name), "extensionsUsed");
    }
}

// The root nodes: those of the default scene (or scene 0), or every node that is nobody's child
// when the file has no scenes.
std::vector<int> rootNodes(const tinygltf::Model& model, const Diagnostics& diag) {
    const int scene = model.defaultScene;
    if (scene != -1 && (scene < 0 || static_cast<size_t>(scene) >= model.scenes.size())) {
        diag.fail(fmt::format("default scene {} does not exist", scene), "scene");
    }
    if (!model.scenes.empty()) {
        return model.scenes[static_cast<size_t>(std::max(scene, 0))].nodes;
    }
    std::vector<bool> isChild(model.nodes.size());
    for (const tinygltf::Node& node : model.nodes) {
        for (const int child : node.children) {
            if (child >= 0 && static_cast<size_t>(child) < isChild.size()) {
                isChild[static_cast<size_t>(child)] = true;
            }
        }
    }
    std::vector<int> roots;
    for (size_t i = 0; i < isChild.size(); ++i) {
        if (!isChild[i]) {
            roots.push_back(static_cast<int>(i));
        }
    }
    return roots;
}

// Builds the Scene from the parsed model.
class SceneBuilder {
public:
    SceneBuilder(const tinygltf::Model& model, const Diagnostics& diag, Scene& scene)
        : model_(model), diag_(diag), scene_(scene),
          defaultMaterial_(static_cast<MaterialId>(model.materials.size())) {}

    void build() {
        scene_.materials = gltf::convertMaterials(model_, diag_, scene_.textures);
        walkNodes();
        const bool usesDefault =
            std::any_of(scene_.shapes.begin(), scene_.shapes.end(),
                        [&](const Shape& shape) { return shape.material == defaultMaterial_; });
        if (usesDefault || scene_.materials.empty()) {
            Material fallback; // the glTF default material
            fallback.name = "default";
            scene_.materials.push_back(std::move(fallback));
        }
        gltf::appendEmissiveLights(scene_);
        for (const Shape& shape : scene_.shapes) {
            for (const Vec3& p : shape.positions) {
                scene_.bounds.add(p);
            }
        }
    }

private:
    struct Pending {
        int node;
        Transform parentWorld;
        std::string parent; // where the node is referenced, for messages
    };

    // Depth first in glTF order, so that ids follow the file.
    void walkNodes() {
        std::vector<Pending> stack;
        const std::vector<int> roots = rootNodes(model_, diag_);
        for (auto it = roots.rbegin(); it != roots.rend(); ++it) {
            stack.push_back({*it, Transform(), "scene root nodes"});
        }
        std::vector<bool> visited(model_.nodes.size());
        while (!stack.empty()) {
            const Pending pending = std::move(stack.back());
            stack.pop_back();
            if (pending.node < 0 || static_cast<size_t>(pending.node) >= model_.nodes.size()) {
                diag_.fail(fmt::format("node {} does not exist", pending.node), pending.parent);
            }
            const auto index = static_cast<size_t>(pending.node);
            const tinygltf::Node& node = model_.nodes[index];
            const std::string where = describe("node", index, node.name);
            if (visited[index]) {
                diag_.fail("node reached twice (a cycle, or more than one parent)", where);
            }
            visited[index] = true;
            const Transform world = pending.parentWorld * gltf::localTransform(node, diag_, where);
            if (!world.isFinite()) {
                diag_.fail("world transform is not finite", where);
            }
            visit(node, pending.node, world, where);
            for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) {
                stack.push_back({*it, world, fmt::format("children of {}", where)});
            }
        }
    }

    void visit(const tinygltf::Node& node, int index, const Transform& world,
               const std::string& where) {
        if (node.mesh >= 0) {
            addObject(node, index, world, where);
        }
        if (std::optional<Light> light =
                gltf::punctualLight(model_, node, index, world, diag_, where)) {
            scene_.lights.push_back(std::move(*light));
        }
        if (node.camera >= 0) {
            scene_.cameras.push_back(gltf::nodeCamera(model_, node, world, diag_, where));
        }
    }

    // One Object for a mesh node, or one per instance of EXT_mesh_gpu_instancing ("name [i]").
    void addObject(const tinygltf::Node& node, int index, const Transform& world,
                   const std::string& where) {
        const auto mesh = static_cast<size_t>(node.mesh);
        if (mesh >= model_.meshes.size()) {
            diag_.fail(fmt::format("mesh {} does not exist", mesh), where);
        }
        if (node.skin >= 0) {
            diag_.warn("skinning is not supported; the mesh is used as is", where);
        }
        const std::string& meshName = model_.meshes[mesh].name;
        const std::string name = !node.name.empty() ? node.name
                                 : !meshName.empty()
                                     ? meshName
                                     : fmt::format("object {}", scene_.objects.size());
        const auto instances = gltf::instanceTransforms(model_, node, diag_, where);
        if (!instances) {
            addInstance(name, index, mesh, world, where);
            return;
        }
        for (size_t i = 0; i < instances->size(); ++i) {
            addInstance(fmt::format("{} [{}]", name, i), index, mesh, world * (*instances)[i],
                        fmt::format("instance {} of {}", i, where));
        }
    }

    void addInstance(std::string name, int node, size_t mesh, const Transform& world,
                     const std::string& where) {
        if (!world.isFinite()) {
            diag_.fail("world transform is not finite", where);
        }
        const auto id = static_cast<ObjectId>(scene_.objects.size());
        Object object;
        object.name = std::move(name);
        object.gltfNode = node;
        scene_.objects.push_back(std::move(object));
        gltf::appendMeshShapes(model_, mesh, world, id, defaultMaterial_, diag_, where, scene_);
    }

    const tinygltf::Model& model_;
    const Diagnostics& diag_;
    Scene& scene_;
    MaterialId defaultMaterial_; // appended after the glTF materials when a primitive has none
};

bool hasGlbExtension(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension == ".glb";
}

} // namespace

Scene loadGltfFile(const std::string& path) {
    std::vector<uint8_t> bytes;
    std::string reason;
    if (!gltf::readFile(path, bytes, reason)) {
        gltf::fail(path, fmt::format("cannot read the file: {}", reason));
    }
    if (hasGlbExtension(path) && !gltf::isGlb(bytes)) {
        gltf::fail(path, "not a GLB file: the 'glTF' magic is missing");
    }
    const std::string dir = std::filesystem::path(path).parent_path().string();
    return loadGltfMemory(bytes, path, dir.empty() ? "." : dir);
}

Scene loadGltfMemory(std::span<const uint8_t> bytes, const std::string& name,
                     const std::string& baseDir) {
    Scene scene;
    scene.source = name;
    const Diagnostics diag(name, scene.warnings);
    try {
        const tinygltf::Model model = gltf::parseGltf(bytes, baseDir, diag);
        checkExtensions(model, diag);
        SceneBuilder(model, diag, scene).build();
    } catch (const std::bad_alloc&) {
        diag.fail("out of memory while loading");
    }
    return scene;
}

} // namespace ls
