# Owns a volume tool's result: the Volume object "<volume> volume" showing the newest .vdb the
# stream thread wrote (grids "density" = luminance, "color" = RGB radiance, W/(m^2 sr m)).
import bpy

from . import results_collection as rc


def show_volume(scene, volume_name, path):
    obj = rc.result_object(scene, volume_name + " volume", bpy.data.volumes.new, volume_name)
    obj.data.filepath = path  # a new file each update: Blender reloads the grids
    return obj
