# Owns the session's view: the image size from the render resolution (longest side = the
# preference) and the active camera as the API's Camera (position, forward, up, vertical field
# of view), in the server's axes.
import math

from mathutils import Vector

from . import axes


def image_size(scene, longest):
    """(width, height) in pixels: the render resolution's aspect, longest side `longest`."""
    r = scene.render
    w = r.resolution_x * r.pixel_aspect_x
    h = r.resolution_y * r.pixel_aspect_y
    s = longest / max(w, h)
    return max(16, round(w * s)), max(16, round(h * s))


def vertical_fov(data, width, height):
    """Vertical field of view (radians) of a perspective camera datablock for an image of
    width x height, following its sensor fit as Blender's renderers do."""
    fit = data.sensor_fit
    if fit == "AUTO":
        sensor = data.sensor_width
        fit = "HORIZONTAL" if width >= height else "VERTICAL"
    else:
        sensor = data.sensor_width if fit == "HORIZONTAL" else data.sensor_height
    half = sensor / (2.0 * data.lens)
    if fit == "HORIZONTAL":
        half *= height / width
    return 2.0 * math.atan(half)


def view_of(camera_object, width, height):
    """The client's camera() arguments for a camera object, or None for a non-perspective one
    (the server's camera is perspective only)."""
    if camera_object is None or camera_object.data.type != "PERSP":
        return None
    m = camera_object.matrix_world
    rotation = m.to_3x3().normalized()
    forward = (rotation @ Vector((0.0, 0.0, -1.0))).normalized()
    up = (rotation @ Vector((0.0, 1.0, 0.0))).normalized()
    return dict(position=axes.to_gltf(m.translation), forward=axes.to_gltf(forward),
                up=axes.to_gltf(up),
                vertical_fov_radians=vertical_fov(camera_object.data, width, height))
