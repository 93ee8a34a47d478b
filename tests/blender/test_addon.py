# Owns the headless Blender test of the Lightscope add-on (issue 11's "How we know it works"):
# install the zip and enable it, build a point light + floor + mirror scene, send it to a real
# lightscope-server on loopback, add a probe Empty, and check the light-path curves, a live
# edit, the image, and that only the tool Empties that changed are synced; prints the speed
# figures (timer ms per update, Send scene -> first image) as one JSON line.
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
LAMP_AT = (-1.0, 0.0, 1.0)
STEADY = 3.0                 # s of updates (probe, paths, image) timed for the speed figures
PLOT_VERTICES = 10 * 4 ** 3 + 2   # the server's default geodesic level, 3
MOVES = 10                   # moves of a non-tool object, each sent and answered
PROBE_MOVE = 0.05            # m up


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
    """A grey floor, a vertical mirror at x = 1 facing the lamp (clearcoated), a 1000 W point light, a
    camera looking at them (Blender axes, Z up)."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y = 160, 90
    plane("Floor", 6.0, (0, 0, 0), (0, 0, 0), (0.3, 0.3, 0.3), 0.0, 1.0)
    mirror = plane("Mirror", 2.0, (1, 0, 1), (0, math.pi / 2, 0), (0.95, 0.95, 0.95), 1.0, 0.0)
    coat = mirror.data.materials[0].node_tree.nodes["Principled BSDF"].inputs
    coat["Clearcoat"].default_value, coat["Clearcoat Roughness"].default_value = 0.5, 0.1
    lamp_data = bpy.data.lights.new("Lamp", "POINT")
    lamp_data.energy = 1000.0
    lamp = bpy.data.objects.new("Lamp", lamp_data)
    lamp.location = LAMP_AT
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

    def until(self, what, condition, timeout=STEP_TIMEOUT, check_errors=True):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            self.tick()
            value = condition()
            if value:
                return value
            if check_errors and self.link.state == "Error":
                fail("%s: the add-on reports %s" % (what, self.link.message))
            time.sleep(TICK)
        fail("%s: not within %.0f s (state %s, message %r, paths %r)"
             % (what, timeout, self.link.state, self.link.message, self.link.paths))


def curves(probe_name, *words):
    """Light-path curve objects of the probe whose names contain every word."""
    coll = bpy.data.collections.get("Lightscope results")
    return [o for o in (coll.objects if coll else []) if o.type == "CURVE"
            and o.get("lightscope_result") == probe_name and all(w in o.name for w in words)]


def check_image(name, size):
    """The image exists at `size` and is not all black."""
    image = bpy.data.images.get(name)
    if image is None or tuple(image.size) != size:
        fail("image %r: %s, expected %s pixels" % (name, image and tuple(image.size), size))
    pixels = numpy.empty(size[0] * size[1] * 4, dtype=numpy.float32)
    image.pixels.foreach_get(pixels)
    if not pixels.reshape(-1, 4)[:, :3].max() > 0.0:
        fail("image %r is all black" % name)


def check_plot(probe):
    """The spherical plot: the server's geodesic sphere with vertex colours, its longest spike
    pointing at the lamp, the strongest light the probe sees (this also checks the change of
    axes both ways)."""
    obj = bpy.data.objects.get(probe.name + " plot")
    if obj is None or len(obj.data.vertices) != PLOT_VERTICES or "Col" not in obj.data.attributes:
        fail("no spherical plot mesh of %d coloured vertices" % PLOT_VERTICES)
    centre = numpy.array(probe.location)
    co = numpy.empty(PLOT_VERTICES * 3, dtype=numpy.float32)
    obj.data.vertices.foreach_get("co", co)
    spikes = co.reshape(-1, 3) - centre
    longest = spikes[numpy.argmax(numpy.linalg.norm(spikes, axis=1))]
    to_lamp = numpy.array(LAMP_AT) - centre
    cosine = longest @ to_lamp / (numpy.linalg.norm(longest) * numpy.linalg.norm(to_lamp))
    if cosine < 0.95:
        fail("the plot's longest spike %s is not towards the lamp %s" % (longest, to_lamp))


def check_vdb_writer(addon, scratch):
    """The add-on's OpenVDB writer, read back by Blender's OpenVDB: a Gaussian blob of RGB
    (1, 0.5, 0.25) x exp(-r^2 / 30) (r in voxels) at voxel (10, 16, 20) of a 32^3 grid, voxel
    size 0.1 m, origin (1, 2, 3). The "density" grid is its luminance, 0.588 x exp(-r^2 / 30),
    so Blender's Volume to Mesh at 0.3 meshes a sphere of radius sqrt(30 ln(0.588 / 0.3)) =
    4.5 voxels around (2.0, 3.6, 5.0) m: the radius within half a voxel, the centre within
    0.75 voxel (Blender's mesher puts it half a voxel towards +x +y +z)."""
    n = 32
    x, y, z = numpy.meshgrid(numpy.arange(n), numpy.arange(n), numpy.arange(n), indexing="ij")
    blob = numpy.exp(-((x - 10) ** 2 + (y - 16) ** 2 + (z - 20) ** 2) / 30.0)
    blob[blob < 1e-3] = 0.0
    m = numpy.identity(4)
    m[0, 0] = m[1, 1] = m[2, 2] = 0.1
    m[3, :3] = (1.0, 2.0, 3.0)
    path = os.path.join(scratch, "blob.vdb")
    addon.vdb.write(path, numpy.stack([blob, 0.5 * blob, 0.25 * blob], axis=-1), m)
    volume = bpy.data.volumes.new("blob")
    volume.filepath = path
    volume_object = bpy.data.objects.new("blob", volume)
    mesher = bpy.data.objects.new("blob mesh", bpy.data.meshes.new("blob mesh"))
    for obj in (volume_object, mesher):
        bpy.context.scene.collection.objects.link(obj)
    modifier = mesher.modifiers.new("to mesh", "VOLUME_TO_MESH")
    modifier.object, modifier.grid_name, modifier.threshold = volume_object, "density", 0.3
    bpy.context.view_layer.update()
    mesh = mesher.evaluated_get(bpy.context.evaluated_depsgraph_get()).to_mesh()
    co = numpy.array([list(v.co) for v in mesh.vertices])
    want = math.sqrt(30.0 * math.log(0.5879 / 0.3)) * 0.1
    if len(co) == 0:
        fail("Blender meshed nothing from the written .vdb")
    centre, radius = co.mean(axis=0), numpy.linalg.norm(co - co.mean(axis=0), axis=1).mean()
    if numpy.abs(centre - (2.0, 3.6, 5.0)).max() > 0.075 or abs(radius - want) > 0.05:
        fail("the .vdb blob meshes around %s with radius %.3f m, expected (2.0, 3.6, 5.0) and "
             "%.3f m" % (centre, radius, want))
    for obj in (mesher, volume_object):
        bpy.data.objects.remove(obj)


def check_disc_probe(driver, link, probe):
    """The probe Empty turned into a Circle facing the lamp (local Y rotated to -X): the add-on
    sends UpdateProbe (same tool id) with the disc normal in the server's axes, (-1, 0, 0)."""
    tool_id = link.tools[probe.name].tool_id
    probe.empty_display_type = "CIRCLE"
    probe.rotation_euler = (0.0, 0.0, math.pi / 2)
    bpy.context.view_layer.update()
    state = driver.until("the disc probe", lambda: (
        not link.tools[probe.name].pending and "normal" in link.tools[probe.name].definition
        and link.tools[probe.name]))
    if state.tool_id != tool_id or not close(state.definition["normal"], (-1.0, 0.0, 0.0)):
        fail("disc probe %s (tool %s), expected tool %s with normal (-1, 0, 0)"
             % (state.definition, state.tool_id, tool_id))


def check_bad_expression(driver, link, probe):
    """A light-path expression the server refuses: the panel shows INVALID_ARGUMENT with the
    server's reason and the probe keeps its tool; a good one afterwards clears the error."""
    tool_id = link.tools[probe.name].tool_id
    errors = len(link.errors)
    probe.lightscope.selection, probe.lightscope.expression = "expression", "L (S D"
    bpy.context.view_layer.update()
    driver.until("the refused expression", lambda: len(link.errors) > errors,
                 check_errors=False)
    if not link.errors[-1].startswith("INVALID_ARGUMENT: ") or "unclosed" not in link.errors[-1]:
        fail("a refused expression shows %r" % link.errors[-1])
    if link.tools[probe.name].tool_id != tool_id:
        fail("the refused UpdateProbe lost the probe's tool id")
    probe.lightscope.expression = "L.*S D"
    bpy.context.view_layer.update()
    good = {"expression": "L.*S D"}
    driver.until("the accepted expression", lambda: (
        link.tools[probe.name].definition["selection"] == good
        and not link.tools[probe.name].pending and link.state == "Rendering"), check_errors=False)


def check_volume_and_particles(driver):
    """A volume box and an emitter Empty: a Volume object of the box's grids (OpenVDB), lit
    inside the box, and particle trails. Returns the volume and emitter Empties."""
    bpy.context.scene.cursor.location = (0.0, 0.0, 1.0)
    bpy.ops.lightscope.add_tool(kind="VOLUME")
    volume = bpy.context.active_object
    bpy.ops.lightscope.add_tool(kind="EMITTER")
    emitter = bpy.context.active_object
    bpy.context.view_layer.update()
    name = volume.name + " volume"

    def lit_voxels():
        """The Volume object's bounds once its newest .vdb holds light, else None."""
        obj = bpy.data.objects.get(name)
        if obj is None:
            return None
        if not obj.data.grids.load() or sorted(g.name for g in obj.data.grids) != ["color",
                                                                                 "density"]:
            fail("the volume's .vdb did not load: %r" % obj.data.grids.error_message)
        bpy.context.view_layer.update()
        corners = numpy.array([list(c) for c in obj.evaluated_get(
            bpy.context.evaluated_depsgraph_get()).bound_box])
        return corners.tolist() if numpy.ptp(corners, axis=0).min() > 0 else None

    corners = numpy.array(driver.until("a VDB Volume object with light in it", lit_voxels))
    voxel = 2.0 * volume.empty_display_size / volume.lightscope.resolution
    inside = numpy.abs(corners - (0.0, 0.0, 1.0)).max() <= volume.empty_display_size + voxel
    if not inside or numpy.ptp(corners, axis=0).min() < voxel:
        fail("the volume's voxels span %s, not inside the box of half size %.2f m around "
             "(0, 0, 1)" % (corners, volume.empty_display_size))
    driver.until("particle trails", lambda: (
        bpy.data.objects.get("Particle trails " + emitter.name) or None) and len(
        bpy.data.objects["Particle trails " + emitter.name].data.splines) > 0)
    return volume, emitter


def definitions_computed(addon, action):
    """The names of the objects whose tool definition the add-on computed while action() ran."""
    names, definition = [], addon.tools.definition
    addon.tools.definition = lambda obj: names.append(obj.name) or definition(obj)
    try:
        action()
    finally:
        addon.tools.definition = definition
    return names


def check_only_changed_tools_synced(addon, driver, link, mirror, probe):
    """Moving a non-tool object MOVES times, each move sent and answered, looks at no tool
    Empty (the add-on used to look at every object of the scene on any object update); moving
    the probe looks at the probe alone and moves it on the server by UpdateProbe (same id)."""
    def move_mirror():
        for _ in range(MOVES):
            answered = link.edits_answered
            mirror.location.y += 0.01
            bpy.context.view_layer.update()
            driver.until("the server accepts a mirror move",
                         lambda: link.edits_answered > answered)

    looked_at = definitions_computed(addon, move_mirror)
    if looked_at:
        fail("%d moves of the mirror looked at the tool definitions of %d objects: %s"
             % (MOVES, len(looked_at), sorted(set(looked_at))))
    tool_id = link.tools[probe.name].tool_id

    def move_probe():
        probe.location.z += PROBE_MOVE
        bpy.context.view_layer.update()
        want = addon.axes.to_gltf(probe.matrix_world.translation)
        driver.until("the probe's move", lambda: not link.tools[probe.name].pending and close(
            link.tools[probe.name].definition["centre"], want))

    looked_at = definitions_computed(addon, move_probe)
    if set(looked_at) != {probe.name} or link.tools[probe.name].tool_id != tool_id:
        fail("moving the probe looked at %s and left tool %s, expected the probe alone and "
             "tool %s" % (sorted(set(looked_at)), link.tools[probe.name].tool_id, tool_id))


def check_tools_removed(driver, link, probe, volume, emitter):
    """Renaming the volume box re-adds its tool under the new name and deleting the emitter
    Empty removes its tool: the server's tools are the add-on's, the old names' results gone."""
    old = volume.name, emitter.name
    volume.name = "Renamed box"
    bpy.data.objects.remove(emitter)
    bpy.context.view_layer.update()
    names = sorted([probe.name, volume.name])

    def in_step():
        if sorted(link.tools) != names or any(s.pending for s in link.tools.values()):
            return False
        on_server = link.client.get_session(link.session_id).tools
        return sorted(t.tool_id for t in on_server) == sorted(
            s.tool_id for s in link.tools.values())

    driver.until("the server's tools after a rename and a delete", in_step)
    left = [o.name for o in bpy.data.objects if o.get("lightscope_result") in old]
    if left:
        fail("results of the renamed and deleted tools are still there: %s" % left)


def close(a, b, tolerance=1e-5):
    return all(abs(x - y) <= tolerance * max(1.0, abs(y)) for x, y in zip(a, b))


def check_edit_values_match_the_export(addon, link):
    """What live edits send for the lamp, the materials and the camera equals what the glTF
    exporter wrote for them, as the server read it: edits and export agree on units and axes."""
    lamp = link.scene.lights[0]
    sent = addon.live_edits.light_fields(bpy.data.lights["Lamp"])
    if not close([sent["intensity"]] * 3, [lamp.intensity.r, lamp.intensity.g, lamp.intensity.b]):
        fail("lamp intensity %s cd for the edits, %s in the export" % (sent, lamp.intensity))
    for m in link.scene.materials:
        fields = addon.live_edits.material_fields(bpy.data.materials[m.name])
        if not close(fields["base_color"] + (fields["metallic"], fields["roughness"]),
                     (m.base_color.r, m.base_color.g, m.base_color.b, m.metallic, m.roughness)):
            fail("material %s: %s for the edits, %s in the export" % (m.name, fields, m))
        coat = (fields["clearcoat"], fields["clearcoat_roughness"])
        if not close(coat[:1], (m.clearcoat,)) or (
                m.clearcoat > 0 and not close(coat[1:], (m.clearcoat_roughness,))):
            fail("material %s: clearcoat %s for the edits, %s in the export"
                 % (m.name, coat, (m.clearcoat, m.clearcoat_roughness)))
    view = addon.camera.view_of(bpy.context.scene.camera, 160, 90)  # the render's aspect
    exported = link.scene.cameras[0].camera
    for name in ("position", "forward", "up"):
        v = getattr(exported, name)
        if not close(view[name], (v.x, v.y, v.z)):
            fail("camera %s %s for the edits, %s in the export" % (name, view[name], v))
    if not close([view["vertical_fov_radians"]], [exported.vertical_fov_radians]):
        fail("camera field of view %s, %s in the export" % (view, exported))


def check_live_edits(driver, link):
    """Lamp power, a material and the camera changed together: one throttled round of EditScene
    and SetCamera that the server accepts."""
    answered = link.edits_answered
    bpy.data.lights["Lamp"].energy = 1500.0
    bsdf = bpy.data.materials["Floor"].node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.5, 0.2, 0.2, 1.0)
    bpy.context.scene.camera.location.z += 0.5
    bpy.context.view_layer.update()
    driver.until("the server accepts the lamp, floor and camera edits",
                 lambda: link.edits_answered > answered)
    if link.sent[("light", "Lamp")]["intensity"] != 1500.0 / (4 * math.pi) * 683.0:
        fail("the lamp's new power was not sent: %s" % link.sent[("light", "Lamp")])


def main():
    server_binary = required_env("LIGHTSCOPE_SERVER")
    proto_dir = required_env("LIGHTSCOPE_PYTHON_PROTO")
    scratch = tempfile.mkdtemp(prefix="lightscope-blender-test-")
    mirror = build_scene()
    addon = install_addon(proto_dir, scratch)
    check_vdb_writer(addon, scratch)
    driver = Driver(addon)
    link = driver.link
    server = server_process.ServerProcess(os.path.join(scratch, "data"),
                                          server=server_binary).start()
    try:
        prefs = addon.preferences.get()
        prefs.address, prefs.max_size, prefs.photons = server.address, 96, 100000

        with server_process.refusing_address() as nobody:
            prefs.address = nobody
            bpy.ops.lightscope.connect()
            driver.until("the connection error", lambda: link.state == "Error",
                         check_errors=False)
        if not link.message.startswith("UNAVAILABLE: "):
            fail("a refused connection shows %r" % link.message)
        prefs.address = server.address
        bpy.ops.lightscope.connect()
        driver.until("connect", lambda: link.message.endswith("scene(s) on the server"))

        bpy.ops.lightscope.send_scene()
        driver.until("session", lambda: link.state == "Rendering")
        if sorted(link.objects) != ["Floor", "Mirror"] or list(link.lights) != ["Lamp"]:
            fail("the server's scene holds objects %s and lights %s"
                 % (sorted(link.objects), list(link.lights)))

        check_edit_values_match_the_export(addon, link)

        bpy.context.scene.cursor.location = PROBE_AT
        bpy.ops.lightscope.add_tool(kind="PROBE")
        probe = bpy.context.active_object
        probe.empty_display_size = PROBE_RADIUS
        bpy.context.view_layer.update()  # the depsgraph handler sees the new Empty
        start = time.monotonic()
        found = driver.until("a curve named with the lamp and the mirror",
                             lambda: curves(probe.name, "Lamp", "Mirror"), PATH_TIMEOUT)
        print("test_addon: %r after %.1f s" % (found[0].name, time.monotonic() - start))

        steady_end = time.monotonic() + STEADY
        driver.until("%.0f s of updates" % STEADY, lambda: time.monotonic() > steady_end)
        timed = list(link.stats.update_ms), list(link.stats.update_cpu_ms)
        shown = sorted(o.name for o in curves(probe.name))
        if len(shown) != len(link.paths[probe.name]):  # replaced in place, never duplicated
            fail("%d path curves after %d updates for %d paths: %s" % (
                len(shown), len(timed[0]), len(link.paths[probe.name]), shown))

        check_image("Lightscope render", (96, 54))
        check_image(probe.name + " cube map", (6 * 32, 32))
        check_plot(probe)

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

        check_live_edits(driver, link)
        check_only_changed_tools_synced(addon, driver, link, mirror, probe)
        check_disc_probe(driver, link, probe)
        check_bad_expression(driver, link, probe)
        volume, emitter = check_volume_and_particles(driver)
        check_tools_removed(driver, link, probe, volume, emitter)

        pump = link.pump
        bpy.ops.preferences.addon_disable(module="lightscope_blender")
        if not pump.done.wait(10.0):
            fail("disabling the add-on left its Watch stream running")
        wall, cpu = timed
        print(json.dumps({
            "benchmark": "blender_addon",
            "timer_ms_per_update_median": round(statistics.median(wall), 3),
            "timer_ms_per_update_p90": round(numpy.percentile(wall, 90), 3),
            "timer_ms_per_update_max": round(max(wall), 3),
            "timer_cpu_ms_per_update_median": round(statistics.median(cpu), 3),
            "timer_cpu_ms_per_update_p90": round(numpy.percentile(cpu, 90), 3),
            "updates": len(wall),
            "send_scene_to_first_image_s": round(link.stats.first_image_s, 3),
            "timed_with": "a probe, its light paths and the 96 x 54 image",
            "photons_per_pass": 100000}))
    finally:
        server.stop()
    print("test_addon: OK")


main()
