# Owns the tools as Blender objects: the definition an Empty tagged as a probe, volume box or
# particle emitter stands for (in the server's axes), and keeping the session's tools in step
# with them (add, update, remove with its results) through the request thread. Probes change by
# UpdateProbe; volumes and emitters have no update call, so a changed one is removed and added.
import dataclasses

from mathutils import Vector

from . import axes, results_collection
from .link import LINK
from .properties import selection_of


@dataclasses.dataclass
class ToolState:
    kind: str            # "probe", "volume", "emitter"
    definition: dict     # the client call's arguments last sent
    tool_id: int = None  # None while the add is in flight or after it failed
    pending: bool = True


def definition(obj):
    """(kind, client arguments) of a tool Empty, or None when the object is not a tool."""
    tool = getattr(obj, "lightscope", None)
    if obj.type != "EMPTY" or tool is None or tool.kind == "NONE":
        return None
    m = obj.matrix_world
    rotation = m.to_3x3().normalized()
    scale = [abs(s) for s in m.to_scale()]
    size = obj.empty_display_size
    args = dict(centre=axes.to_gltf(m.translation), selection=selection_of(tool))
    if tool.kind == "PROBE":
        args["radius"] = size * max(scale)
        if obj.empty_display_type == "CIRCLE":  # drawn in the local XZ plane
            normal = (rotation @ Vector((0.0, 1.0, 0.0))).normalized()
            args.update(normal=axes.to_gltf(normal), side=tool.side)
        return "probe", args
    if tool.kind == "VOLUME":
        args.update(half_extent=tuple(size * s for s in scale),
                    axis_x=axes.to_gltf(rotation @ Vector((1.0, 0.0, 0.0))),
                    axis_y=axes.to_gltf(rotation @ Vector((0.0, 1.0, 0.0))),
                    resolution=tool.resolution, density=tool.density)
        return "volume", args
    args["radius"] = size * max(scale)
    return "emitter", args


def _add(client, session_id, kind, args):
    return getattr(client, "add_" + kind)(session_id, **args).tool_id


def sync(scene):
    """Main thread: sends what changed among the scene's tool Empties since the last call."""
    if not LINK.live:
        return
    client, sid = LINK.client, LINK.session_id
    wanted = {}
    for obj in scene.objects:
        d = definition(obj)
        if d is not None:
            wanted[obj.name] = d
    for name in [n for n in LINK.tools if n not in wanted]:
        state = LINK.tools.pop(name)
        for obj in results_collection.objects_of(name):
            results_collection.remove_object(obj)
        if state.tool_id is not None:
            tool_id = state.tool_id
            LINK.submit(lambda: client.remove_tool(sid, tool_id))
    for name, (kind, args) in wanted.items():
        state = LINK.tools.get(name)
        if state is not None and (state.pending or (state.kind, state.definition) == (kind, args)):
            continue
        old = state.tool_id if state is not None and state.kind == kind else None
        if state is not None and state.kind != kind and state.tool_id is not None:
            stale = state.tool_id
            LINK.submit(lambda: client.remove_tool(sid, stale))
        new_state = ToolState(kind, args)
        LINK.tools[name] = new_state

        def job(kind=kind, args=args, old=old):
            if old is not None and kind == "probe":
                return client.update_probe(sid, old, **args).tool_id
            if old is not None:
                client.remove_tool(sid, old)
            return _add(client, sid, kind, args)

        def done(tool_id, state=new_state):
            state.tool_id, state.pending = tool_id, False
            LINK.report_success()

        def failed(error, state=new_state, kept=old if kind == "probe" else None):
            state.tool_id, state.pending = kept, False  # a refused UpdateProbe keeps the old
            LINK.report_error(error)

        LINK.submit(job, done, failed)


def name_of(tool_id):
    """The Empty of a server tool id, or None (a tool just removed or not yet added)."""
    for name, state in LINK.tools.items():
        if state.tool_id == tool_id:
            return name
    return None
