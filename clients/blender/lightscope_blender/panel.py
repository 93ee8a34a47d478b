# Owns the "Lightscope" tab of the 3D view's sidebar: connection (address, token, state and the
# last error), Send scene, the tools, the active tool's settings and its light paths.
import bpy

from . import dependencies, preferences
from .link import LINK


class LIGHTSCOPE_PT_main(bpy.types.Panel):
    bl_label = "Lightscope"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "Lightscope"

    def draw(self, context):
        layout = self.layout
        prefs = preferences.get(context)
        box = layout.box()
        box.prop(prefs, "address")
        box.prop(prefs, "token")
        box.operator("lightscope.connect")
        box.label(text="State: " + LINK.state)
        for message in (dependencies.error(), LINK.message):
            if message:
                box.label(text=message, icon="ERROR" if LINK.state == "Error" else "INFO")
        row = layout.row()
        row.operator("lightscope.send_scene", icon="EXPORT")
        row.operator("lightscope.stop", icon="CANCEL")
        layout.prop(prefs, "max_size")
        if LINK.stats.first_image_s is not None:
            layout.label(text="First image after %.2f s" % LINK.stats.first_image_s)
        row = layout.row(align=True)
        for kind, label in (("PROBE", "Probe"), ("VOLUME", "Volume"), ("EMITTER", "Emitter")):
            row.operator("lightscope.add_tool", text=label).kind = kind
        obj = context.active_object
        if obj is not None and obj.type == "EMPTY":
            self.draw_tool(layout, obj)

    @staticmethod
    def draw_tool(layout, obj):
        tool = obj.lightscope
        box = layout.box()
        box.prop(tool, "kind")
        if tool.kind == "NONE":
            return
        box.prop(tool, "selection")
        if tool.selection == "expression":
            box.prop(tool, "expression")
        if tool.kind == "PROBE" and obj.empty_display_type == "CIRCLE":
            box.prop(tool, "side")
        if tool.kind == "VOLUME":
            box.prop(tool, "resolution")
            box.prop(tool, "density")
        if obj.name in LINK.probe_readouts:
            box.label(text="%.4g lx" % LINK.probe_readouts[obj.name])
        for description, share in LINK.paths.get(obj.name, []):
            box.label(text=description, icon="CURVE_PATH")


CLASSES = (LIGHTSCOPE_PT_main,)
