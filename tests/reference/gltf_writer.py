"""A minimal glTF 2.0 writer (standard library only) for the reference scenes: meshes, PNG
textures, materials, a perspective camera and KHR_lights_punctual lights, written as one .gltf
file with its buffer embedded as base64. Same calls give a byte-identical file."""

import base64
import json
import math
import struct
import zlib


def encode_png(width, height, channels, rows):
    """PNG bytes of 8-bit pixels: `rows` is a list of `height` byte strings, top row first, each
    width x channels bytes (channels 3: RGB, 4: RGBA)."""
    colour_type = {3: 2, 4: 6}[channels]

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    raw = b"".join(b"\x00" + row for row in rows)  # filter type 0 on every row
    header = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def look_at_rotation(eye, target):
    """Unit quaternion [x, y, z, w] turning glTF's camera frame (looking along -Z, up +Y) to look
    from `eye` at `target`, with world +Y as up."""
    f = [target[i] - eye[i] for i in range(3)]
    n = math.sqrt(sum(c * c for c in f))
    back = [-c / n for c in f]                       # camera +Z
    right = [back[2], 0.0, -back[0]]                 # world up x back
    n = math.sqrt(sum(c * c for c in right))
    right = [c / n for c in right]
    up = [back[1] * right[2] - back[2] * right[1],   # back x right
          back[2] * right[0] - back[0] * right[2],
          back[0] * right[1] - back[1] * right[0]]
    m = [[right[0], up[0], back[0]], [right[1], up[1], back[1]], [right[2], up[2], back[2]]]
    return matrix_quaternion(m)


def matrix_quaternion(m):
    """Unit quaternion [x, y, z, w] of the rotation matrix m (rows), by its largest component."""
    trace = m[0][0] + m[1][1] + m[2][2]
    if trace > 0:
        s = 2 * math.sqrt(1 + trace)
        return [(m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, s / 4]
    i = max(range(3), key=lambda k: m[k][k])
    j, k = (i + 1) % 3, (i + 2) % 3
    s = 2 * math.sqrt(1 + m[i][i] - m[j][j] - m[k][k])
    q = [0.0, 0.0, 0.0, (m[k][j] - m[j][k]) / s]
    q[i], q[j], q[k] = s / 4, (m[j][i] + m[i][j]) / s, (m[k][i] + m[i][k]) / s
    return q


def direction_rotation(direction):
    """Unit quaternion [x, y, z, w] turning a light's -Z (glTF's light direction) to `direction`."""
    return look_at_rotation([0.0, 0.0, 0.0], direction)


class Gltf:
    """One glTF document being built; every add_* returns the new object's index."""

    def __init__(self, name):
        self.doc = {"asset": {"version": "2.0", "generator": "Lightscope tests/reference"},
                    "scene": 0, "scenes": [{"name": name, "nodes": []}], "nodes": [],
                    "meshes": [], "materials": [], "accessors": [], "bufferViews": [],
                    "buffers": []}
        self.blob = bytearray()
        self.extensions = set()

    def _view(self, data, target=None):
        while len(self.blob) % 4:
            self.blob.append(0)
        view = {"buffer": 0, "byteOffset": len(self.blob), "byteLength": len(data)}
        if target is not None:
            view["target"] = target
        self.blob += data
        self.doc["bufferViews"].append(view)
        return len(self.doc["bufferViews"]) - 1

    def _accessor(self, values, kind, bounds=False):
        width = {"VEC2": 2, "VEC3": 3}[kind]
        flat = [c for v in values for c in v]
        entry = {"bufferView": self._view(struct.pack(f"<{len(flat)}f", *flat), 34962),
                 "componentType": 5126, "count": len(values), "type": kind}
        if bounds:
            entry["min"] = [min(v[i] for v in values) for i in range(width)]
            entry["max"] = [max(v[i] for v in values) for i in range(width)]
        self.doc["accessors"].append(entry)
        return len(self.doc["accessors"]) - 1

    def _indices(self, indices):
        data = struct.pack(f"<{len(indices)}I", *indices)
        self.doc["accessors"].append({"bufferView": self._view(data, 34963),
                                      "componentType": 5125, "count": len(indices),
                                      "type": "SCALAR"})
        return len(self.doc["accessors"]) - 1

    def _use(self, extension):
        self.extensions.add(extension)

    def add_material(self, material):
        """`material`: a glTF material object; the extensions it names are declared as used."""
        for extension in material.get("extensions", {}):
            self._use(extension)
        self.doc["materials"].append(material)
        return len(self.doc["materials"]) - 1

    def add_texture(self, name, png):
        """A texture of PNG bytes with glTF's default sampler (bilinear, repeat)."""
        self.doc.setdefault("images", []).append(
            {"name": name, "mimeType": "image/png", "bufferView": self._view(png)})
        self.doc.setdefault("samplers", [{"magFilter": 9729, "minFilter": 9729}])
        self.doc.setdefault("textures", []).append(
            {"source": len(self.doc["images"]) - 1, "sampler": 0})
        return len(self.doc["textures"]) - 1

    def add_mesh(self, name, mesh, material):
        """`mesh`: a dict of positions, normals, uvs (lists of tuples) and indices (triangles)."""
        attributes = {"POSITION": self._accessor(mesh["positions"], "VEC3", bounds=True),
                      "NORMAL": self._accessor(mesh["normals"], "VEC3"),
                      "TEXCOORD_0": self._accessor(mesh["uvs"], "VEC2")}
        self.doc["meshes"].append({"name": name, "primitives": [
            {"attributes": attributes, "indices": self._indices(mesh["indices"]),
             "material": material}]})
        return self.add_node({"name": name, "mesh": len(self.doc["meshes"]) - 1})

    def add_camera(self, name, eye, target, yfov_deg, aspect):
        self.doc.setdefault("cameras", []).append(
            {"name": name, "type": "perspective",
             "perspective": {"yfov": math.radians(yfov_deg), "aspectRatio": aspect,
                             "znear": 0.01, "zfar": 100.0}})
        return self.add_node({"name": name, "camera": len(self.doc["cameras"]) - 1,
                              "translation": list(eye),
                              "rotation": look_at_rotation(eye, target)})

    def add_light(self, light, translation=None, direction=None):
        """`light`: a KHR_lights_punctual light object, placed at `translation` and/or pointing
        along `direction`."""
        self._use("KHR_lights_punctual")
        lights = self.doc.setdefault("extensions", {}).setdefault(
            "KHR_lights_punctual", {"lights": []})["lights"]
        lights.append(light)
        node = {"name": light["name"],
                "extensions": {"KHR_lights_punctual": {"light": len(lights) - 1}}}
        if translation is not None:
            node["translation"] = list(translation)
        if direction is not None:
            node["rotation"] = direction_rotation(direction)
        return self.add_node(node)

    def add_node(self, node):
        self.doc["nodes"].append(node)
        self.doc["scenes"][0]["nodes"].append(len(self.doc["nodes"]) - 1)
        return len(self.doc["nodes"]) - 1

    def write(self, path):
        doc = dict(self.doc)
        if self.extensions:
            doc["extensionsUsed"] = sorted(self.extensions)
        doc["buffers"] = [{"byteLength": len(self.blob), "uri":
                           "data:application/octet-stream;base64," +
                           base64.b64encode(bytes(self.blob)).decode("ascii")}]
        with open(path, "w", encoding="utf-8") as out:
            json.dump(doc, out, indent=1, sort_keys=True)
            out.write("\n")
