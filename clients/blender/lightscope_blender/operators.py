# Owns the add-on's operators: connect (checks address and token), send scene, stop the
# session, and add a tool Empty (probe, volume box, particle emitter) at the 3D cursor.
import bpy

from . import preferences, scene_send
from .link import LINK

TOOL_EMPTIES = {  # kind -> (display type, display size in m, name)
    "PROBE": ("SPHERE", 0.15, "Probe"),
    "VOLUME": ("CUBE", 1.0, "Volume"),
    "EMITTER": ("SPHERE", 0.3, "Emitter"),
}


class LIGHTSCOPE_OT_connect(bpy.types.Operator):
    """Connect to the server and check the token (lists its scenes)"""
    bl_idname = "lightscope.connect"
    bl_label = "Connect"

    def execute(self, context):
        prefs = preferences.get(context)
        try:
            client = LINK.connect(prefs.address, prefs.token)
        except RuntimeError as e:
            LINK.state, LINK.message = "Error", str(e)
            return {"CANCELLED"}
        LINK.state, LINK.message = "Connecting", ""

        def done(scenes):
            if not LINK.live:
                LINK.state = "Connected"
            LINK.message = "%d scene(s) on the server" % len(scenes)

        LINK.submit(client.list_scenes, done)
        return {"FINISHED"}


class LIGHTSCOPE_OT_send_scene(bpy.types.Operator):
    """Export this scene with the glTF exporter, upload it and render it live on the server"""
    bl_idname = "lightscope.send_scene"
    bl_label = "Send scene"

    def execute(self, context):
        try:
            scene_send.send_scene(context)
        except RuntimeError as e:
            LINK.state, LINK.message = "Error", str(e)
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        return {"FINISHED"}


class LIGHTSCOPE_OT_stop(bpy.types.Operator):
    """Close the session on the server and stop its stream"""
    bl_idname = "lightscope.stop"
    bl_label = "Stop"

    def execute(self, context):
        LINK.stop_session()
        LINK.state = "Connected" if LINK.client is not None else "Not connected"
        return {"FINISHED"}


class LIGHTSCOPE_OT_add_tool(bpy.types.Operator):
    """Add a Lightscope tool Empty at the 3D cursor"""
    bl_idname = "lightscope.add_tool"
    bl_label = "Add tool"
    bl_options = {"REGISTER", "UNDO"}

    kind: bpy.props.EnumProperty(items=[(k, v[2], "") for k, v in TOOL_EMPTIES.items()])

    def execute(self, context):
        display, size, name = TOOL_EMPTIES[self.kind]
        obj = bpy.data.objects.new(name, None)
        obj.empty_display_type, obj.empty_display_size = display, size
        obj.location = context.scene.cursor.location
        obj.lightscope.kind = self.kind
        context.scene.collection.objects.link(obj)
        for other in context.selected_objects:
            other.select_set(False)
        obj.select_set(True)
        context.view_layer.objects.active = obj
        return {"FINISHED"}


CLASSES = (LIGHTSCOPE_OT_connect, LIGHTSCOPE_OT_send_scene, LIGHTSCOPE_OT_stop,
           LIGHTSCOPE_OT_add_tool)
