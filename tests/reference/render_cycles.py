"""Renders the Cycles reference images cycles/<name>.exr (half float, ZIP) of the scenes in
scenes.py, and records in cycles/renders.json what each was rendered from (the scene file's
SHA-256), with how many samples and how long it took. Run by hand, not in CI (minutes per scene):

    nice blender -b --factory-startup -P tests/reference/render_cycles.py [-- NAME ...]

Each scene goes through Blender 3.4's glTF importer (geometry, texture coordinates, camera,
lights); the materials are then rebuilt (cycles_materials.py), point and sun lights made
punctual, and Cycles set up as an unbiased path tracer (no clamping, no glossy filter, no light
threshold, no denoising, no adaptive sampling, a 1-pixel box filter, a fixed seed)."""

import hashlib
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import numpy  # noqa: E402

numpy.bool = bool  # Blender 3.4's glTF importer still uses numpy.bool (gone in numpy 1.24)

import bpy  # noqa: E402

import cycles_materials  # noqa: E402
from scenes import LUMENS_PER_WATT, REFERENCES, SIZE  # noqa: E402

OUT = os.path.join(HERE, "cycles")
MANIFEST = os.path.join(OUT, "renders.json")
THREADS = 2


def import_scene(path):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=path, convert_lighting_mode="SPEC")
    with open(path, encoding="utf-8") as f:
        cycles_materials.rebuild(json.load(f))
    for light in bpy.data.lights:
        light.shadow_soft_size = 0.0       # the importer leaves Blender's 0.25 m radius
        if light.type == "SUN":
            light.angle = 0.0              # and the sun's 0.53 degrees
    scene = bpy.context.scene
    scene.camera = next(o for o in scene.objects if o.type == "CAMERA")
    return scene


def set_world(scene, environment):
    """A uniform background of `environment` cd/m^2, in Cycles' W/(m^2 sr)."""
    scene.world = bpy.data.worlds.new("environment")
    scene.world.use_nodes = True
    background = scene.world.node_tree.nodes["Background"]
    radiance = environment / LUMENS_PER_WATT
    background.inputs["Color"].default_value = (radiance, radiance, radiance, 1.0)
    background.inputs["Strength"].default_value = 1.0


def set_cycles(scene, samples, path):
    scene.render.engine = "CYCLES"
    c = scene.cycles
    c.device, c.samples, c.seed = "CPU", samples, 0
    c.use_adaptive_sampling = c.use_denoising = False
    c.sample_clamp_direct = c.sample_clamp_indirect = 0.0
    c.blur_glossy = 0.0
    c.caustics_reflective = c.caustics_refractive = True
    c.light_sampling_threshold = 0.0
    c.max_bounces = c.diffuse_bounces = c.glossy_bounces = c.transmission_bounces = 64
    c.transparent_max_bounces = 64
    c.pixel_filter_type, c.filter_width = "BOX", 1.0
    r = scene.render
    r.resolution_x = r.resolution_y = SIZE
    r.resolution_percentage = 100
    r.threads_mode, r.threads = "FIXED", THREADS
    r.film_transparent = False
    r.use_stamp = False
    for name in dir(r):
        if name.startswith("use_stamp_"):
            setattr(r, name, False)    # no dates or host names in the EXR header
    scene.view_settings.view_transform, scene.view_settings.look = "Standard", "None"
    scene.view_settings.exposure, scene.view_settings.gamma = 0.0, 1.0
    settings = r.image_settings
    settings.file_format, settings.color_mode = "OPEN_EXR", "RGB"
    settings.color_depth, settings.exr_codec = "16", "ZIP"
    r.filepath = path


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def render(reference, manifest):
    scene_path = os.path.join(HERE, "scenes", reference.name + ".gltf")
    scene = import_scene(scene_path)
    set_world(scene, reference.environment)
    out = os.path.join(OUT, reference.name + ".exr")
    set_cycles(scene, reference.cycles_samples, out)
    start = time.monotonic()
    bpy.ops.render.render(write_still=True)
    seconds = time.monotonic() - start
    manifest[reference.name] = {"scene_sha256": sha256(scene_path),
                                "samples": reference.cycles_samples,
                                "seconds": round(seconds, 1), "threads": THREADS,
                                "blender": bpy.app.version_string}
    print(json.dumps({"scene": reference.name, **manifest[reference.name]}), flush=True)


def main():
    names = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    unknown = set(names) - {r.name for r in REFERENCES}
    if unknown:
        raise SystemExit(f"unknown scenes: {sorted(unknown)}")
    os.makedirs(OUT, exist_ok=True)
    manifest = {}
    if os.path.exists(MANIFEST):
        with open(MANIFEST, encoding="utf-8") as f:
            manifest = json.load(f)
    for reference in REFERENCES:
        if not names or reference.name in names:
            render(reference, manifest)
            with open(MANIFEST, "w", encoding="utf-8") as f:
                json.dump(manifest, f, indent=1, sort_keys=True)
                f.write("\n")


main()
