#!/usr/bin/env python3
# Owns packaging the add-on: lightscope_blender/ with the Python client and the generated gRPC
# modules bundled under lightscope_blender/vendor/, as one zip that Blender installs
# (Preferences > Add-ons > Install, or bpy.ops.preferences.addon_install).
"""Usage: make_zip.py PROTO_DIR [OUTPUT.zip]

PROTO_DIR is <build>/proto/python (the CMake target lightscope_proto_python writes it).
OUTPUT defaults to lightscope_blender.zip in the current folder.
"""
import os
import sys
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
ADDON = os.path.join(HERE, "lightscope_blender")
CLIENT = os.path.join(HERE, "..", "python", "lightscope_client")


def python_files(folder):
    for root, dirs, files in os.walk(folder):
        dirs[:] = sorted(d for d in dirs if d != "__pycache__" and d != "vendor")
        for name in sorted(files):
            if name.endswith(".py"):
                yield os.path.join(root, name)


def make_zip(proto_dir, output):
    stubs = os.path.join(proto_dir, "lightscope", "v1")
    if not os.path.isfile(os.path.join(stubs, "sessions_pb2_grpc.py")):
        raise SystemExit("make_zip: no generated modules in %s (build the CMake target "
                         "lightscope_proto_python)" % stubs)
    with zipfile.ZipFile(output, "w", zipfile.ZIP_DEFLATED) as z:
        for path in python_files(ADDON):
            z.write(path, os.path.join("lightscope_blender", os.path.relpath(path, ADDON)))
        vendor = os.path.join("lightscope_blender", "vendor")
        for path in python_files(CLIENT):
            z.write(path, os.path.join(vendor, "lightscope_client", os.path.relpath(path, CLIENT)))
        for path in python_files(stubs):
            z.write(path, os.path.join(vendor, "lightscope", "v1", os.path.basename(path)))
    return output


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        raise SystemExit(__doc__)
    print(make_zip(sys.argv[1], sys.argv[2] if len(sys.argv) == 3 else "lightscope_blender.zip"))
