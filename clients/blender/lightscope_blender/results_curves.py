# Owns the curve results: a probe's light paths as one curve object per path (named after the
# server's description, e.g. "18 % Lamp → Mirror (S) → Probe", coloured per segment by the
# light's chroma, bevel proportional to the square root of its share) and an emitter's particle
# trails as one curve object of polylines.
import math

import bpy
import numpy

from . import results_collection as rc

PATH_BEVEL = 0.5      # bevel depth of a path of share 1, in probe radii
TRAIL_BEVEL = 0.005   # m
TRAIL_COLOUR = (1.0, 0.8, 0.2)
MAX_NAME_BYTES = 63   # Blender's limit on ID names


def colour_material(rgb):
    """A shared flat material of a colour, rounded to 1/8 per channel so that few exist."""
    key = tuple(round(min(max(c, 0.0), 1.0) * 8) / 8 for c in rgb)
    name = "Lightscope %.3f %.3f %.3f" % key
    material = bpy.data.materials.get(name)
    if material is None:
        material = bpy.data.materials.new(name)
        material.diffuse_color = key + (1.0,)
    return material


def set_polylines(curve, polylines, materials):
    """Replaces a curve's splines by poly splines through each (n, 3) array of points; spline
    i uses materials[i]."""
    curve.splines.clear()
    curve.materials.clear()
    slots = {}
    for points, material in zip(polylines, materials):
        if material.name not in slots:
            slots[material.name] = len(curve.materials)
            curve.materials.append(material)
        spline = curve.splines.new("POLY")
        spline.points.add(len(points) - 1)
        co = numpy.ones((len(points), 4), dtype=numpy.float32)
        co[:, :3] = points
        spline.points.foreach_set("co", co.reshape(-1))
        spline.material_index = slots[material.name]


def _new_curve(name):
    curve = bpy.data.curves.new(name, "CURVE")
    curve.dimensions = "3D"
    curve.bevel_resolution = 2
    return curve


def path_name(description, probe_name):
    """The server's description with its final "probe" replaced by the probe's name, cut to
    Blender's name length."""
    if description.endswith("→ probe"):
        description = description[:-len("probe")] + probe_name
    return description.encode("utf-8")[:MAX_NAME_BYTES].decode("utf-8", "ignore")


def show_light_paths(scene, probe_name, probe_radius, paths):
    """One curve object per path of the probe; objects of paths that are gone are removed."""
    wanted = [path_name(p.description, probe_name) for p in paths]
    old = {o.name: o for o in rc.objects_of(probe_name, "") if o.get("lightscope_kind") == "path"}
    spare = [o for name, o in old.items() if name not in wanted]
    for name, path in zip(wanted, paths):
        obj = old.get(name)
        if obj is None and spare:
            obj = spare.pop()
            obj.name = obj.data.name = name
        elif obj is None:
            obj = rc.result_object(scene, name, _new_curve, probe_name)
            obj["lightscope_kind"] = "path"
        segments = [path.points[i:i + 2] for i in range(len(path.points) - 1)]
        chroma = path.chroma + [path.chroma[-1] if path.chroma else (1.0, 1.0, 1.0)] * (
            len(segments) - len(path.chroma))
        set_polylines(obj.data, segments, [colour_material(c) for c in chroma])
        obj.data.bevel_depth = PATH_BEVEL * probe_radius * math.sqrt(path.share)
        obj["share"] = path.share
    for obj in spare:
        rc.remove_object(obj)


def show_trails(scene, emitter_name, trails):
    """The emitter's particle trails as one curve object (one polyline per particle)."""
    obj = rc.result_object(scene, "Particle trails " + emitter_name, _new_curve, emitter_name)
    obj.data.bevel_depth = TRAIL_BEVEL
    set_polylines(obj.data, trails, [colour_material(TRAIL_COLOUR)] * len(trails))
