# Owns Send scene: the scene exported with Blender's own glTF exporter (lights, cameras,
# materials; renderable objects only, so results stay home), uploaded on the request thread
# with progress in the status bar, and a session opened at the active camera's view with its
# Watch stream; on success the tool Empties are added to the session.
import os
import re
import shutil
import tempfile
import time

import bpy

from . import camera, dependencies, live_edits, preferences, results_collection, tools
from .link import LINK


def export_glb(scene, folder):
    path = os.path.join(folder, (re.sub(r"[^A-Za-z0-9_.-]+", "_", scene.name) or "scene")
                        + ".glb")
    bpy.ops.export_scene.gltf(filepath=path, export_format="GLB", export_yup=True,
                              export_apply=True, export_lights=True, export_cameras=True,
                              use_renderable=True, convert_lighting_mode="SPEC")
    return path


def send_scene(context):
    """Main thread: exports now and queues the upload and session; returns at once."""
    prefs = preferences.get(context)
    client = LINK.connect(prefs.address, prefs.token)
    LINK.stop_session()
    results_collection.clear()
    scene = context.scene
    width, height = camera.image_size(scene, prefs.max_size)
    view = camera.view_of(scene.camera, width, height)
    folder = tempfile.mkdtemp(prefix="lightscope-blender-")
    path = export_glb(scene, folder)
    sent = live_edits.snapshot(scene, view)
    photons = prefs.photons
    lc = dependencies.client_module()
    LINK.send_started = time.monotonic()
    LINK.stats.first_image_s = None
    LINK.state, LINK.message = "Uploading", ""
    LINK.upload_fraction = 0.0
    context.window_manager.progress_begin(0.0, 100.0)

    def job():
        try:
            info = client.upload(
                [path], progress=lambda got, total: setattr(LINK, "upload_fraction", got / total))
        finally:
            shutil.rmtree(folder, ignore_errors=True)
        LINK.upload_fraction = 1.0
        session = client.create_session(
            info.scene_id, camera=lc.camera(**view) if view else None, width=width,
            height=height, photons_per_iteration=photons)
        return info, session, LINK.start_watch(client, session.session_id, width, height)

    def done(result):
        info, session, pump = result
        LINK.scene, LINK.session_id, LINK.pump = info, session.session_id, pump
        LINK.size = (width, height)
        LINK.objects = {o.name: o.id for o in info.objects}
        LINK.materials = {m.name: m.id for m in info.materials}
        LINK.lights = {light.name: light.id for light in info.lights}
        LINK.sent = sent
        LINK.edit_base_version = session.scene_version
        LINK.state = "Rendering"
        live_edits.compare_everything()  # what changed while the scene was uploading
        LINK.message = "; ".join(info.warnings)
        if view is None:
            LINK.message = ("no perspective camera: the server frames the scene. "
                            + LINK.message).strip()
        tools.sync(scene)

    def failed(error):
        LINK.upload_fraction = 1.0  # ends the progress bar
        LINK.report_error(error)

    LINK.submit(job, done, failed)
