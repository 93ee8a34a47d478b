# Owns the Lightscope add-on's registration: bl_info, the classes, the depsgraph handler, the
# main-thread timer, and cancelling every stream when the add-on is disabled or Blender exits.
"""Lightscope for Blender: inspect the light of this scene on a Lightscope render server.

The network work is the Python client's (lightscope_client, bundled under vendor/ by
make_zip.py); this add-on maps it to Blender data. Streams and calls run on worker threads;
Blender data is touched only by the timer in main_loop.py.
"""

bl_info = {
    "name": "Lightscope",
    "author": "Lightscope",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "3D View > Sidebar > Lightscope",
    "description": "Inspect light transport (probes, light paths, volumes, particles) of this "
                   "scene on a Lightscope render server",
    "category": "Render",
}

import atexit  # noqa: E402

import bpy  # noqa: E402

from . import live_edits, main_loop, operators, panel, preferences, properties  # noqa: E402
from .link import LINK  # noqa: E402

CLASSES = (preferences.LightscopePreferences,) + operators.CLASSES + panel.CLASSES


@bpy.app.handlers.persistent
def _on_load(_):
    LINK.stop_session()  # another .blend: its objects are not the session's


def register():
    properties.register()
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.app.handlers.depsgraph_update_post.append(live_edits.on_depsgraph_update)
    bpy.app.handlers.load_pre.append(_on_load)
    bpy.app.timers.register(main_loop.tick, persistent=True)
    atexit.register(LINK.shutdown)


def unregister():
    LINK.shutdown()
    atexit.unregister(LINK.shutdown)
    if bpy.app.timers.is_registered(main_loop.tick):
        bpy.app.timers.unregister(main_loop.tick)
    for handlers, fn in ((bpy.app.handlers.depsgraph_update_post, live_edits.on_depsgraph_update),
                         (bpy.app.handlers.load_pre, _on_load)):
        if fn in handlers:
            handlers.remove(fn)
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
    properties.unregister()
