# Owns the headless Blender test of the Lightscope add-on (issue 11's "How we know it works"):
# install the zip and enable it, build a point light + floor + mirror scene, send it to a real
# lightscope-server on loopback, add a probe Empty, and check the light-path curves, a live
# edit and the image; prints the speed figures (timer ms per update, Send scene -> first image)
# as one JSON line.
"""Run (ctest server_blender_addon does this):

    BLENDER_USER_SCRIPTS=$(mktemp -d) LIGHTSCOPE_SERVER=build/server/lightscope-server \
    LIGHTSCOPE_PYTHON_PROTO=build/proto/python \
    blender -b --factory-startup --python-exit-code 1 --python tests/blender/test_addon.py

Blender runs no event loop in background mode, so bpy.app.timers never fire: the test calls
the add-on's timer callback (main_loop.tick) itself, as the timer would, every TICK seconds.
"""
import json
import math
import os
import statistics
import sys
import tempfile
import time

import addon_utils
import bpy
import numpy

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tests", "server", "python"))
sys.path.insert(0, os.path.join(ROOT, "clients", "blender"))
import make_zip  # noqa: E402  (clients/blender)
import server_process  # noqa: E402  (tests/server/python)

del sys.path[0]  # the add-on must come from the installed zip, not from clients/blender

TICK = 0.05             # s, the add-on's timer interval
PATH_TIMEOUT = 30.0     # s, the bound for the lamp -> mirror curve
STEP_TIMEOUT = 60.0     # s, any other wait (a loaded machine)
PROBE_AT = (0.4, 0.0, 1.0)   # m, between the lamp and the mirror, lit by both
PROBE_RADIUS = 0.15          # m
MIRROR_MOVE = 10.0           # m along x: its reflection of the lamp then misses the probe


def fail(message):
    raise AssertionError("test_addon: " + message)


def required_env(name):
    value = os.environ.get(name)
    if not value:
        fail("set %s (see the module docstring)" % name)
    return os.path.abspath(value)


def plane(name, size, location, rotation, colour, metallic, roughness):
    bpy.ops.mesh.primitive_plane_add(size=size, location=location, rotation=rotation)
    obj = bpy.context.active_object
    obj.name = obj.data.name = name
    material = bpy.data.materials.new(name)
    material.use_nodes = True
    bsdf = material.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = colour + (1.0,)
    bsdf.inputs["Metallic"].default_value = metallic
    bsdf.inputs["Roughness"].default_value = roughness
    obj.data.materials.append(material)
    return obj


def build_scene():
    """A grey floor, a vertical mirror at x = 1 facing the lamp, a 1000 W point light, a
    camera looking at them (Blender axes, Z up)."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y = 160, 90
    plane("Floor", 6.0, (0, 0, 0), (0, 0, 0), (0.3, 0.3, 0.3), 0.0, 1.0)
    mirror = plane("Mirror", 2.0, (1, 0, 1), (0, math.pi / 2, 0), (0.95, 0.95, 0.95), 1.0, 0.0)
    lamp_data = bpy.data.lights.new("Lamp", "POINT")
    lamp_data.energy = 1000.0
    lamp = bpy.data.objects.new("Lamp", lamp_data)
    lamp.location = (-1, 0, 1)
    scene.collection.objects.link(lamp)
    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    camera.location = (-3, -3, 2.5)
    camera.rotation_euler = (math.radians(65), 0, math.radians(-45))
    scene.collection.objects.link(camera)
    scene.camera = camera
    return mirror


def install_addon(proto_dir, scratch):
    zip_path = make_zip.make_zip(proto_dir, os.path.join(scratch, "lightscope_blender.zip"))
    bpy.ops.preferences.addon_install(filepath=zip_path, overwrite=True)
    bpy.ops.preferences.addon_enable(module="lightscope_blender")
    loaded, enabled = addon_utils.check("lightscope_blender")
    if not (loaded and enabled):
        fail("the add-on did not enable")
    installed = sys.modules["lightscope_blender"].__file__
    if not installed.startswith(bpy.utils.user_resource("SCRIPTS")):
        fail("the add-on was loaded from %s, not the installed zip" % installed)
    return sys.modules["lightscope_blender"]


class Driver:
    """Runs the add-on's timer callback as Blender's timer would, until a condition holds."""

    def __init__(self, addon):
        self.tick = addon.main_loop.tick
        self.link = addon.link.LINK

    def until(self, what, condition, timeout=STEP_TIMEOUT):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            self.tick()
            value = condition()
            if value:
                return value
            if self.link.state == "Error":
                fail("%s: the add-on reports %s" % (what, self.link.message))
            time.sleep(TICK)
        fail("%s: not within %.0f s (state %s, message %r, paths %r)"
             % (what, timeout, self.link.state, self.link.message, self.link.paths))


def curves(probe_name, *words):
    """Light-path curve objects of the probe whose names contain every word."""
    coll = bpy.data.collections.get("Lightscope results")
    return [o for o in (coll.objects if coll else []) if o.type == "CURVE"
            and o.get("lightscope_result") == probe_name and all(w in o.name for w in words)]


def main():
    server_binary = required_env("LIGHTSCOPE_SERVER")
    proto_dir = required_env("LIGHTSCOPE_PYTHON_PROTO")
    scratch = tempfile.mkdtemp(prefix="lightscope-blender-test-")
    mirror = build_scene()
    addon = install_addon(proto_dir, scratch)
    driver = Driver(addon)
    link = driver.link
    server = server_process.ServerProcess(os.path.join(scratch, "data"),
                                          server=server_binary).start()
    try:
        prefs = addon.preferences.get()
        prefs.address, prefs.max_size, prefs.photons = server.address, 96, 100000

        bpy.ops.lightscope.connect()
        driver.until("connect", lambda: link.message.endswith("scene(s) on the server"))

        bpy.ops.lightscope.send_scene()
        driver.until("session", lambda: link.state == "Rendering")
        if sorted(link.objects) != ["Floor", "Mirror"] or list(link.lights) != ["Lamp"]:
            fail("the server's scene holds objects %s and lights %s"
                 % (sorted(link.objects), list(link.lights)))

        bpy.context.scene.cursor.location = PROBE_AT
        bpy.ops.lightscope.add_tool(kind="PROBE")
        probe = bpy.context.active_object
        probe.empty_display_size = PROBE_RADIUS
        bpy.context.view_layer.update()  # the depsgraph handler sees the new Empty
        start = time.monotonic()
        found = driver.until("a curve named with the lamp and the mirror",
                             lambda: curves(probe.name, "Lamp", "Mirror"), PATH_TIMEOUT)
        print("test_addon: %r after %.1f s" % (found[0].name, time.monotonic() - start))

        pixels = numpy.empty(96 * 54 * 4, dtype=numpy.float32)
        image = driver.until("the render image", lambda: bpy.data.images.get("Lightscope render"))
        if tuple(image.size) != (96, 54):
            fail("render image of %s pixels, expected 96 x 54" % (tuple(image.size),))
        image.pixels.foreach_get(pixels)
        rgb = pixels.reshape(-1, 4)[:, :3]
        if not rgb.max() > 0.0:
            fail("the render image is all black")

        answered = link.edits_answered
        mirror.location.x += MIRROR_MOVE
        bpy.context.view_layer.update()
        driver.until("the server accepts the mirror's move",
                     lambda: link.edits_answered > answered)
        base = link.edit_base_version
        driver.until("light paths of the edited scene", lambda: link.paths_version.get(
            probe.name, 0) > base and link.paths.get(probe.name))
        if curves(probe.name, "Mirror"):
            fail("a mirror curve is still there after the mirror moved %.0f m: %s"
                 % (MIRROR_MOVE, [o.name for o in curves(probe.name, "Mirror")]))
        if not curves(probe.name, "Lamp"):
            fail("no lamp curve after the edit: %s" % link.paths[probe.name])

        pump = link.pump
        bpy.ops.preferences.addon_disable(module="lightscope_blender")
        if not pump.done.wait(10.0):
            fail("disabling the add-on left its Watch stream running")
        times = link.stats.update_ms
        print(json.dumps({
            "benchmark": "blender_addon",
            "timer_ms_per_update_median": round(statistics.median(times), 3),
            "timer_ms_per_update_max": round(max(times), 3),
            "updates": len(times),
            "send_scene_to_first_image_s": round(link.stats.first_image_s, 3),
            "image": [96, 54], "photons_per_pass": 100000}))
    finally:
        server.stop()
    print("test_addon: OK")


main()
