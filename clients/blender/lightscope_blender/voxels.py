# Owns decoding a volume tool's grid (VolumeUpdate, LOG8_ZLIB or float32) and picking its lit
# voxels as points in Blender's axes, on the stream thread (no bpy).
import zlib

import numpy

from . import axes

FLOOR = 1e-3          # of the peak luminance: dimmer voxels are left out
MAX_POINTS = 20000    # the brightest ones are kept beyond this


def lit_voxels(update, grid):
    """(positions (n, 3) Blender space, chroma (n, 3), luminance (n,)) of the lit voxels of a
    VolumeUpdate and its decoded [z, y, x, rgb] grid. Runs on the stream thread."""
    n = update.resolution
    luminance = grid @ numpy.array([0.2126, 0.7152, 0.0722], dtype=numpy.float32)
    peak = float(luminance.max()) if luminance.size else 0.0
    if peak <= 0.0:
        return numpy.zeros((0, 3)), numpy.zeros((0, 3)), numpy.zeros(0)
    z, y, x = numpy.nonzero(luminance > peak * FLOOR)
    values = luminance[z, y, x]
    if len(values) > MAX_POINTS:
        keep = numpy.argsort(values)[-MAX_POINTS:]
        z, y, x, values = z[keep], y[keep], x[keep], values[keep]
    # Voxel centres in the box's frame, [-1, 1] per axis, then to world (glTF) space.
    local = (numpy.stack((x, y, z), axis=1) + 0.5) / n * 2.0 - 1.0
    h = update.half_extent
    frame = numpy.array([[a.x, a.y, a.z] for a in (update.axis_x, update.axis_y, update.axis_z)])
    centre = numpy.array([update.centre.x, update.centre.y, update.centre.z])
    world = centre + (local * [h.x, h.y, h.z]) @ frame
    rgb = grid[z, y, x]
    chroma = rgb / numpy.maximum(rgb.max(axis=1, keepdims=True), 1e-30)
    return axes.points_to_blender(world.reshape(-1)), chroma, values


def volume_grid(update):
    """VolumeUpdate -> (res, res, res, 3) float32 array indexed [z, y, x], W/(m^2 sr m)."""
    n = update.resolution
    if update.encoding == 2:  # FLOAT32 (Export)
        values = numpy.frombuffer(update.radiance, dtype="<f4")
    else:  # LOG8_ZLIB (Watch)
        codes = numpy.frombuffer(zlib.decompress(update.radiance), dtype=numpy.uint8)
        table = update.max_radiance * numpy.exp2(16.0 * (numpy.arange(256) / 255.0 - 1.0))
        table[0] = 0.0
        values = table[codes]
    return numpy.asarray(values, dtype=numpy.float32).reshape(n, n, n, 3)
