# Owns the image results: the session's progressive render ("Lightscope render", shown in any
# Image Editor that shows nothing else) and each probe's radiance cube map ("<probe> cube map",
# faces +X -X +Y -Y +Z -Z of the server's axes left to right), as float images, W/(m^2 sr).
import bpy

RENDER_IMAGE = "Lightscope render"


def show_image(name, width, height, rgba):
    """Copies flat RGBA float32 pixels (row 0 at the bottom) into the float image `name`."""
    image = bpy.data.images.get(name)
    if image is None:
        image = bpy.data.images.new(name, width, height, alpha=True, float_buffer=True)
        _show_in_image_editors(image)
    elif tuple(image.size) != (width, height):
        image.scale(width, height)
    image.pixels.foreach_set(rgba)
    image.update()
    return image


def _show_in_image_editors(image):
    for window in getattr(bpy.context.window_manager, "windows", []):
        for area in window.screen.areas:
            if area.type == "IMAGE_EDITOR" and area.spaces.active.image is None:
                area.spaces.active.image = image
