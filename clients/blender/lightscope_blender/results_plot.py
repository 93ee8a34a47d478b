# Owns a probe's spherical plot (paper §4.2) as a mesh object "<probe> plot" in world space,
# its vertices coloured by the radiance chroma the server computed (a "Col" point colour
# attribute), rebuilt in place on each update.
import bpy
import numpy

from . import results_collection as rc

COLOURS = "Col"


def show_plot(scene, probe_name, positions, colours, indices):
    obj = rc.result_object(scene, probe_name + " plot", bpy.data.meshes.new, probe_name)
    mesh = obj.data
    mesh.clear_geometry()
    triangles = len(indices) // 3
    mesh.vertices.add(len(positions))
    mesh.vertices.foreach_set("co", numpy.ascontiguousarray(positions).reshape(-1))
    mesh.loops.add(len(indices))
    mesh.loops.foreach_set("vertex_index", indices)
    mesh.polygons.add(triangles)
    mesh.polygons.foreach_set("loop_start", numpy.arange(0, len(indices), 3, dtype=numpy.int32))
    mesh.polygons.foreach_set("loop_total", numpy.full(triangles, 3, dtype=numpy.int32))
    attribute = mesh.color_attributes.get(COLOURS) or mesh.color_attributes.new(
        COLOURS, "FLOAT_COLOR", "POINT")
    rgba = numpy.ones((len(colours), 4), dtype=numpy.float32)
    rgba[:, :3] = colours
    attribute.data.foreach_set("color", rgba.reshape(-1))
    mesh.update()
    return obj
