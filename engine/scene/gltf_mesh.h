// Mesh instances to world-space Shapes: every triangle primitive (list, strip or fan, indexed or
// not) becomes one Shape with world positions, unit normals (transformed; flat, with unshared
// vertices, when NORMAL is absent), TEXCOORD_0 and TEXCOORD_1, and tangents (the file's TANGENT,
// else computed where the material has a normal map); mirroring transforms flip the winding.
#pragma once

#include "scene/gltf_diagnostics.h"
#include "scene/gltf_transform.h"
#include "scene/scene.h"

#include <string_view>
#include <tiny_gltf.h>

namespace ls::gltf {

// Appends one Shape per triangle primitive of mesh `mesh` (an index into model.meshes) placed by
// `world` to scene.shapes and to scene.objects[object].shapes. Primitives without a material get
// `defaultMaterial`; points and lines are skipped with a warning. scene.materials must hold the
// glTF materials already. `where` names the instancing
// node.
void appendMeshShapes(const tinygltf::Model& model, size_t mesh, const Transform& world,
                      ObjectId object, MaterialId defaultMaterial, const Diagnostics& diag,
                      std::string_view where, Scene& scene);

} // namespace ls::gltf
