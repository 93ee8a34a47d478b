# Owns the tools as Blender objects: the definition an Empty tagged as a probe, volume box or
# particle emitter stands for (in the server's axes), and keeping the session's tools in step
# with them (add, update, remove with its results) through the request thread: every tool Empty
# when a session opens, then only the Empties a depsgraph update named. A changed tool keeps its
# server id (UpdateProbe, UpdateVolume, UpdateEmitter); one that changed kind is removed and added.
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


def is_tool(obj):
    """Whether an object is a tool Empty (cheap: the depsgraph handler asks it per update)."""
    tool = getattr(obj, "lightscope", None)
    return obj.type == "EMPTY" and tool is not None and tool.kind != "NONE"


def definition(obj):
    """(kind, client arguments) of a tool Empty, or None when the object is not a tool."""
    if not is_tool(obj):
        return None
    tool = obj.lightscope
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


def sync(scene, names=None):
    """Main thread: sends what changed among the tool Empties of `names` (objects a depsgraph
    update named; None: every object of the scene) and removes the tools whose Empty left the
    scene (deleted, unlinked or renamed). Returns the names to look at again: tools whose last
    call is still in flight, so that a change made meanwhile is sent once it is answered."""
    if not LINK.live:
        return set()
    client, sid = LINK.client, LINK.session_id
    objects = scene.objects
    if names is None:
        found = {obj.name: obj for obj in objects}
    else:
        found = {name: objects.get(name) for name in names}
    for name in [n for n in LINK.tools if n not in found and objects.get(n) is None]:
        _remove(client, sid, name)
    again = set()
    for name, obj in found.items():
        wanted = definition(obj) if obj is not None else None
        state = LINK.tools.get(name)
        if wanted is None:
            if state is not None:
                _remove(client, sid, name)
            continue
        kind, args = wanted
        if state is not None and state.pending:
            again.add(name)
            continue
        if state is not None and (state.kind, state.definition) == (kind, args):
            continue
        old = state.tool_id if state is not None and state.kind == kind else None
        if state is not None and state.kind != kind and state.tool_id is not None:
            _remove_on_server(client, sid, state.tool_id)
        new_state = ToolState(kind, args)
        LINK.tools[name] = new_state

        def job(kind=kind, args=args, old=old):
            if old is not None:
                return getattr(client, "update_" + kind)(sid, old, **args).tool_id
            return getattr(client, "add_" + kind)(sid, **args).tool_id

        def done(tool_id, state=new_state):
            state.tool_id, state.pending = tool_id, False
            LINK.report_success()

        def failed(error, state=new_state, kept=old):
            state.tool_id, state.pending = kept, False  # a refused update keeps the old
            LINK.report_error(error)

        LINK.submit(job, done, failed)
    return again


def _remove(client, sid, name):
    """A tool whose Empty is gone or no longer a tool: its results and its server tool."""
    state = LINK.tools.pop(name)
    for obj in results_collection.objects_of(name):
        results_collection.remove_object(obj)
    if state.tool_id is not None:
        _remove_on_server(client, sid, state.tool_id)


def _remove_on_server(client, sid, tool_id):
    """RemoveTool on the request thread (a function of its own, so that each queued call keeps
    its own tool id: a closure in sync's loop would see the loop's last one)."""
    LINK.submit(lambda: client.remove_tool(sid, tool_id))


def name_of(tool_id):
    """The Empty of a server tool id, or None (a tool just removed or not yet added)."""
    for name, state in LINK.tools.items():
        if state.tool_id == tool_id:
            return name
    return None
