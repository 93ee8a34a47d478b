# Owns the add-on's timer callback on Blender's main thread, the only place that turns network
# results into Blender data: it delivers finished requests, copies the stream's newest decoded
# events into images, curves and meshes, shows upload progress, and flushes live edits. It
# records how long each tick that applied an update took (LINK.stats).
import time

import bpy

from . import live_edits, results_curves, results_images, results_plot, results_volume, tools
from .link import LINK

INTERVAL = 0.05  # s between ticks


def _apply(scene, decoded):
    kind = decoded.kind
    if kind == "frame":
        width, height, rgba = decoded.data
        results_images.show_image(results_images.RENDER_IMAGE, width, height, rgba)
        if LINK.stats.first_image_s is None and LINK.send_started is not None:
            LINK.stats.first_image_s = time.monotonic() - LINK.send_started
        return
    if kind == "error":
        LINK.message = "server: " + decoded.data.message
        return
    if kind not in ("light_paths", "probe", "particles", "volume"):
        return  # progress, scene_changed: read by the panel through the pump's stamps
    name = tools.name_of(decoded.tool_id)
    state = LINK.tools.get(name)
    if state is None:
        return  # a tool removed, or re-added under a new id, since the server sent this
    if kind == "light_paths":
        results_curves.show_light_paths(scene, name, state.definition["radius"], decoded.data)
        LINK.paths[name] = [(p.description, p.share) for p in decoded.data]
        LINK.paths_version[name] = decoded.scene_version
    elif kind == "probe":
        result = decoded.data
        LINK.probe_readouts[name] = result.illuminance_lux
        if result.cube_map is not None:
            results_images.show_image(name + " cube map", *result.cube_map)
        if result.plot is not None:
            results_plot.show_plot(scene, name, *result.plot)
    elif kind == "particles":
        results_curves.show_trails(scene, name, decoded.data)
    else:
        results_volume.show_volume(scene, name, decoded.data)


def tick():
    """One timer callback; returns the seconds until the next (bpy.app.timers' contract)."""
    start, start_cpu = time.perf_counter(), time.thread_time()
    scene = bpy.context.scene
    applied = 0
    if LINK.worker is not None:
        LINK.worker.deliver()
    if LINK.upload_fraction is not None:
        _show_upload_progress(LINK.upload_fraction)
    pump = LINK.pump
    if pump is not None:
        for decoded in pump.take_all().values():
            _apply(scene, decoded)
            applied += 1
        if pump.done.is_set() and LINK.state == "Rendering":
            LINK.state = "Stream ended"
            if pump.error is not None:
                LINK.report_error(pump.error)
    live_edits.flush(scene)
    if applied:
        LINK.stats.update_ms.append((time.perf_counter() - start) * 1000.0)
        LINK.stats.update_cpu_ms.append((time.thread_time() - start_cpu) * 1000.0)
    return INTERVAL


def _show_upload_progress(fraction):
    wm = bpy.context.window_manager
    workspace = getattr(bpy.context, "workspace", None)
    if fraction >= 1.0:
        LINK.upload_fraction = None
        wm.progress_end()
        if workspace is not None:
            workspace.status_text_set(None)
        return
    wm.progress_update(fraction * 100.0)
    if workspace is not None:
        workspace.status_text_set("Lightscope: uploading scene %.0f %%" % (fraction * 100.0))
