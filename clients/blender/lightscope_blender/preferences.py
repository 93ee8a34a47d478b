# Owns the add-on preferences: the server address and bearer token. They live in Blender's user
# preferences, never in the .blend file, so a token does not travel with a scene.
import bpy


class LightscopePreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    address: bpy.props.StringProperty(
        name="Server", default="127.0.0.1:50051",
        description="host:port of the lightscope-server gRPC port")
    token: bpy.props.StringProperty(
        name="Token", default="", subtype="PASSWORD",
        description="Bearer token (the server's --token-file); empty for none")
    max_size: bpy.props.IntProperty(
        name="Image size", default=256, min=16, max=4096,
        description="Longest side of the session's image in pixels (the render's aspect)")
    photons: bpy.props.IntProperty(
        name="Photons per pass", default=100000, min=1000, max=100000000)

    def draw(self, context):
        for name in ("address", "token", "max_size", "photons"):
            self.layout.prop(self, name)


def get(context=None):
    return (context or bpy.context).preferences.addons[__package__].preferences
