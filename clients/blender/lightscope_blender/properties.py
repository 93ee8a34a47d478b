# Owns the properties the add-on stores in the .blend file: which Empties are Lightscope tools
# (probe, volume box, particle emitter) with their selection and settings. Nothing secret here.
import bpy

SELECTIONS = [
    ("all", "All light", "Every photon path"),
    ("direct", "Direct", "Straight from a light, no interaction yet"),
    ("indirect", "Indirect", "At least one interaction"),
    ("diffuse", "Diffuse", "Last interaction diffuse (D)"),
    ("specular", "Specular", "Last interaction a specular reflection (S)"),
    ("caustic", "Caustic", "Last interaction specular or transmission (S or T)"),
    ("expression", "Expression", "A light-path expression, e.g. L.*S D"),
]


def _changed(tool, context):
    """A tool setting changed: tag its Empty so that the depsgraph handler sees the change (a
    custom property alone does not make a depsgraph update)."""
    tool.id_data.update_tag()


class LightscopeTool(bpy.types.PropertyGroup):
    kind: bpy.props.EnumProperty(
        name="Tool", default="NONE", update=_changed,
        items=[("NONE", "None", "Not a Lightscope tool"),
               ("PROBE", "Probe", "A Sphere (radius = size) or Circle (disc, normal = local Y) "
                "Empty that gathers the light passing through it"),
               ("VOLUME", "Volume", "A Cube Empty: a voxel grid of scattered light"),
               ("EMITTER", "Emitter", "A Sphere Empty that spawns particles following the "
                "light")])
    selection: bpy.props.EnumProperty(name="Selection", items=SELECTIONS, default="all",
                                      update=_changed)
    expression: bpy.props.StringProperty(
        name="Expression", default="L.*S D", update=_changed,
        description="Light-path expression (engine/select/LPE.md), e.g. L<Lamp>.*S+D")
    side: bpy.props.EnumProperty(
        name="Side", default="front", update=_changed,
        items=[("front", "Front", "Light arriving on the side the normal (local Y) points to"),
               ("back", "Back", "Light arriving on the other side"),
               ("both", "Both", "Light from either side")])
    resolution: bpy.props.IntProperty(name="Voxels per edge", default=32, min=32, max=256,
                                      update=_changed)
    density: bpy.props.FloatProperty(name="Density (1/m)", default=1.0, min=1e-4,
                                     update=_changed)


def selection_of(tool):
    """The client's selection argument for a tool's chooser: a preset word or an expression."""
    if tool.selection == "expression":
        return {"expression": tool.expression}
    return None if tool.selection == "all" else tool.selection


CLASSES = (LightscopeTool,)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Object.lightscope = bpy.props.PointerProperty(type=LightscopeTool)


def unregister():
    del bpy.types.Object.lightscope
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
