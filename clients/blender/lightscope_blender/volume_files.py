# Owns turning a volume tool's stream (VolumeUpdate, LOG8_ZLIB or float32) into OpenVDB files
# on the stream thread (no bpy): each update decoded and written as a new .vdb in a scratch
# folder, placed in Blender's axes, the few newest kept (Blender may still be reading one).
import collections
import os
import shutil
import tempfile
import zlib

import numpy

from . import axes, encodings, vdb

KEEP = 3  # newest files kept per session


def volume_grid(update):
    """VolumeUpdate -> (res, res, res, 3) float32 array indexed [z, y, x], W/(m^2 sr m)."""
    n = update.resolution
    if update.encoding == encodings.events().VOLUME_ENCODING_FLOAT32:  # Export
        values = numpy.frombuffer(update.radiance, dtype=encodings.FLOAT32)
    else:  # VOLUME_ENCODING_LOG8_ZLIB (Watch)
        codes = numpy.frombuffer(zlib.decompress(update.radiance), dtype=numpy.uint8)
        levels = numpy.arange(encodings.LOG8_TOP + 1) / encodings.LOG8_TOP
        table = update.max_radiance * numpy.exp2(encodings.LOG8_STOPS * (levels - 1.0))
        table[0] = 0.0  # no light
        values = table[codes]
    return numpy.asarray(values, dtype=numpy.float32).reshape(n, n, n, 3)


def index_to_world(update):
    """OpenVDB's row-vector matrix from voxel index (i, j, k), voxel centres, to Blender world
    space: the centre of voxel i is centre + axis_x h_x ((i + 0.5) 2 / n - 1), and so on."""
    n = update.resolution
    h = (update.half_extent.x, update.half_extent.y, update.half_extent.z)
    box = [numpy.array([a.x, a.y, a.z]) for a in (update.axis_x, update.axis_y, update.axis_z)]
    centre = numpy.array([update.centre.x, update.centre.y, update.centre.z])
    to_blender = axes.TO_GLTF.T
    m = numpy.identity(4)
    for row, (axis, half) in enumerate(zip(box, h)):
        m[row, :3] = to_blender @ (axis * half * 2.0 / n)
        centre = centre + axis * half * (1.0 / n - 1.0)
    m[3, :3] = to_blender @ centre
    return m


class VolumeFiles:
    """The EventDecoder's volume step: update -> path of a new .vdb ("density" = luminance,
    "color" = RGB radiance)."""

    def __init__(self):
        self.folder = tempfile.mkdtemp(prefix="lightscope-volumes-")
        self.count = 0
        self.written = collections.deque()

    def __call__(self, update):
        path = os.path.join(self.folder, "volume-%d-%d.vdb" % (update.tool_id, self.count))
        self.count += 1
        grid = volume_grid(update).transpose(2, 1, 0, 3)  # -> [x, y, z]
        vdb.write(path, grid, index_to_world(update),
                  [("lightscope:unit", "W/(m^2 sr m)"),
                   ("lightscope:iteration", str(update.iteration))])
        self.written.append(path)
        while len(self.written) > KEEP:
            os.remove(self.written.popleft())
        return path

    def close(self):
        shutil.rmtree(self.folder, ignore_errors=True)
