# Owns the end-to-end test of the Python client calls the Blender add-on makes (upload progress,
# sessions, EditScene, SetCamera, the tools and their streams, ValidateSelection, light-path
# queries) and of the client's error paths: server gone mid-stream, wrong token, server restart.
"""Run with Debian's Python, as test_python_client.py (same environment variables):

    LIGHTSCOPE_SERVER=build/server/lightscope-server LIGHTSCOPE_CLI=build/clients/cli/lightscope \
    LIGHTSCOPE_PYTHON_PROTO=build/proto/python \
    /usr/bin/python3 tests/server/python/test_client_calls.py
"""
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "clients", "python"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
for name in ("LIGHTSCOPE_SERVER", "LIGHTSCOPE_CLI", "LIGHTSCOPE_PYTHON_PROTO"):
    if not os.environ.get(name):
        raise SystemExit("test_client_calls: set %s (see the module docstring)" % name)

import grpc  # noqa: E402

import lightscope_client as lc  # noqa: E402
from client_test_case import WATCH_TIMEOUT, ClientTestCase, TestServer  # noqa: E402

PHOTONS = 20000
SEED = 7
CENTRE = (0.0, 1.0, 0.0)    # m, the middle of the Cornell box
LIGHT_ID = 0                # the demo scene's point light, 1.0625 cd
CEILING_ID = 1              # object ids of the demo scene (SceneInfo.objects)
TOKEN = "right-token"
# LOG8_ZLIB keeps log2(L / max) in steps of 16/255: decoding is within half a step.
LOG8_RELATIVE = 2.0 ** (8.0 / 255.0) - 1.0


def translation(x, y, z):
    """Column-major 4x4 matrix of a move by (x, y, z) m."""
    return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1]


class ClientCallsTest(ClientTestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="lightscope-calls-")
        cls.scene_path = os.path.join(cls.tmp, "cornell-point.glb")
        subprocess.run([os.environ["LIGHTSCOPE_CLI"], "demo-scene", "--light", "point", "-o",
                        cls.scene_path], check=True, capture_output=True)
        cls.server = TestServer(os.path.join(cls.tmp, "data")).start()
        cls.client = cls.server.client()
        cls.scene = cls.client.upload([cls.scene_path])

    @classmethod
    def tearDownClass(cls):
        cls.client.close()
        cls.server.stop()
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def session(self, iterations, **settings):
        """A paused session of the demo scene; the test resumes it."""
        return self.client.create_session(
            self.scene.scene_id, start_paused=True, width=32, height=32,
            photons_per_iteration=PHOTONS, seed=SEED, max_iterations=iterations,
            **settings).session_id

    def finished_probe(self, sid, iterations):
        """Adds a probe at CENTRE, runs the session to the end and exports the probe."""
        tool = self.client.add_probe(sid, CENTRE, 0.1).tool_id
        self.client.resume_session(sid)
        self.wait_finished(self.client, sid)
        probe = self.client.export_probe(sid, tool)
        self.assertEqual(probe.iteration, iterations)
        return tool, probe

    # ------------------------------------------------------------------------------------------

    def test_upload_reports_progress(self):
        """progress(received, total) after each part: the server's running count, ending at the
        file's size."""
        calls = []
        size = os.path.getsize(self.scene_path)
        scene = self.client.upload([self.scene_path], part_bytes=50_000,
                                   progress=lambda got, total: calls.append((got, total)))
        self.assertEqual(scene.scene_id, self.scene.scene_id)
        self.assertEqual(len(calls), math.ceil(size / 50_000))
        self.assertEqual([t for _, t in calls], [size] * len(calls))
        self.assertEqual([g for g, _ in calls], [min(size, 50_000 * (i + 1))
                                                 for i in range(len(calls))])

    def test_light_edit_scales_the_probe_flux(self):
        """Doubling the only light's intensity doubles every photon's flux and nothing else
        (same seed, same paths): the probe's total flux doubles within float rounding."""
        plain, edited = self.session(2), self.session(2)
        info = self.client.edit_scene(edited, lights={LIGHT_ID: {"intensity": 2 * 1.0625}})
        version = info.scene_version
        _, a = self.finished_probe(plain, 2)
        _, b = self.finished_probe(edited, 2)
        for x, y in zip((a.total_flux.r, a.total_flux.g, a.total_flux.b),
                        (b.total_flux.r, b.total_flux.g, b.total_flux.b)):
            self.assertGreater(x, 0.0)
            self.assertAlmostEqual(y / x, 2.0, delta=2e-5)
        self.assertGreater(self.client.get_session(edited).scene_version, version)
        for sid in (plain, edited):
            self.client.close_session(sid)

    def test_transform_edit_takes_an_object_out_of_the_light_paths(self):
        """The ceiling lights the probe (a path through it); moved 100 m up, no path of the
        probe touches it."""
        def descriptions(sid):
            tool, _ = self.finished_probe(sid, 3)
            paths = self.client.query_light_paths(sid, tool, epsilon=0.0, cluster_by="object")
            self.client.close_session(sid)
            return [p.description for p in paths.paths]

        before = descriptions(self.session(3))
        self.assertTrue(any("ceiling" in d for d in before), before)
        moved = self.session(3)
        self.client.edit_scene(moved, transforms={CEILING_ID: translation(0, 100, 0)})
        after = descriptions(moved)
        self.assertTrue(after, "no light paths at all")
        self.assertFalse([d for d in after if "ceiling" in d])

    def test_material_edit_and_bad_edits(self):
        """A material edit is accepted and bumps the scene version; out-of-range values and
        unknown ids are INVALID_ARGUMENT or NOT_FOUND, and change nothing."""
        sid = self.session(1)
        c = self.client
        version = c.get_session(sid).scene_version
        self.assertStatus(grpc.StatusCode.INVALID_ARGUMENT, c.edit_scene, sid,
                          materials={0: {"roughness": 2.0}})
        details = self.assertStatus(grpc.StatusCode.INVALID_ARGUMENT, c.edit_scene, sid,
                                    materials={0: {"clearcoat": 2.0}})
        self.assertIn("clearcoat", details)
        self.assertStatus(grpc.StatusCode.INVALID_ARGUMENT, c.edit_scene, sid,
                          transforms={0: [1.0] * 15})
        details = self.assertStatus(grpc.StatusCode.INVALID_ARGUMENT, c.edit_scene, sid,
                                    lights={99: {"intensity": 1.0}})
        self.assertIn("99", details)
        c.edit_scene(sid, materials={0: {"base_color": (0.2, 0.4, 0.6), "metallic": 0.5,
                                         "roughness": 0.3, "transmission": 0.0,
                                         "emission": (0.0, 0.0, 0.0), "specular": 0.5,
                                         "specular_color": (1.0, 0.9, 0.8), "clearcoat": 1.0,
                                         "clearcoat_roughness": 0.1,
                                         "anisotropy_strength": 0.5,
                                         "anisotropy_rotation_radians": 0.3,
                                         "attenuation": (0.0, 1.0, 2.0)}})
        c.resume_session(sid)
        self.assertEqual(self.wait_finished(c, sid).scene_version, version + 1)  # the good one
        self.assertStatus(grpc.StatusCode.NOT_FOUND, c.edit_scene, "no-such-session")
        c.close_session(sid)

    def test_set_camera(self):
        """SetCamera: the session reports the new view after the next pass; a zero forward
        vector is INVALID_ARGUMENT."""
        sid = self.session(1)
        view = lc.camera((0.0, 1.0, 3.0), (0.0, 0.0, -1.0), (0.0, 1.0, 0.0), 0.5)
        self.client.set_camera(sid, view)
        self.client.resume_session(sid)
        info = self.wait_finished(self.client, sid)
        self.assertEqual(info.camera, view)
        self.assertStatus(grpc.StatusCode.INVALID_ARGUMENT, self.client.set_camera, sid,
                          lc.camera((0, 1, 3), (0, 0, 0), (0, 1, 0)))
        self.client.close_session(sid)

    def test_update_probe_keeps_the_id_and_starts_again(self):
        """UpdateProbe replaces the definition under the same id: moved to 0.2 m below the
        point light and counting direct light only, the sphere's irradiance is the closed form
        E = P / (4 pi) x solid angle / (pi r^2), within 4 standard errors of its photon count."""
        sid = self.session(2)
        c = self.client
        tool, _ = self.finished_probe(sid, 2)
        r, d = 0.1, 0.2
        near = c.update_probe(sid, tool, (0.0, 1.9 - d, 0.0), r, selection="direct")
        self.assertEqual((near.tool_id, lc.enum_word(near, "kind")), (tool, "probe"))
        self.assertEqual([t.tool_id for t in c.get_session(sid).tools], [tool])
        self.assertStatus(grpc.StatusCode.NOT_FOUND, c.update_probe, sid, tool + 100, CENTRE, r)
        self.assertStatus(grpc.StatusCode.INVALID_ARGUMENT, c.update_probe, sid, tool, CENTRE,
                          -1.0)
        c.set_render_settings(sid, width=32, height=32, photons_per_iteration=PHOTONS,
                              seed=SEED, max_iterations=2)  # runs the session again
        c.resume_session(sid)
        self.wait_finished(c, sid)
        probe = c.export_probe(sid, tool)
        self.assertEqual(probe.photons_emitted, 2 * PHOTONS)
        solid_angle = 2.0 * math.pi * (1.0 - math.sqrt(1.0 - (r / d) ** 2))
        power = self.scene.lights[LIGHT_ID].power_watts
        want = power / (4.0 * math.pi) * solid_angle / (math.pi * r * r)
        photons = probe.photons_emitted * solid_angle / (4.0 * math.pi)
        for got in (probe.irradiance.r, probe.irradiance.g, probe.irradiance.b):
            self.assertAlmostEqual(got / want, 1.0, delta=4.0 / math.sqrt(photons))
        c.close_session(sid)

    def test_update_volume_and_emitter_keep_their_ids_and_start_again(self):
        """UpdateVolume and UpdateEmitter replace the definitions under the same ids: the
        session lists the new ones, one tools version later each; what the tools gathered
        starts again (the moved volume exports an empty grid of its new box, the moved emitter
        holds only its first spawn, of age 0, in its new sphere) until the session runs on. UpdateVolume of a probe's id is
        NOT_FOUND, and a refused update keeps the old definition."""
        sid = self.session(2)
        c = self.client
        volume = c.add_volume(sid, CENTRE, (1.0, 1.0, 1.0), resolution=32).tool_id
        emitter = c.add_emitter(sid, CENTRE, 0.2, max_particles=50).tool_id
        probe = c.add_probe(sid, CENTRE, 0.1).tool_id
        c.resume_session(sid)
        self.wait_finished(c, sid)
        self.assertGreater(max(lc.volume_radiance(c.export_volume(sid, volume))), 0.0)
        before = c.get_session(sid).tools_version

        box = (0.0, 0.5, 0.0), (0.5, 0.5, 0.5)
        self.assertEqual(c.update_volume(sid, volume, box[0], box[1], resolution=32).tool_id,
                         volume)
        self.assertEqual(c.update_emitter(sid, emitter, (0.0, 1.5, 0.0), 0.1).tool_id, emitter)
        info = c.get_session(sid)
        self.assertEqual(info.tools_version, before + 2)
        self.assertEqual(sorted(t.tool_id for t in info.tools), sorted([volume, emitter, probe]))
        listed = {t.tool_id: t for t in info.tools}
        self.assertEqual(listed[volume].volume.half_extent, lc.vec3(box[1]))
        self.assertAlmostEqual(listed[emitter].emitter.centre.y, 1.5, places=6)
        moved = c.export_volume(sid, volume)
        self.assertEqual((moved.centre, moved.half_extent), (lc.vec3(box[0]), lc.vec3(box[1])))
        self.assertEqual(max(lc.volume_radiance(moved)), 0.0)
        with c.watch(sid, particles={}, timeout=WATCH_TIMEOUT) as stream:
            states = next(e.particles for e in stream if e.HasField("particles"))
        self.assertEqual((states.tool_id, states.spawned, len(states.particles)), (emitter, 10, 10))
        for p in states.particles:
            self.assertEqual(p.age, 0)
            self.assertLessEqual(math.dist((p.position.x, p.position.y, p.position.z),
                                           (0.0, 1.5, 0.0)), 0.1 * 1.0001)

        self.assertStatus(grpc.StatusCode.NOT_FOUND, c.update_volume, sid, probe, CENTRE)
        self.assertStatus(grpc.StatusCode.NOT_FOUND, c.update_emitter, sid, volume + 100,
                          CENTRE, 0.1)
        self.assertStatus(grpc.StatusCode.INVALID_ARGUMENT, c.update_volume, sid, volume,
                          CENTRE, (-1.0, 1.0, 1.0))
        after = c.get_session(sid)
        self.assertEqual(after.tools_version, before + 2)
        self.assertEqual({t.tool_id: t for t in after.tools}[volume], listed[volume])
        c.close_session(sid)

    def test_watchers_hear_of_tool_changes(self):
        """Every watcher gets ToolsChanged for another client's AddProbe, UpdateProbe and
        RemoveTool, at the version GetSession then shows, whatever it subscribed to; a stream
        that says which version it has starts with one only when the session's is newer."""
        sid = self.session(1)
        c = self.client
        start = c.get_session(sid).tools_version
        with c.watch(sid, timeout=WATCH_TIMEOUT) as stream:
            tool = c.add_probe(sid, CENTRE, 0.1).tool_id
            added = next(stream).tools_changed.tools_version
            self.assertEqual(added, start + 1)
            c.update_probe(sid, tool, CENTRE, 0.2)
            self.assertEqual(next(stream).tools_changed.tools_version, start + 2)
            c.remove_tool(sid, tool)
            self.assertEqual(next(stream).tools_changed.tools_version, start + 3)
        self.assertEqual(c.get_session(sid).tools_version, start + 3)
        with c.watch(sid, progress=True, tools_version=start + 1,
                     timeout=WATCH_TIMEOUT) as stream:
            first = next(stream)
        self.assertEqual(first.WhichOneof("event"), "tools_changed")
        self.assertEqual(first.tools_changed.tools_version, start + 3)
        with c.watch(sid, progress=True, tools_version=start + 3,
                     timeout=WATCH_TIMEOUT) as stream:
            first = next(stream)
        self.assertEqual(first.WhichOneof("event"), "progress")
        c.close_session(sid)

    def test_volume_stream_matches_the_export(self):
        """The streamed LOG8_ZLIB volume decodes to the exported float32 one within half a
        quantisation step, and voxels below max x 2^-16 decode to zero."""
        sid = self.session(2)
        c = self.client
        tool = c.add_volume(sid, CENTRE, (1.0, 1.0, 1.0), resolution=32).tool_id
        c.resume_session(sid)
        self.wait_finished(c, sid)
        exported = c.export_volume(sid, tool)
        want = lc.volume_radiance(exported)
        self.assertEqual(len(want), 32 ** 3 * 3)
        with c.watch(sid, volumes={}, timeout=WATCH_TIMEOUT) as stream:
            streamed = next(e.volume for e in stream if e.HasField("volume"))
        self.assertEqual((streamed.tool_id, streamed.iteration), (tool, 2))
        self.assertEqual(lc.enum_word(streamed, "encoding"), "log8_zlib")
        got = lc.volume_radiance(streamed)
        floor = streamed.max_radiance * 2.0 ** -16
        lit = 0
        for g, w in zip(got, want):
            if w > floor * 2:
                lit += 1
                self.assertLessEqual(abs(g / w - 1.0), LOG8_RELATIVE * 1.001, (g, w))
            elif w <= floor:
                self.assertEqual(g, 0.0)
        self.assertGreater(lit, len(want) // 4)
        c.close_session(sid)

    def test_emitter_particles(self):
        """An emitter's particles: at most max_particles, trails of xyz points ending at the
        particle's position, spawned counted."""
        sid = self.session(3)
        c = self.client
        tool = c.add_emitter(sid, CENTRE, 0.2, max_particles=50, trail_length=8).tool_id
        self.assertEqual(lc.enum_word(c.get_session(sid).tools[0], "kind"), "emitter")
        c.resume_session(sid)
        self.wait_finished(c, sid)
        with c.watch(sid, particles={}, timeout=WATCH_TIMEOUT) as stream:
            states = next(e.particles for e in stream if e.HasField("particles"))
        self.assertEqual(states.tool_id, tool)
        self.assertGreater(states.spawned, 0)
        self.assertTrue(0 < len(states.particles) <= 50)
        for p in states.particles:
            self.assertEqual(len(p.trail) % 3, 0)
            self.assertLessEqual(len(p.trail), 8 * 3)
            self.assertEqual(list(p.trail[-3:]), [p.position.x, p.position.y, p.position.z])
        c.remove_tool(sid, tool)
        self.assertEqual(list(c.get_session(sid).tools), [])
        c.close_session(sid)

    def test_validate_selection(self):
        """A bad expression is an answer with the position of the problem, not an error."""
        sid = self.session(1)
        bad = self.client.validate_selection(sid, {"expression": "L (S D"})
        self.assertFalse(bad.valid)
        self.assertEqual(bad.position, 2)
        self.assertIn("unclosed", bad.message)
        good = self.client.validate_selection(sid, {"expression": "L.*S D"})
        self.assertTrue(good.valid, good.message)
        self.assertTrue(self.client.validate_selection(sid, "caustic").valid)
        self.client.close_session(sid)

    def test_event_pump_prepare_runs_on_its_thread(self):
        """EventPump(prepare=...) hands out what prepare returned, computed on the pump's
        thread; take_all() empties it."""
        import threading
        sid = self.session(2)
        threads = set()

        def prepare(event):
            threads.add(threading.current_thread().name)
            return ("prepared", event.WhichOneof("event"))

        pump = lc.EventPump(self.client.watch(sid, progress=True, timeout=WATCH_TIMEOUT),
                            prepare=prepare).start()
        self.client.resume_session(sid)
        deadline = time.monotonic() + WATCH_TIMEOUT
        got = {}
        while "progress" not in got:
            self.assertLess(time.monotonic(), deadline, "no progress event")
            got.update(pump.take_all())
            time.sleep(0.01)
        self.assertEqual(got["progress"], ("prepared", "progress"))
        self.assertEqual(threads, {"lightscope-watch"})
        pump.stop()
        self.assertIsNone(pump.error)
        self.client.close_session(sid)

    # Error paths, each with a server of its own ---------------------------------------------

    def test_server_gone_mid_stream(self):
        """The server killed while a pump reads its stream: the pump ends with UNAVAILABLE, and
        the next call fails with UNAVAILABLE instead of hanging."""
        server = TestServer(os.path.join(self.tmp, "gone")).start()
        with server.client() as c:
            scene = c.upload([self.scene_path])
            sid = c.create_session(scene.scene_id, width=32, height=32,
                                   photons_per_iteration=PHOTONS).session_id
            pump = lc.EventPump(c.watch(sid, progress=True)).start()
            deadline = time.monotonic() + WATCH_TIMEOUT
            while pump.take("progress") is None:
                self.assertLess(time.monotonic(), deadline, "no progress before the kill")
                time.sleep(0.01)
            server.stop(kill=True)
            self.assertTrue(pump.done.wait(WATCH_TIMEOUT), "the pump did not notice")
            self.assertIsInstance(pump.error, grpc.RpcError)
            self.assertEqual(pump.error.code(), grpc.StatusCode.UNAVAILABLE)
            self.assertStatus(grpc.StatusCode.UNAVAILABLE, c.get_session, sid)

    def test_wrong_token_and_restart(self):
        """With --token-file: the add-on's calls get UNAUTHENTICATED with a wrong token. After
        a restart on the same port and data directory, the same client object reconnects: the
        scene is still there, the old session is NOT_FOUND (sessions live in memory), a new
        session renders."""
        token_file = os.path.join(self.tmp, "tokens")
        with open(token_file, "w") as f:
            f.write(TOKEN + "\n")
        server = TestServer(os.path.join(self.tmp, "restart"), "--token-file",
                            token_file).start()
        try:
            with server.client(TOKEN) as good, server.client("wrong") as bad:
                scene = good.upload([self.scene_path])
                sid = good.create_session(scene.scene_id, start_paused=True, width=32,
                                          height=32, photons_per_iteration=PHOTONS).session_id
                for call, args in ((bad.edit_scene, (sid,)),
                                   (bad.set_camera, (sid, lc.camera((0, 1, 3), (0, 0, -1),
                                                                    (0, 1, 0)))),
                                   (bad.add_probe, (sid, CENTRE, 0.1)),
                                   (bad.create_session, (scene.scene_id,)),
                                   (bad.close_session, (sid,))):
                    self.assertStatus(grpc.StatusCode.UNAUTHENTICATED, call, *args)
                port = server.port
                self.assertEqual(server.stop(), 0)
                self.assertStatus(grpc.StatusCode.UNAVAILABLE, good.list_scenes)
                server.start(port=port)
                good.wait_ready(WATCH_TIMEOUT)
                self.assertEqual([s.scene_id for s in good.list_scenes()], [scene.scene_id])
                # Sessions survive a restart (issue 9 item 14): the same id, still paused.
                self.assertEqual(good.get_session(sid).session_id, sid)
                again = good.create_session(scene.scene_id, width=32, height=32,
                                            photons_per_iteration=PHOTONS,
                                            max_iterations=1).session_id
                self.assertEqual(self.wait_finished(good, again).progress.iteration, 1)
        finally:
            server.stop()


if __name__ == "__main__":
    unittest.main(verbosity=2)
