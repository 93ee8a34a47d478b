# Owns live edits: a depsgraph handler notes what changed (cheaply, on every update); at most
# FLUSH_HZ times a second flush() compares the changed objects, the camera, the lights and the
# materials with what the server was last sent and sends the differences as one EditScene and
# one SetCamera on the request thread, and hands the changed tool Empties to tools.sync.
# Transforms go as world-space moves (new x old^-1).
import math
import time

import bpy

from . import axes, camera, dependencies, tools
from .link import LINK

FLUSH_HZ = 10.0
WATTS_TO_LUMENS = 683.0  # the glTF exporter's convert_lighting_mode="SPEC"
TOLERANCE = 1e-6


class Changes:
    def __init__(self):
        self.objects = set()
        self.tools = set()         # tool Empties (or Empties that were tools) updated
        self.collections = False   # objects linked or unlinked: a tool's Empty may be gone
        self.camera = self.lights = self.materials = False
        self.last_flush = 0.0
        self.in_flight = False

    def any(self):
        return (bool(self.objects) or bool(self.tools) or self.collections or self.camera
                or self.lights or self.materials)


CHANGES = Changes()


def compare_everything():
    """The next flush compares every object, light and material and the camera with what the
    server was sent (used when a session opens: the user may have edited during the upload;
    tools.sync adds every tool Empty then)."""
    CHANGES.objects.update(LINK.objects)
    CHANGES.camera = CHANGES.lights = CHANGES.materials = True


def on_depsgraph_update(scene, depsgraph):
    """bpy.app.handlers.depsgraph_update_post: notes what changed, sends nothing."""
    if not LINK.live:
        return
    for update in depsgraph.updates:
        data = update.id
        if isinstance(data, bpy.types.Object):
            if data.name in LINK.tools or tools.is_tool(data):
                CHANGES.tools.add(data.name)
            if update.is_updated_transform:
                CHANGES.objects.add(data.name)
                if scene.camera is not None and data.name == scene.camera.name:
                    CHANGES.camera = True
        elif isinstance(data, (bpy.types.Material, bpy.types.ShaderNodeTree)):
            CHANGES.materials = True
        elif isinstance(data, bpy.types.Light):
            CHANGES.lights = True
        elif isinstance(data, bpy.types.Camera):
            CHANGES.camera = True
        elif isinstance(data, bpy.types.Collection):
            CHANGES.collections = True


# -- what Blender holds now, in the API's terms ------------------------------------------------


def light_fields(light):
    """A light datablock -> LightEdit fields: colour, and intensity in cd (point, spot: W / 4 pi
    x 683, the exporter's conversion) or lx (sun: W/m^2 x 683)."""
    watts = light.energy if light.type == "SUN" else light.energy / (4.0 * math.pi)
    return {"color": tuple(light.color), "intensity": watts * WATTS_TO_LUMENS}


def material_fields(material):
    """A material's Principled BSDF -> MaterialEdit fields (base colour linear, emission =
    colour x strength as the exporter writes emissiveFactor x emissive_strength, clearcoat and
    its roughness as the exporter writes KHR_materials_clearcoat)."""
    if not material.use_nodes:
        return {"base_color": tuple(material.diffuse_color[:3])}
    node = next((n for n in material.node_tree.nodes if n.type == "BSDF_PRINCIPLED"), None)
    if node is None:
        return {}
    value = lambda socket: node.inputs[socket].default_value  # noqa: E731
    strength = value("Emission Strength")
    return {"base_color": tuple(value("Base Color")[:3]), "metallic": value("Metallic"),
            "roughness": value("Roughness"), "transmission": value("Transmission"),
            "emission": tuple(c * strength for c in value("Emission")[:3]),
            "clearcoat": value("Clearcoat"), "clearcoat_roughness": value("Clearcoat Roughness")}


def _changed(key, fields):
    """The fields that differ from what the server was last sent under `key`; records them."""
    before = LINK.sent.get(key, {})
    diff = {}
    for name, v in fields.items():
        old = before.get(name)
        if old is None or any(abs(a - b) > TOLERANCE for a, b in
                              zip(v if isinstance(v, tuple) else (v,),
                                  old if isinstance(old, tuple) else (old,))):
            diff[name] = v
    LINK.sent[key] = dict(fields)
    return diff


def snapshot(scene, view):
    """At export: what the exported file holds (every object's matrix, every material's and
    light's fields, the camera), to become what the server has once the upload succeeds."""
    sent = {("matrix", o.name): o.matrix_world.copy() for o in scene.objects}
    sent.update({("material", m.name): material_fields(m) for m in bpy.data.materials})
    sent.update({("light", light.name): light_fields(light) for light in bpy.data.lights})
    sent["camera"] = view
    return sent


def _transforms(scene):
    out = {}
    for name in CHANGES.objects:
        object_id, obj = LINK.objects.get(name), scene.objects.get(name)
        if object_id is None or obj is None:
            continue
        new, old = obj.matrix_world.copy(), LINK.sent.get(("matrix", name))
        if old is not None and all(abs(a - b) <= TOLERANCE for r, q in zip(new, old)
                                   for a, b in zip(r, q)):
            continue
        out[object_id] = axes.to_gltf_matrix(new @ old.inverted())
        LINK.sent[("matrix", name)] = new
    CHANGES.objects.clear()
    return out


def _edits(table, key, fields_of):
    out = {}
    for name, server_id in table.items():
        data = getattr(bpy.data, key + "s").get(name)
        if data is not None:
            diff = _changed((key, name), fields_of(data))
            if diff:
                out[server_id] = diff
    return out


def flush(scene, now=None):
    """Main thread, from the timer: sends the gathered changes if FLUSH_HZ allows and the last
    edit has been answered. Returns True when something was sent."""
    now = time.monotonic() if now is None else now
    if (not LINK.live or not CHANGES.any() or CHANGES.in_flight
            or now - CHANGES.last_flush < 1.0 / FLUSH_HZ):
        return False
    CHANGES.last_flush = now
    if CHANGES.tools or CHANGES.collections:
        CHANGES.tools, CHANGES.collections = tools.sync(scene, CHANGES.tools), False
    transforms = _transforms(scene)
    materials = _edits(LINK.materials, "material", material_fields) if CHANGES.materials else {}
    lights = _edits(LINK.lights, "light", light_fields) if CHANGES.lights else {}
    view = None
    if CHANGES.camera:
        view = camera.view_of(scene.camera, *LINK.size)
        if view == LINK.sent.get("camera"):
            view = None
        else:
            LINK.sent["camera"] = view
    CHANGES.materials = CHANGES.lights = CHANGES.camera = False
    if not (transforms or materials or lights or view):
        return False
    client, sid = LINK.client, LINK.session_id
    lc_camera = dependencies.client_module().camera

    def job():
        info = None
        if transforms or materials or lights:
            info = client.edit_scene(sid, transforms, materials, lights)
        if view is not None:
            info = client.set_camera(sid, lc_camera(**view))
        return info.scene_version

    def done(version):
        CHANGES.in_flight = False
        LINK.edit_base_version = version
        LINK.edits_answered += 1
        LINK.report_success()

    def failed(error):
        CHANGES.in_flight = False
        LINK.report_error(error)

    CHANGES.in_flight = True
    LINK.submit(job, done, failed)
    return True
