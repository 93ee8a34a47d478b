# Owns the end-to-end test of the Python client (clients/python/lightscope_client) against the real
# lightscope-server: frame and probe parity with the engine run directly by the CLI, the status
# codes of bad input, bearer tokens, upload limits and resumption, and scenes kept across restarts.
"""Run with Debian's Python (it has grpcio and protobuf):

    LIGHTSCOPE_SERVER=build-rel/server/lightscope-server \
    LIGHTSCOPE_CLI=build-rel/clients/cli/lightscope \
    LIGHTSCOPE_PYTHON_PROTO=build-rel/proto/python \
    /usr/bin/python3 tests/server/python/test_python_client.py

Needs oiiotool (openimageio-tools) to read the CLI's EXR files.
"""

import json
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


def _required_env(name):
    value = os.environ.get(name)
    if not value:
        raise SystemExit("test_python_client: set %s (see the module docstring)" % name)
    return os.path.abspath(value)


os.environ["LIGHTSCOPE_SERVER"] = _required_env("LIGHTSCOPE_SERVER")
CLI = _required_env("LIGHTSCOPE_CLI")
os.environ["LIGHTSCOPE_PYTHON_PROTO"] = _required_env("LIGHTSCOPE_PYTHON_PROTO")
OIIOTOOL = shutil.which("oiiotool")
if OIIOTOOL is None:
    raise SystemExit("test_python_client: oiiotool not found (Debian package openimageio-tools)")

import grpc  # noqa: E402  (after the checks, so that a missing setup reads clearly)

import lightscope_client as lc  # noqa: E402
from client_test_case import CALL_TIMEOUT, WATCH_TIMEOUT, ClientTestCase  # noqa: E402
from client_test_case import TestServer as ServerProcess  # noqa: E402

# The render and probe both runs use: small, so the whole file takes seconds.
WIDTH, HEIGHT = 64, 64
ITERATIONS = 4
PHOTONS = 20000
SEED = 7
PROBE_CENTRE = (0.0, 1.0, 0.0)  # m, the middle of the Cornell box
PROBE_RADIUS = 0.1              # m
PROBE_RESOLUTION = 8            # texels per face edge
TOKEN = "s3cret-token"


def run(*args):
    """Runs a command, failing the test with its output when it fails."""
    r = subprocess.run(list(args), capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError("%s failed (%d):\n%s%s" % (" ".join(args), r.returncode, r.stdout,
                                                         r.stderr))
    return r.stdout


def exr_values(path):
    """Every channel value of an EXR, row 0 first (oiiotool --dumpdata: 'Pixel (x, y): r g b')."""
    values = []
    for line in run(OIIOTOOL, "--dumpdata", path).splitlines():
        if line.lstrip().startswith("Pixel ("):
            values.extend(float(v) for v in line.split(":", 1)[1].split())
    return values


def exr_half_values(path, scratch):
    """The EXR's values rounded to binary16 by OpenImageIO (Imath::half, as the server's
    encoder): converting to a half EXR first makes --dumpdata's 9 decimals exact, since halves
    that differ are at least 2^-24 apart."""
    half = os.path.join(scratch, os.path.basename(path) + ".half.exr")
    run(OIIOTOOL, path, "-d", "half", "-o", half)
    return lc.to_half_precision(exr_values(half))


class FlakyClient(lc.Client):
    """A client whose connection 'drops' once: UploadPart number `fail_at` raises UNAVAILABLE
    without reaching the server, as an interrupted upload would."""

    class Dropped(grpc.RpcError):
        def code(self):
            return grpc.StatusCode.UNAVAILABLE

        def details(self):
            return "simulated network failure"

    def __init__(self, *args, fail_at, **kwargs):
        super().__init__(*args, **kwargs)
        self.fail_at = fail_at
        self.parts = 0
        self.sent_bytes = 0
        self.get_upload_calls = 0

    def upload_part(self, upload, file_index, offset, data):
        self.parts += 1
        if self.parts == self.fail_at:
            raise self.Dropped()
        self.sent_bytes += len(data)
        return super().upload_part(upload, file_index, offset, data)

    def get_upload(self, upload_id):
        self.get_upload_calls += 1
        return super().get_upload(upload_id)


class PythonClientTest(ClientTestCase):
    """One server for most tests; the auth/limits/restart test starts its own."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="lightscope-pytest-")
        cls.scene_path = os.path.join(cls.tmp, "cornell.glb")
        run(CLI, "demo-scene", "-o", cls.scene_path)
        # The engine run directly: the reference image and the reference probe.
        cls.render_exr = os.path.join(cls.tmp, "render.exr")
        run(CLI, "render", cls.scene_path, "-W", str(WIDTH), "-H", str(HEIGHT),
            "-n", str(ITERATIONS), "-p", str(PHOTONS), "-s", str(SEED), "-o", cls.render_exr)
        cls.probe_prefix = os.path.join(cls.tmp, "probe")
        cls.probe_stdout = run(CLI, "probe", cls.scene_path,
                               "--sphere", ",".join(str(v) for v in PROBE_CENTRE + (PROBE_RADIUS,)),
                               "-p", str(PHOTONS), "-s", str(SEED),
                               "--resolution", str(PROBE_RESOLUTION), "-o", cls.probe_prefix)
        with open(cls.probe_prefix + "-paths.json") as f:
            cls.probe_json = json.load(f)
        cls.server = ServerProcess(os.path.join(cls.tmp, "data")).start()
        cls.client = cls.server.client()
        cls.scene = cls.client.upload([cls.scene_path])

    @classmethod
    def tearDownClass(cls):
        cls.client.close()
        code = cls.server.stop()
        shutil.rmtree(cls.tmp, ignore_errors=True)
        if code != 0:
            raise AssertionError("lightscope-server exited with %s after SIGTERM" % code)

    def paused_session(self, iterations):
        return self.client.create_session(
            self.scene.scene_id, start_paused=True, width=WIDTH, height=HEIGHT,
            photons_per_iteration=PHOTONS, seed=SEED, max_iterations=iterations)

    # ------------------------------------------------------------------------------------------

    def test_upload_result(self):
        """The stored scene is the demo scene; the same bytes again give the same scene id."""
        self.assertEqual(len(self.scene.scene_id), 64)
        self.assertEqual(self.scene.name, "cornell.glb")
        self.assertEqual([(f.path, f.size) for f in self.scene.files],
                         [("cornell.glb", os.path.getsize(self.scene_path))])
        self.assertEqual(self.scene.triangles, 16166)  # what `lightscope render` reports
        self.assertEqual(len(self.scene.lights), 1)
        self.assertEqual(self.client.upload([self.scene_path]).scene_id, self.scene.scene_id)
        self.assertIn(self.scene.scene_id, [s.scene_id for s in self.client.list_scenes()])

    def test_upload_resumes_after_a_dropped_part(self):
        """Part 3 of 5 'fails'; upload() asks GetUpload and sends exactly the missing bytes."""
        size = os.path.getsize(self.scene_path)
        part = 100_000
        flaky = FlakyClient(self.server.address, timeout=CALL_TIMEOUT, fail_at=3)
        try:
            scene = flaky.upload([self.scene_path], part_bytes=part)
        finally:
            flaky.close()
        self.assertEqual(scene.scene_id, self.scene.scene_id)  # content address: same bytes
        self.assertEqual(flaky.get_upload_calls, 1)
        self.assertEqual(flaky.sent_bytes, size)  # nothing sent twice
        self.assertEqual(flaky.parts, math.ceil(size / part) + 1)  # + the dropped one

    def test_frames_and_probe_match_the_engine(self):
        """After ITERATIONS passes the half frame is bit-identical to the CLI render rounded to
        binary16 (tolerance 0 ulp); every probe update counts iteration x PHOTONS photons; the
        streamed half cube map is the exported float32 one rounded to binary16 (0 ulp)."""
        session = self.paused_session(ITERATIONS)
        sid = session.session_id
        self.assertEqual(session.state, lc.pb.sessions.SESSION_STATE_PAUSED)
        probe = self.client.add_probe(sid, PROBE_CENTRE, PROBE_RADIUS,
                                      resolution=PROBE_RESOLUTION)
        self.assertEqual(probe.kind, lc.pb.sessions.TOOL_KIND_PROBE)
        self.client.resume_session(sid)

        frames, probes, last_frame, last_probe = [], [], None, None
        deadline = time.monotonic() + WATCH_TIMEOUT
        with self.client.watch(sid, frames=True, probes={"cube_map": True},
                               timeout=WATCH_TIMEOUT) as stream:
            for event in stream:
                if event.HasField("frame"):
                    frames.append(event.frame.iteration)
                    last_frame = event.frame
                elif event.HasField("probe"):
                    p = event.probe
                    self.assertEqual(p.tool_id, probe.tool_id)
                    self.assertEqual(p.photons_emitted, p.iteration * PHOTONS)
                    probes.append(p.iteration)
                    last_probe = p
                if (last_frame and last_frame.iteration == ITERATIONS and last_probe
                        and last_probe.iteration == ITERATIONS):
                    break
                self.assertLess(time.monotonic(), deadline, "no final frame and probe update")
        self.assertEqual(frames, sorted(frames), "frame iterations go backwards")
        self.assertEqual(probes, sorted(probes), "probe iterations go backwards")

        info = self.client.get_session(sid)
        self.assertEqual(info.state, lc.pb.sessions.SESSION_STATE_FINISHED)
        self.assertEqual(info.progress.iteration, ITERATIONS)
        self.assertEqual(info.progress.photons, ITERATIONS * PHOTONS)

        self.assertEqual((last_frame.width, last_frame.height), (WIDTH, HEIGHT))
        self.assertEqual((last_frame.kind, last_frame.encoding),
                         (lc.pb.events.FRAME_KIND_BEAUTY, lc.pb.events.FRAME_ENCODING_HALF))
        got = lc.frame_pixels(last_frame)
        want = exr_half_values(self.render_exr, self.tmp)
        self.assertEqual(len(got), len(want))
        self.assertGreater(max(want), 0.0)
        bad = [i for i in range(len(want)) if got[i] != want[i]]
        self.assertEqual(len(bad), 0, "%d of %d channels differ, first (index, server, cli): %s"
                         % (len(bad), len(want), [(i, got[i], want[i]) for i in bad[:5]]))

        exported = self.client.export_probe(sid, probe.tool_id)
        self.assertEqual(exported.iteration, ITERATIONS)
        self.assertEqual(exported.radiance_encoding, lc.pb.events.RADIANCE_ENCODING_FLOAT32)
        self.assertEqual(len(exported.counts), 6 * PROBE_RESOLUTION ** 2)
        self.assertGreater(sum(exported.counts), 0)
        streamed = lc.probe_radiance(last_probe)
        self.assertEqual(lc.enum_word(last_probe, "radiance_encoding"), "half")
        self.assertEqual(list(streamed), list(lc.to_half_precision(lc.probe_radiance(exported))))
        self.assertEqual(len(lc.probe_faces(exported)), 6)
        self.client.close_session(sid)

    def test_one_pass_probe_matches_the_engine(self):
        """A one-iteration session's probe equals `lightscope probe` with the same photons, seed
        and sphere (one pass, pass index 0, max depth 16 on both sides): photons exactly, total
        flux and irradiance per channel within a relative 1e-5 (float32 sums), and the cube-map
        texel values as a multiset, rounded to binary16, exactly (the CLI writes the faces as a
        cross, so positions are not compared)."""
        self.assertEqual(self.probe_json["probe"]["passes"], 1)
        session = self.paused_session(1)
        sid = session.session_id
        tool = self.client.add_probe(sid, PROBE_CENTRE, PROBE_RADIUS,
                                     resolution=PROBE_RESOLUTION).tool_id
        self.client.resume_session(sid)
        self.wait_finished(self.client, sid)
        p = self.client.export_probe(sid, tool)
        self.client.close_session(sid)

        self.assertEqual(p.iteration, 1)
        self.assertEqual(p.irradiance_kind, lc.pb.events.IRRADIANCE_KIND_SCALAR)  # a sphere
        self.assertEqual(p.photons_emitted, self.probe_json["probe"]["photons_emitted"])
        for name, got, want in (("total_flux", p.total_flux, self.probe_json["total_flux_W"]),
                                ("irradiance", p.irradiance,
                                 self.probe_json["scalar_irradiance_W_per_m2"])):
            for channel, w in zip((got.r, got.g, got.b), want):
                self.assertGreater(w, 0.0)
                self.assertAlmostEqual(channel / w, 1.0, delta=1e-5, msg=name)
        cross = exr_half_values(self.probe_prefix + "-cubemap.exr", self.tmp)
        mine = lc.to_half_precision(lc.probe_radiance(p))
        self.assertEqual(sorted(v for v in mine if v != 0), sorted(v for v in cross if v != 0))

    def test_bad_input_gets_the_right_status(self):
        """Each bad request fails with its documented status code, and the server goes on."""
        c = self.client
        size = os.path.getsize(self.scene_path)
        good = lc.LocalFile.from_path(self.scene_path)

        broken = os.path.join(self.tmp, "broken.gltf")
        with open(broken, "w") as f:
            f.write('{"asset": {"version": "2.0"}, "nodes": [')  # cut short
        up = c.begin_upload([lc.LocalFile.from_path(broken)])
        c.send_parts(up)
        self.assertStatus(grpc.StatusCode.INVALID_ARGUMENT, c.commit_upload, up)

        wrong = lc.LocalFile(good.path, good.name, good.size, "0" * 64)
        up = c.begin_upload([wrong])
        c.send_parts(up)
        self.assertStatus(grpc.StatusCode.DATA_LOSS, c.commit_upload, up)

        up = c.begin_upload([good])
        with open(self.scene_path, "rb") as f:
            c.upload_part(up, 0, 0, f.read(size // 2))
        status = c.get_upload(up.upload_id)
        self.assertEqual(list(status.files[0].received_ranges), [0, size // 2])
        self.assertEqual(lc.missing_ranges(size, list(status.files[0].received_ranges)),
                         [(size // 2, size)])
        self.assertStatus(grpc.StatusCode.FAILED_PRECONDITION, c.commit_upload, up)

        self.assertStatus(grpc.StatusCode.NOT_FOUND, c.get_session, "no-such-session")
        self.assertStatus(grpc.StatusCode.NOT_FOUND, c.add_probe, "no-such-session",
                          PROBE_CENTRE, PROBE_RADIUS)
        self.assertStatus(grpc.StatusCode.NOT_FOUND, c.watch, "no-such-session", progress=True,
                          timeout=CALL_TIMEOUT)
        self.assertStatus(grpc.StatusCode.NOT_FOUND, c.create_session, "0" * 64)

        sid = self.paused_session(1).session_id
        self.assertStatus(grpc.StatusCode.INVALID_ARGUMENT, c.add_probe, sid, PROBE_CENTRE,
                          float("nan"))
        self.assertStatus(grpc.StatusCode.INVALID_ARGUMENT, c.add_probe, sid,
                          (float("nan"), 1.0, 0.0), PROBE_RADIUS)
        self.assertStatus(grpc.StatusCode.INVALID_ARGUMENT, c.add_probe, sid, PROBE_CENTRE, -1.0)
        self.assertEqual(list(c.get_session(sid).tools), [])  # nothing half-added

        # Still serving: the process lives and answers, and a valid probe is accepted.
        self.assertTrue(self.server.alive(), self.server.log())
        self.assertIn(self.scene.scene_id, [s.scene_id for s in c.list_scenes()])
        probe = c.add_probe(sid, PROBE_CENTRE, PROBE_RADIUS)
        self.assertEqual(lc.enum_word(probe, "kind"), "probe")
        c.close_session(sid)

    def test_enums_by_word_name_or_number(self):
        """Requests take an enum as the CLI's word, the value's name or its number; a word that
        names no value fails before anything is sent, and a number the API does not define gets
        INVALID_ARGUMENT naming the field and the number."""
        c = self.client
        events = lc.pb.events
        by_word = lc.build(events.FrameSubscription, kind="false_colour", colour_map="heated_body")
        by_name = lc.build(events.FrameSubscription, kind="FRAME_KIND_FALSE_COLOUR",
                           colour_map=events.COLOUR_MAP_HEATED_BODY)
        self.assertEqual(by_word, by_name)
        self.assertEqual(lc.enum_word(by_word, "colour_map"), "heated_body")
        self.assertEqual(lc.enum_word(by_word, "quantity"), "")  # UNSPECIFIED: illuminance
        self.assertEqual(lc.to_selection("caustic").preset, lc.pb.common.SELECTION_PRESET_CAUSTIC)
        with self.assertRaisesRegex(ValueError,
                                    "'gif' is not a FrameEncoding: one of png, jpeg, half"):
            c.watch("any", frames={"encoding": "gif"})

        sid = self.paused_session(1).session_id
        details = self.assertStatus(grpc.StatusCode.INVALID_ARGUMENT, c.watch, sid,
                                    frames={"encoding": 17}, timeout=CALL_TIMEOUT)
        self.assertIn("frames.encoding: unknown value 17", details)
        details = self.assertStatus(grpc.StatusCode.INVALID_ARGUMENT, c.add_probe, sid,
                                    PROBE_CENTRE, PROBE_RADIUS, normal=(0, 1, 0), side=7)
        self.assertIn("probe.disc.side: unknown value 7", details)
        disc = c.add_probe(sid, PROBE_CENTRE, PROBE_RADIUS, normal=(0, 1, 0), side="back",
                           selection="direct")
        self.assertEqual(disc.kind, lc.pb.sessions.TOOL_KIND_PROBE)
        c.close_session(sid)

    def test_event_pump_keeps_the_latest_event(self):
        """EventPump (the Blender helper) reads Watch on its thread and stops when asked."""
        sid = self.paused_session(2).session_id
        pump = lc.EventPump(self.client.watch(sid, progress=True, timeout=WATCH_TIMEOUT)).start()
        self.client.resume_session(sid)
        deadline = time.monotonic() + WATCH_TIMEOUT
        newest = 0
        while newest < 2:
            self.assertLess(time.monotonic(), deadline, "no progress event of iteration 2")
            event = pump.take("progress")
            if event is not None:
                self.assertGreaterEqual(event.progress.iteration, newest)
                newest = event.progress.iteration
            time.sleep(0.01)
        pump.stop()
        self.assertTrue(pump.done.is_set(), "the pump thread did not stop")
        self.assertIsNone(pump.error)  # a cancel is a quiet end
        self.client.close_session(sid)

    def test_tokens_limits_and_restart(self):
        """A server with --token-file and --max-upload-bytes: UNAUTHENTICATED without or with a
        wrong token (unary and streaming), RESOURCE_EXHAUSTED over the limit; a scene stored
        before a restart on the same data directory is listed after it."""
        folder = os.path.join(self.tmp, "secure")
        os.makedirs(folder)
        token_file = os.path.join(self.tmp, "tokens.txt")
        with open(token_file, "w") as f:
            f.write("# test tokens\n%s\n" % TOKEN)
        limit = 600_000  # above the demo scene's size
        self.assertLess(os.path.getsize(self.scene_path), limit)
        server = ServerProcess(folder, "--token-file", token_file,
                               "--max-upload-bytes", str(limit)).start()
        try:
            for token in (None, "wrong-token"):
                with server.client(token) as c:
                    self.assertStatus(grpc.StatusCode.UNAUTHENTICATED, c.list_scenes)
                    self.assertStatus(grpc.StatusCode.UNAUTHENTICATED, c.upload,
                                      [self.scene_path])
                    self.assertStatus(grpc.StatusCode.UNAUTHENTICATED, c.watch, "any",
                                      progress=True, timeout=CALL_TIMEOUT)
            with server.client(TOKEN) as c:
                self.assertEqual(c.list_scenes(), [])
                big = lc.LocalFile("/nonexistent", "big.glb", limit + 1, "0" * 64)
                details = self.assertStatus(grpc.StatusCode.RESOURCE_EXHAUSTED, c.begin_upload,
                                            [big])
                self.assertIn("--max-upload-bytes", details)
                stored = c.upload([self.scene_path])
                self.assertEqual(stored.scene_id, self.scene.scene_id)
            self.assertEqual(server.stop(), 0)

            server.start()  # same data directory
            with server.client(TOKEN) as c:
                listed = c.list_scenes()
                self.assertEqual([s.scene_id for s in listed], [stored.scene_id])
                self.assertEqual(listed[0].triangles, stored.triangles)
                self.assertEqual(listed[0].name, "cornell.glb")
                self.assertEqual(c.get_scene(stored.scene_id).files[0].sha256,
                                 stored.files[0].sha256)
        finally:
            server.stop()


if __name__ == "__main__":
    unittest.main(verbosity=2)
