#!/usr/bin/env python3
"""Writes the reference scenes (scenes/<name>.gltf; standard library only; the same bytes every
run). Both renderers read these files: Lightscope directly, Cycles through Blender's glTF importer
(render_cycles.py). What else they render with (environment, samples, tolerances): scenes.py.

Metres, glTF axes (+Y up). Every diffuse surface is Lambertian: metallic 0, roughness 1 and
KHR_materials_specular factor 0, so that no dielectric layer sits over it.
  glass_sphere       solid glass ball (r 0.35, IOR 1.5) 5 cm over a white floor, lit by a small
                     emissive sphere (r 5 cm, 2e5 nits): a light of finite size, so that Cycles'
                     path tracing finds the refracted caustic too.
  normal_map         white ball (r 0.5) on a dark floor under a uniform environment; its normal
                     map tilts the normals up and down (along the bitangent) by up to 40 degrees,
                     twice around the ball: brighter where they lean up to the sky, darker where
                     they lean down to the floor.
  normal_map_glossy  the same with a rough metal ball (roughness 0.5) and up to 30 degrees: the
                     map turns its reflection between the sky and the floor.
  alpha_leaves       six tilted, double-sided leaf quads (alphaMode MASK, cut-off 0.5, the leaf
                     shape in the base colour texture's alpha) over a grey floor, under a sun
                     (40 klx) and a sky.
  brushed_metal      a brushed metal plate (metallic 1, roughness 0.35, KHR_materials_anisotropy
                     strength 0.6 along the texture's u = world +X) on a grey floor under a point
                     light (300 cd) and a dim sky.
"""

import argparse
import math
import os

from gltf_writer import Gltf, encode_png

HERE = os.path.dirname(os.path.abspath(__file__))


def normalize(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def quad(centre, du, dv):
    """A rectangle centre +- du +- dv: u runs along du, v along dv, the normal is dv x du."""
    corners = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
    normal = normalize(cross(dv, du))
    return {"positions": [tuple(centre[i] + a * du[i] + b * dv[i] for i in range(3))
                          for a, b in corners],
            "normals": [normal] * 4,
            "uvs": [((a + 1) / 2, (b + 1) / 2) for a, b in corners],
            "indices": [0, 2, 1, 0, 3, 2]}


def uv_sphere(centre, radius, segments, rings):
    """A UV sphere with smooth normals: u goes round once (the tangent dP/du points along -Z at
    +X), v from the north pole (0) to the south pole (1); one vertex row per ring, the seam and
    pole vertices repeated per segment so that each keeps its own texture coordinates."""
    mesh = {"positions": [], "normals": [], "uvs": [], "indices": []}
    for i in range(rings + 1):
        theta = math.pi * i / rings
        for j in range(segments + 1):
            phi = 2 * math.pi * j / segments
            n = (math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi))
            mesh["positions"].append(tuple(centre[k] + radius * n[k] for k in range(3)))
            mesh["normals"].append(n)
            mesh["uvs"].append((j / segments, i / rings))
    for i in range(rings):
        for j in range(segments):
            a = i * (segments + 1) + j
            b = a + segments + 1
            if i > 0:
                mesh["indices"] += [a, b, a + 1]
            if i < rings - 1:
                mesh["indices"] += [a + 1, b, b + 1]
    return mesh


def material(name, colour, metallic, roughness, extensions=None, **fields):
    """An opaque glTF metallic-roughness material of linear RGB `colour`, with `extensions` and
    further top-level `fields`."""
    out = {"name": name,
           "pbrMetallicRoughness": {"baseColorFactor": list(colour) + [1.0],
                                    "metallicFactor": metallic, "roughnessFactor": roughness}}
    if extensions:
        out["extensions"] = extensions
    out.update(fields)
    return out


def lambert(name, colour, extensions=None, **fields):
    """A Lambertian material: no dielectric specular layer (KHR_materials_specular factor 0)."""
    return material(name, colour, 0.0, 1.0,
                    {"KHR_materials_specular": {"specularFactor": 0.0,
                                                "specularColorFactor": [0.0, 0.0, 0.0]},
                     **(extensions or {})}, **fields)


def floor(gltf, half, grey):
    gltf.add_mesh("floor", quad((0, 0, 0), (half, 0, 0), (0, 0, half)),
                  gltf.add_material(lambert("floor", (grey, grey, grey))))


def ridges_png(tilt_deg, width=64, height=32):
    """Tangent-space normals tilted by tilt x sin(4 pi u) sin^2(pi v) towards +Y (the bitangent):
    towards the north pole over one quarter of the ball, towards the south pole over the next;
    not at all at the poles, where the tangents of the two renderers need not agree."""
    rows = []
    for y in range(height):
        row = bytearray()
        fade = math.sin(math.pi * (y + 0.5) / height) ** 2
        for x in range(width):
            t = math.radians(tilt_deg) * math.sin(4 * math.pi * (x + 0.5) / width) * fade
            n = (0.0, math.sin(t), math.cos(t))
            row += bytes(round(127.5 + 127.5 * c) for c in n)
        rows.append(bytes(row))
    return encode_png(width, height, 3, rows)


def leaf_png(size=64):
    """sRGB green leaf with a darker midrib along u; alpha 255 inside the leaf outline
    |y| < 0.8 (1 - x^2) (x along u, y along v, both in [-1, 1]), 0 outside: about half the quad."""
    rows = []
    for yi in range(size):
        y = 2 * (yi + 0.5) / size - 1
        row = bytearray()
        for xi in range(size):
            x = 2 * (xi + 0.5) / size - 1
            inside = abs(y) < 0.8 * (1 - x * x)
            rib = abs(y) < 0.06
            row += bytes((40, 90, 25) if rib else (70, 150, 45)) + bytes([255 if inside else 0])
        rows.append(bytes(row))
    return encode_png(size, size, 4, rows)


def glass_sphere():
    gltf = Gltf("glass_sphere")
    floor(gltf, 2.0, 0.8)
    glass = gltf.add_material(material(
        "glass", (1.0, 1.0, 1.0), 0.0, 0.0,
        {"KHR_materials_transmission": {"transmissionFactor": 1.0},
         "KHR_materials_ior": {"ior": 1.5}, "KHR_materials_volume": {"thicknessFactor": 0.7}}))
    gltf.add_mesh("glass_ball", uv_sphere((0.0, 0.4, 0.0), 0.35, 96, 48), glass)
    bulb = gltf.add_material(lambert(
        "bulb", (0.0, 0.0, 0.0), {"KHR_materials_emissive_strength": {"emissiveStrength": 2.0e5}},
        emissiveFactor=[1.0, 1.0, 1.0]))
    gltf.add_mesh("bulb", uv_sphere((0.7, 1.9, 0.3), 0.05, 24, 12), bulb)
    gltf.add_camera("camera", (0.0, 1.1, 1.8), (-0.1, 0.3, 0.0), 40.0, 1.0)
    return gltf


def normal_mapped_ball(name, material, tilt_deg):
    """The ball on the dark floor, its `material` (a glTF material) given the ridges normal map."""
    gltf = Gltf(name)
    floor(gltf, 4.0, 0.2)
    material["normalTexture"] = {"index": gltf.add_texture("ridges", ridges_png(tilt_deg)),
                                 "scale": 1.0}
    gltf.add_mesh("ball", uv_sphere((0.0, 0.5, 0.0), 0.5, 64, 32), gltf.add_material(material))
    gltf.add_camera("camera", (0.0, 1.1, 2.1), (0.0, 0.4, 0.0), 40.0, 1.0)
    return gltf


def normal_map():
    return normal_mapped_ball("normal_map", lambert("bumpy", (0.8, 0.8, 0.8)), 40.0)


def normal_map_glossy():
    return normal_mapped_ball("normal_map_glossy",
                              material("bumpy_metal", (0.9, 0.9, 0.9), 1.0, 0.5), 30.0)


# Leaves: centre, yaw about +Y and tilt about the leaf's u axis (degrees).
LEAVES = [((-0.45, 0.95, -0.20), 20, 25), ((0.10, 0.80, -0.45), -35, -15),
          ((0.40, 1.00, 0.05), 70, 30), ((-0.15, 0.65, 0.30), -10, 10),
          ((0.35, 0.60, 0.50), 45, -30), ((-0.55, 0.75, 0.45), 100, 20)]


def alpha_leaves():
    gltf = Gltf("alpha_leaves")
    floor(gltf, 3.0, 0.6)
    texture = gltf.add_texture("leaf", leaf_png())
    leaf = lambert("leaf", (1.0, 1.0, 1.0), alphaMode="MASK", alphaCutoff=0.5, doubleSided=True)
    leaf["pbrMetallicRoughness"]["baseColorTexture"] = {"index": texture}
    leaf_material = gltf.add_material(leaf)
    for i, (centre, yaw, tilt) in enumerate(LEAVES):
        y, t = math.radians(yaw), math.radians(tilt)
        du = (0.25 * math.cos(y), 0.0, -0.25 * math.sin(y))
        dv = (0.15 * math.cos(t) * math.sin(y), 0.15 * math.sin(t),
              0.15 * math.cos(t) * math.cos(y))
        gltf.add_mesh(f"leaf{i}", quad(centre, du, dv), leaf_material)
    gltf.add_light({"name": "sun", "type": "directional", "intensity": 40000.0},
                   direction=(0.35, -0.8, -0.45))
    gltf.add_camera("camera", (0.0, 2.2, 2.0), (0.0, 0.3, 0.0), 40.0, 1.0)
    return gltf


def brushed_metal():
    gltf = Gltf("brushed_metal")
    floor(gltf, 1.5, 0.5)
    plate = gltf.add_material(material(
        "brushed", (0.9, 0.9, 0.9), 1.0, 0.35,
        {"KHR_materials_anisotropy": {"anisotropyStrength": 0.6, "anisotropyRotation": 0.0}}))
    gltf.add_mesh("plate", quad((0.0, 0.01, 0.0), (0.5, 0.0, 0.0), (0.0, 0.0, 0.35)), plate)
    gltf.add_light({"name": "lamp", "type": "point", "intensity": 300.0},
                   translation=(0.0, 1.0, -1.2))
    gltf.add_camera("camera", (0.0, 0.9, 1.5), (0.0, 0.0, 0.1), 40.0, 1.0)
    return gltf


BUILDERS = {"glass_sphere": glass_sphere, "normal_map": normal_map,
            "normal_map_glossy": normal_map_glossy, "alpha_leaves": alpha_leaves,
            "brushed_metal": brushed_metal}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.join(HERE, "scenes"), help="output folder")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    for name, build in BUILDERS.items():
        path = os.path.join(args.out, name + ".gltf")
        build().write(path)
        print("wrote", path)


if __name__ == "__main__":
    main()
