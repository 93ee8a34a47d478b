// glTF materials to Materials: metallic-roughness factors and textures, emission with
// KHR_materials_emissive_strength, KHR_materials_transmission, _ior, _volume (thickness and
// attenuation), _specular (factors and textures), _clearcoat (factors), _anisotropy (factors),
// doubleSided, the normal map and the alpha mode; every texture with its coordinates
// (gltf_texture_ref.h).
#pragma once

#include "scene/gltf_diagnostics.h"
#include "scene/scene.h"

#include <tiny_gltf.h>
#include <vector>

namespace ls::gltf {

// The materials in glTF order (MaterialId = glTF material index). The textures they use are
// decoded once per (texture, colour space) and appended to `textures`.
std::vector<Material> convertMaterials(const tinygltf::Model& model, const Diagnostics& diag,
                                       std::vector<Texture>& textures);

} // namespace ls::gltf
