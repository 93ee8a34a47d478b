# Owns a volume tool's result: the lit voxels of the grid (voxels.py picks them) as a point mesh
# "<volume> voxels", world space, with the radiance's chroma as a "Col" point colour and its
# luminance (W/(m^2 sr m)) as a "luminance" attribute.
# Debian's Blender has no OpenVDB Python module and the server exports VDB files only from the
# command line, so the add-on cannot build a Volume object from the stream.
import bpy
import numpy

from . import results_collection as rc


def show_voxels(scene, volume_name, positions, chroma, luminance):
    obj = rc.result_object(scene, volume_name + " voxels", bpy.data.meshes.new, volume_name)
    mesh = obj.data
    mesh.clear_geometry()
    mesh.vertices.add(len(positions))
    mesh.vertices.foreach_set("co", numpy.ascontiguousarray(positions, numpy.float32).reshape(-1))
    colours = mesh.color_attributes.new("Col", "FLOAT_COLOR", "POINT")
    rgba = numpy.ones((len(chroma), 4), dtype=numpy.float32)
    rgba[:, :3] = chroma
    colours.data.foreach_set("color", rgba.reshape(-1))
    values = mesh.attributes.new("luminance", "FLOAT", "POINT")
    values.data.foreach_set("value", numpy.asarray(luminance, numpy.float32))
    mesh.update()
    return obj
