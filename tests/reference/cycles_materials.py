"""Rebuilds each material Blender's glTF importer made as the Cycles node tree that renders the
glTF material exactly, read from the .gltf itself (Blender 3.4, run inside Blender). The importer
approximates: its Principled BSDF v1 has a Burley diffuse and a specular layer where the glTF says
Lambert and specularFactor 0, it leaves alphaMode MASK to Eevee's blend mode (Cycles would blend
by alpha instead of cutting off), it does not read KHR_materials_anisotropy, and it sets emission
in nits where Cycles renders W/(m^2 sr).

Only the kinds of material the reference scenes use are rebuilt; any other raises."""

import math

import bpy

from scenes import LUMENS_PER_WATT

UV_MAP = "UVMap"  # the importer's name for TEXCOORD_0


class _Tree:
    """Node creation and linking in one material's emptied node tree."""

    def __init__(self, material):
        material.use_nodes = True
        self.tree = material.node_tree
        self.tree.nodes.clear()

    def node(self, kind, props=None, **inputs):
        """A new node of `kind` with its properties `props`; each input named in `inputs` is
        linked to the socket given or set to the value given (an input named by its position,
        _0, _1, ..., where two share a name)."""
        node = self.tree.nodes.new(kind)
        for name, value in (props or {}).items():
            setattr(node, name, value)
        for name, value in inputs.items():
            socket = node.inputs[int(name[1:]) if name.startswith("_") else name]
            if isinstance(value, bpy.types.NodeSocket):
                self.tree.links.new(value, socket)
            else:
                socket.default_value = value
        return node

    def image(self, doc, texture_info, colour_space):
        """An Image Texture node of a glTF textureInfo: bilinear, repeat, on TEXCOORD_0."""
        if texture_info.get("texCoord", 0) != 0 or "extensions" in texture_info:
            raise ValueError("only TEXCOORD_0 without KHR_texture_transform is rebuilt")
        source = doc["textures"][texture_info["index"]]["source"]
        image = bpy.data.images[doc["images"][source]["name"]]
        image.colorspace_settings.name = colour_space
        uv = self.node("ShaderNodeUVMap", {"uv_map": UV_MAP})
        return self.node("ShaderNodeTexImage",
                         {"image": image, "interpolation": "Linear", "extension": "REPEAT"},
                         Vector=uv.outputs["UV"])


def _rgba(colour):
    return tuple(colour[:3]) + (1.0,)


def _emission(tree, m):
    strength = m.get("extensions", {}).get("KHR_materials_emissive_strength", {}).get(
        "emissiveStrength", 1.0)
    return tree.node("ShaderNodeEmission", Color=_rgba(m["emissiveFactor"]),
                     Strength=strength / LUMENS_PER_WATT)


def _glass(tree, m, pbr):
    """Smooth, clear, solid glass: the Glass BSDF's exact dielectric Fresnel is the glTF
    dielectric layer, its refraction the transmission. Cycles refracts through every closed
    transmissive mesh, so only a solid one (KHR_materials_volume thickness > 0) is rebuilt; and
    only an untinted one, as the Glass BSDF tints its reflection too."""
    ext = m.get("extensions", {})
    tinted = pbr.get("baseColorFactor", [1, 1, 1])[:3] != [1, 1, 1]
    solid = ext.get("KHR_materials_volume", {}).get("thicknessFactor", 0) > 0
    if pbr.get("roughnessFactor", 1.0) != 0 or tinted or not solid:
        raise ValueError("only smooth, untinted, solid transmission is rebuilt")
    return tree.node("ShaderNodeBsdfGlass", {"distribution": "SHARP"}, Color=(1.0, 1.0, 1.0, 1.0),
                     IOR=ext.get("KHR_materials_ior", {}).get("ior", 1.5))


def _normal(tree, doc, m, inputs):
    """Adds the Normal input of the glTF normal map, if the material has one, to `inputs`."""
    if "normalTexture" in m:
        bumps = tree.image(doc, m["normalTexture"], "Non-Color")
        inputs["Normal"] = tree.node("ShaderNodeNormalMap", {"space": "TANGENT", "uv_map": UV_MAP},
                                     Strength=m["normalTexture"].get("scale", 1.0),
                                     Color=bumps.outputs["Color"]).outputs["Normal"]
    return inputs


def _metal(tree, doc, m, pbr):
    """glTF metal by Principled v1 with metallic 1. KHR_materials_anisotropy asks for GGX alphas
    a_t = mix(a, 1, s^2) along the tangent and a_b = a = roughness^2; Principled v1 makes
    a_x = r^2 / k along its tangent and a_y = r^2 k with k = sqrt(1 - 0.9 anisotropic), so
    r^2 = sqrt(a_t a_b), k^2 = a_b / a_t and anisotropic = (1 - k^2) / 0.9 (a_b / a_t >= 0.1)."""
    alpha = pbr.get("roughnessFactor", 1.0) ** 2
    aniso = m.get("extensions", {}).get("KHR_materials_anisotropy", {})
    strength = aniso.get("anisotropyStrength", 0.0)
    alpha_t = alpha + (1 - alpha) * strength * strength
    ratio = alpha / alpha_t
    if ratio < 0.1:
        raise ValueError("anisotropy beyond what Principled v1 can stretch (a_b / a_t < 0.1)")
    tangent = tree.node("ShaderNodeTangent", {"direction_type": "UV_MAP", "uv_map": UV_MAP})
    return tree.node("ShaderNodeBsdfPrincipled", {"distribution": "GGX"}, **_normal(tree, doc, m, {
        "Base Color": _rgba(pbr.get("baseColorFactor", [1, 1, 1])), "Metallic": 1.0,
        "Roughness": (alpha * alpha_t) ** 0.25, "Anisotropic": (1 - ratio) / 0.9,
        "Anisotropic Rotation": aniso.get("anisotropyRotation", 0.0) / (2 * math.pi) % 1.0,
        "Tangent": tangent.outputs["Tangent"]}))


def _lambert(tree, doc, m, pbr):
    """Diffuse BSDF (Lambert) of baseColorFactor x baseColorTexture, with the normal map, and
    alphaMode MASK as a cut-off to a Transparent BSDF."""
    factor = pbr.get("baseColorFactor", [1, 1, 1, 1])
    inputs = {"Color": _rgba(factor), "Roughness": 0.0}
    texture = None
    if "baseColorTexture" in pbr:
        texture = tree.image(doc, pbr["baseColorTexture"], "sRGB")
        inputs["Color"] = tree.node("ShaderNodeMixRGB", {"blend_type": "MULTIPLY"}, Fac=1.0,
                                    Color1=_rgba(factor),
                                    Color2=texture.outputs["Color"]).outputs["Color"]
    diffuse = tree.node("ShaderNodeBsdfDiffuse", **_normal(tree, doc, m, inputs))
    if m.get("alphaMode", "OPAQUE") == "OPAQUE":
        return diffuse
    if m["alphaMode"] != "MASK" or texture is None:
        raise ValueError("only alphaMode MASK with a base colour texture is rebuilt")
    # alpha = factor alpha x texture alpha; the surface is there where alpha >= alphaCutoff.
    cut = tree.node("ShaderNodeMath", {"operation": "LESS_THAN"}, _0=texture.outputs["Alpha"],
                    _1=m.get("alphaCutoff", 0.5) / factor[3])
    return tree.node("ShaderNodeMixShader", Fac=cut.outputs["Value"], _1=diffuse.outputs["BSDF"],
                     _2=tree.node("ShaderNodeBsdfTransparent").outputs["BSDF"])


def rebuild(doc):
    """Replaces the node tree of every material of the glTF document `doc` (parsed JSON)."""
    for m in doc["materials"]:
        tree = _Tree(bpy.data.materials[m["name"]])
        pbr = m.get("pbrMetallicRoughness", {})
        ext = m.get("extensions", {})
        specular = ext.get("KHR_materials_specular", {}).get("specularFactor", 1.0)
        transmission = ext.get("KHR_materials_transmission", {}).get("transmissionFactor", 0.0)
        metallic = pbr.get("metallicFactor", 1.0)
        if any(m.get("emissiveFactor", [0, 0, 0])):
            shader = _emission(tree, m)
        elif metallic == 0 and transmission == 1:
            shader = _glass(tree, m, pbr)
        elif metallic == 1:
            shader = _metal(tree, doc, m, pbr)
        elif metallic == 0 and transmission == 0 and specular == 0:
            shader = _lambert(tree, doc, m, pbr)
        else:
            raise ValueError(f"material {m['name']}: not a kind the reference scenes rebuild")
        tree.node("ShaderNodeOutputMaterial", Surface=shader.outputs[0])
