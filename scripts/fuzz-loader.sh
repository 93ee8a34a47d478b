#!/usr/bin/env bash
# Fuzzes the glTF loader: configures a clang build in build-fuzz/, builds gltf_loader_fuzz
# (libFuzzer + ASan + UBSan), writes a seed corpus of small valid .gltf/.glb files and a glTF
# dictionary, and runs libFuzzer for SECONDS (default 60). Exits non-zero when it finds a crash;
# the reproducer is left in build-fuzz/fuzz-artifacts/ (rerun: build-fuzz/tests/fuzz/gltf_loader_fuzz FILE).
#
# Usage: scripts/fuzz-loader.sh [SECONDS] [libFuzzer flags...]
# Environment: LIGHTSCOPE_FUZZ_CMAKE_ARGS  extra CMake configure arguments;
#              LIGHTSCOPE_SHARED_SCENES    a folder whose small .glb files join the seeds.
set -euo pipefail

seconds=${1:-60}
shift $(($# > 0 ? 1 : 0))
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-fuzz
corpus=$build/fuzz-corpus/gltf_loader
seeds=$build/fuzz-seeds/gltf_loader
artifacts=$build/fuzz-artifacts/

"$root/scripts/configure-fuzz.sh"
cmake --build "$build" --target gltf_loader_fuzz

mkdir -p "$corpus" "$seeds" "$artifacts"
python3 - "$seeds" "$build/gltf.dict" <<'EOF'
import base64, json, struct, sys, zlib

seeds, dictionary = sys.argv[1], sys.argv[2]

def png(width, height, rgba):
    rows = b"".join(b"\0" + rgba[y * width * 4:(y + 1) * width * 4] for y in range(height))
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))

class Doc:
    def __init__(self):
        self.bin = bytearray()
        self.doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": []}],
                    "bufferViews": [], "accessors": []}

    def view(self, data, stride=None):
        while len(self.bin) % 4:
            self.bin.append(0)
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if stride:
            view["byteStride"] = stride
        self.bin += data
        self.doc["bufferViews"].append(view)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, fmt, values, component, kind, count, **extra):
        self.doc["accessors"].append(dict({"bufferView": self.view(struct.pack("<" + fmt * len(values), *values)),
                                           "componentType": component, "type": kind, "count": count}, **extra))
        return len(self.doc["accessors"]) - 1

    def gltf(self):
        doc = dict(self.doc, buffers=[{"byteLength": len(self.bin),
                   "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(self.bin)).decode()}])
        return json.dumps(doc).encode()

    def glb(self):
        text = json.dumps(dict(self.doc, buffers=[{"byteLength": len(self.bin)}])).encode()
        text += b" " * (-len(text) % 4)
        payload = bytes(self.bin) + b"\0" * (-len(self.bin) % 4)
        body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(payload), 0x004E4942) + payload
        return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body

quad = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]

# 1: an indexed quad with normals, uvs, a textured material with every supported extension.
d = Doc()
pos = d.accessor("f", quad, 5126, "VEC3", 4, min=[0, 0, 0], max=[1, 1, 0])
nor = d.accessor("f", [0, 0, 1] * 4, 5126, "VEC3", 4)
uv = d.accessor("H", [0, 0, 65535, 0, 65535, 65535, 0, 65535], 5123, "VEC2", 4, normalized=True)
idx = d.accessor("H", [0, 1, 2, 0, 2, 3], 5123, "SCALAR", 6)
image = d.view(png(2, 2, bytes([255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 128, 255, 255, 255, 255])))
d.doc.update({
    "images": [{"bufferView": image, "mimeType": "image/png"}],
    "samplers": [{"wrapS": 33071, "wrapT": 33648}],
    "textures": [{"source": 0, "sampler": 0}],
    "materials": [{"name": "lamp", "doubleSided": True, "emissiveFactor": [1, 0.5, 0.25],
                   "emissiveTexture": {"index": 0},
                   "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.7, 0.6, 1], "metallicFactor": 0.2,
                                            "roughnessFactor": 0.5, "baseColorTexture": {"index": 0},
                                            "metallicRoughnessTexture": {"index": 0}},
                   "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 5},
                                  "KHR_materials_transmission": {"transmissionFactor": 0.5},
                                  "KHR_materials_ior": {"ior": 1.4},
                                  "KHR_materials_volume": {"thicknessFactor": 0.1},
                                  "KHR_materials_specular": {"specularFactor": 0}}}],
    "meshes": [{"name": "quad", "primitives": [{"attributes": {"POSITION": pos, "NORMAL": nor, "TEXCOORD_0": uv},
                                                 "indices": idx, "material": 0, "mode": 4}]}],
    "nodes": [{"name": "quad", "mesh": 0, "translation": [1, 2, 3], "rotation": [0, 0.7071068, 0, 0.7071068],
               "scale": [1, -2, 1]}],
    "extensionsUsed": ["KHR_materials_emissive_strength", "KHR_materials_transmission", "KHR_materials_ior",
                       "KHR_materials_volume", "KHR_materials_specular"],
})
d.doc["scenes"][0]["nodes"] = [0]
open(seeds + "/textured_quad.gltf", "wb").write(d.gltf())
open(seeds + "/textured_quad.glb", "wb").write(d.glb())

# 2: a hierarchy with matrix and TRS nodes, strips, fans, points, u8/u32 indices, punctual lights, cameras.
d = Doc()
pos = d.accessor("f", quad + [-1, 1, 0], 5126, "VEC3", 5)
u8 = d.accessor("B", [0, 1, 2, 3, 4], 5121, "SCALAR", 5)
u32 = d.accessor("I", [0, 1, 2, 2, 3, 0], 5125, "SCALAR", 6)
d.doc.update({
    "extensionsUsed": ["KHR_lights_punctual"],
    "extensions": {"KHR_lights_punctual": {"lights": [
        {"type": "point", "color": [1, 0.5, 0.25], "intensity": 10, "range": 5},
        {"type": "spot", "intensity": 3, "spot": {"innerConeAngle": 0.1, "outerConeAngle": 0.5}},
        {"type": "directional", "intensity": 2}]}},
    "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.01, "aspectRatio": 1.5}},
                {"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 1, "znear": 0, "zfar": 9}}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": pos}, "mode": 5},
                               {"attributes": {"POSITION": pos}, "indices": u8, "mode": 6},
                               {"attributes": {"POSITION": pos}, "indices": u32},
                               {"attributes": {"POSITION": pos}, "mode": 0}]}],
    "nodes": [{"name": "root", "matrix": [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 0, 0, 1], "children": [1, 2, 3]},
              {"mesh": 0, "translation": [0, 1, 0]},
              {"extensions": {"KHR_lights_punctual": {"light": 0}}, "children": [4, 5]},
              {"camera": 0, "rotation": [0.7071068, 0, 0, 0.7071068]},
              {"extensions": {"KHR_lights_punctual": {"light": 1}}, "camera": 1},
              {"extensions": {"KHR_lights_punctual": {"light": 2}}, "mesh": 0, "scale": [1, 1, -1]}],
})
d.doc["scenes"][0]["nodes"] = [0]
open(seeds + "/hierarchy.gltf", "wb").write(d.gltf())
open(seeds + "/hierarchy.glb", "wb").write(d.glb())

# 3: no scenes, non-indexed, interleaved (strided) positions.
d = Doc()
del d.doc["scene"], d.doc["scenes"]
view = d.view(struct.pack("<" + "f" * 18, 0, 0, 0, 9, 9, 9, 1, 0, 0, 9, 9, 9, 0, 1, 0, 9, 9, 9), stride=24)
d.doc["accessors"].append({"bufferView": view, "componentType": 5126, "type": "VEC3", "count": 3})
d.doc["meshes"] = [{"primitives": [{"attributes": {"POSITION": 0}}]}]
d.doc["nodes"] = [{"mesh": 0}, {"mesh": 0, "children": [0]}]
open(seeds + "/strided.gltf", "wb").write(d.gltf())

words = ["asset", "version", "2.0", "scene", "scenes", "nodes", "children", "mesh", "meshes", "primitives",
         "attributes", "POSITION", "NORMAL", "TEXCOORD_0", "TEXCOORD_1", "indices", "mode", "material",
         "materials", "accessors", "bufferView", "bufferViews", "buffer", "buffers", "byteOffset", "byteLength",
         "byteStride", "componentType", "count", "type", "SCALAR", "VEC2", "VEC3", "VEC4", "MAT4", "normalized",
         "sparse", "values", "matrix", "translation", "rotation", "scale", "camera", "cameras", "perspective",
         "orthographic", "yfov", "znear", "zfar", "aspectRatio", "extensions", "extensionsUsed",
         "extensionsRequired", "extras", "KHR_lights_punctual", "lights", "light", "point", "spot",
         "directional", "innerConeAngle", "outerConeAngle", "intensity", "color", "range",
         "KHR_materials_emissive_strength", "emissiveStrength", "KHR_materials_transmission",
         "transmissionFactor", "transmissionTexture", "KHR_materials_ior", "ior", "KHR_materials_volume",
         "KHR_materials_specular", "KHR_texture_transform", "pbrMetallicRoughness", "baseColorFactor",
         "baseColorTexture", "metallicFactor", "roughnessFactor", "metallicRoughnessTexture",
         "emissiveFactor", "emissiveTexture", "normalTexture", "doubleSided", "texCoord", "index", "textures",
         "images", "samplers", "sampler", "source", "uri", "mimeType", "image/png", "image/jpeg", "wrapS",
         "wrapT", "skin", "name", "data:application/octet-stream;base64,", "5120", "5121", "5122", "5123",
         "5125", "5126", "33071", "33648", "10497", "-1", "1e308", "4294967295", "glTF", "JSON", "BIN\\x00"]
with open(dictionary, "w") as f:
    for w in words:
        f.write('"%s"\n' % w)
EOF
if [ -n "${LIGHTSCOPE_SHARED_SCENES:-}" ] && [ -d "$LIGHTSCOPE_SHARED_SCENES" ]; then
    find "$LIGHTSCOPE_SHARED_SCENES" -name '*.glb' -size -64k -exec cp {} "$seeds" \;
fi

"$build/tests/fuzz/gltf_loader_fuzz" -max_total_time="$seconds" -rss_limit_mb=4096 -timeout=30 \
    -dict="$build/gltf.dict" -artifact_prefix="$artifacts" -print_final_stats=1 "$@" \
    "$corpus" "$seeds"
