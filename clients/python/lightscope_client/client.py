# Owns the Python client of the Lightscope server: chunked resumable uploads, sessions, probes,
# the Watch stream, the API's enums by friendly word, and decoding of half-float frames and probe
# cube maps (stdlib only).
"""Lightscope Python client (lightscope.v1 over gRPC).

Requirements: ``grpcio`` and ``protobuf`` (Debian: python3-grpcio python3-protobuf). No numpy:
pixel and texel values are decoded with the stdlib (``struct`` format ``'e'``) into
``array('f')`` objects, which numpy (``numpy.frombuffer(a, 'f4')``) or Blender
(``image.pixels.foreach_set``) take without copying element by element.

Generated modules: the ``lightscope.v1.*_pb2`` and ``*_pb2_grpc`` modules that the CMake target
``lightscope_proto_python`` writes into ``<build>/proto/python``. This module puts the folder
named by the environment variable ``LIGHTSCOPE_PYTHON_PROTO`` first on ``sys.path``; without the
variable the modules must already be importable from ``sys.path``. They are reachable as
``pb.common``, ``pb.scenes``, ``pb.sessions``, ``pb.events`` (messages) and ``pb.scenes_grpc``,
``pb.sessions_grpc`` (stubs).

Enums: wherever this module builds a request, an enum field takes its value's number
(``pb.events.FRAME_ENCODING_HALF``), its full name (``"FRAME_ENCODING_HALF"``) or the friendly
word the command line uses: the name without the enum's prefix, in lower case (``"half"``,
``"false_colour"``, ``"heated_body"``); ``""`` is UNSPECIFIED, the documented default.
``enum_word(message, field)`` gives the word back (``enum_word(frame, "encoding") == "half"``).

Units are the API's: metres, W, W/m^2, W/(m^2 sr). Frames are linear RGB, row 0 at the top;
probe cube maps list the faces +X -X +Y -Y +Z -Z, each ``resolution`` x ``resolution`` RGB texels.

Example::

    from lightscope_client import Client, frame_pixels
    with Client("127.0.0.1:50051", token=None) as c:
        scene = c.upload(["room.gltf", "room.bin"])
        s = c.create_session(scene.scene_id, width=256, height=256, max_iterations=64)
        probe = c.add_probe(s.session_id, centre=(0, 1, 0), radius=0.1)
        for event in c.watch(s.session_id, frames={"encoding": "half"}, probes={}):
            if event.HasField("frame"):
                rgb = frame_pixels(event.frame)  # array('f'), width * height * 3

Blender: Debian's blender runs the system Python 3, which finds python3-grpcio and
python3-protobuf (a Blender with a bundled Python needs both installed into that Python; add the
folder holding lightscope_client and the generated modules to sys.path). bpy is not thread-safe
and a Watch stream blocks while it waits, so stream on a worker thread and touch bpy only on the
main thread. ``EventPump`` does the first half: it reads a stream on a daemon thread
and keeps the latest event of each kind; a ``bpy.app.timers`` callback (main thread) takes them::

    pump = EventPump(c.watch(session_id, frames={"encoding": "half"})).start()
    def poll():
        event = pump.take("frame")
        if event is not None:
            image.pixels.foreach_set(rgba_from(frame_pixels(event.frame)))  # your code: bpy here
        return 0.1  # seconds until the next poll
    bpy.app.timers.register(poll)
    # later: pump.stop()
"""

import array
import dataclasses
import hashlib
import math
import os
import struct
import sys
import threading
import time
import types
import zlib

try:
    import grpc
except ImportError as e:  # e.g. a pyenv Python, or Blender's, without the package
    raise ImportError("lightscope_client needs grpcio and protobuf (Debian: python3-grpcio "
                      "python3-protobuf; run /usr/bin/python3): " + str(e)) from e


def _load_stubs():
    folder = os.environ.get("LIGHTSCOPE_PYTHON_PROTO")
    if folder:
        folder = os.path.abspath(folder)
        if folder not in sys.path:
            sys.path.insert(0, folder)
    try:
        from lightscope.v1 import (common_pb2, events_pb2, scenes_pb2, scenes_pb2_grpc,
                                   sessions_pb2, sessions_pb2_grpc)
    except ImportError as e:
        raise ImportError(
            "lightscope_client: cannot import the generated lightscope.v1 modules; build the CMake "
            "target lightscope_proto_python and set LIGHTSCOPE_PYTHON_PROTO=<build>/proto/python "
            "(or put that folder on sys.path): " + str(e)) from e
    return types.SimpleNamespace(common=common_pb2, events=events_pb2, scenes=scenes_pb2,
                                 scenes_grpc=scenes_pb2_grpc, sessions=sessions_pb2,
                                 sessions_grpc=sessions_pb2_grpc)


pb = _load_stubs()

# Status codes after which an upload part is worth sending again.
RETRYABLE = frozenset({grpc.StatusCode.UNAVAILABLE, grpc.StatusCode.DEADLINE_EXCEEDED,
                       grpc.StatusCode.ABORTED})


# ---------------------------------------------------------------------------------------------
# Enums by word


def _enum_prefix(enum_type):
    """"FRAME_ENCODING_": the name of value 0 (<ENUM>_UNSPECIFIED) without "UNSPECIFIED"."""
    return enum_type.values_by_number[0].name[:-len("UNSPECIFIED")]


def enum_number(enum_type, value):
    """A friendly word ("png"), a full value name ("FRAME_ENCODING_PNG") or a number -> the
    number; "" and None are 0 (UNSPECIFIED). `enum_type` is an EnumDescriptor. Numbers pass
    unchecked (the server refuses unknown ones); an unknown word raises ValueError."""
    if value is None or value == "":
        return 0
    if not isinstance(value, str):
        return int(value)
    prefix = _enum_prefix(enum_type)
    name = value if value.startswith(prefix) else prefix + value.upper()
    if name not in enum_type.values_by_name:
        words = [enum_word_of(enum_type, v.number) for v in enum_type.values if v.number]
        raise ValueError("%r is not a %s: one of %s" % (value, enum_type.name, ", ".join(words)))
    return enum_type.values_by_name[name].number


def enum_word_of(enum_type, number):
    """The friendly word of an enum value ("" for UNSPECIFIED, "unknown (17)" for a number the
    API does not define)."""
    value = enum_type.values_by_number.get(number)
    if value is None:
        return "unknown (%d)" % number
    return "" if number == 0 else value.name[len(_enum_prefix(enum_type)):].lower()


def enum_word(message, field):
    """The friendly word of a message's enum field: enum_word(frame, "encoding") -> "half"."""
    descriptor = message.DESCRIPTOR.fields_by_name[field]
    return enum_word_of(descriptor.enum_type, getattr(message, field))


def build(cls, **fields):
    """cls(**fields) with friendly words accepted for its enum fields (see the module docs)."""
    for name, value in fields.items():
        enum_type = cls.DESCRIPTOR.fields_by_name[name].enum_type
        if enum_type is not None:
            fields[name] = enum_number(enum_type, value)
    return cls(**fields)


# ---------------------------------------------------------------------------------------------
# Decoding


def decode_half(data):
    """Little-endian binary16 values -> array('f')."""
    if len(data) % 2:
        raise ValueError("half-float data of odd length %d" % len(data))
    return array.array("f", struct.unpack("<%de" % (len(data) // 2), data))


def decode_float(data):
    """Little-endian float32 values -> array('f')."""
    if len(data) % 4:
        raise ValueError("float32 data of length %d, not a multiple of 4" % len(data))
    out = array.array("f")
    out.frombytes(bytes(data))
    if sys.byteorder == "big":
        out.byteswap()
    return out


def to_half_precision(values):
    """Rounds floats to the nearest binary16 (ties to even, as the server does); beyond the
    half range they become +-inf. Returns array('f')."""
    values = [float(v) for v in values]
    try:
        packed = struct.pack("<%de" % len(values), *values)
    except OverflowError:  # |v| >= 65520; NaN passes "not >=" and packs as NaN
        packed = b"".join(struct.pack("<e", v) if not abs(v) >= 65520.0
                          else struct.pack("<e", math.copysign(math.inf, v)) for v in values)
    return decode_half(packed)


def frame_pixels(frame):
    """A Frame of encoding FRAME_ENCODING_HALF -> array('f') of width x height x 3 linear RGB
    values, W/(m^2 sr), row 0 at the top."""
    if frame.encoding != pb.events.FRAME_ENCODING_HALF:
        raise ValueError("frame encoding is %r; subscribe with encoding='half'"
                         % enum_word(frame, "encoding"))
    expected = frame.width * frame.height * 3 * 2
    if len(frame.data) != expected:
        raise ValueError("half frame of %dx%d holds %d bytes, expected %d"
                         % (frame.width, frame.height, len(frame.data), expected))
    return decode_half(frame.data)


def probe_radiance(update):
    """A ProbeUpdate's cube map -> array('f') of 6 x resolution^2 x 3 values, W/(m^2 sr), faces
    +X -X +Y -Y +Z -Z. Empty when the update carries no cube map (subscribe with cube_map)."""
    if not update.radiance:
        return array.array("f")
    if update.radiance_encoding == pb.events.RADIANCE_ENCODING_HALF:
        values = decode_half(update.radiance)
    elif update.radiance_encoding == pb.events.RADIANCE_ENCODING_FLOAT32:
        values = decode_float(update.radiance)
    else:
        raise ValueError("unknown radiance encoding %r" % enum_word(update, "radiance_encoding"))
    expected = 6 * update.resolution * update.resolution * 3
    if len(values) != expected:
        raise ValueError("cube map of resolution %d holds %d values, expected %d"
                         % (update.resolution, len(values), expected))
    return values


def probe_faces(update):
    """The cube map as six array('f'), faces +X -X +Y -Y +Z -Z, each resolution^2 x 3."""
    values = probe_radiance(update)
    n = update.resolution * update.resolution * 3
    return [values[i * n:(i + 1) * n] for i in range(6)] if values else []


def volume_radiance(update):
    """A VolumeUpdate's grid -> array('f') of resolution^3 x 3 linear RGB values, W/(m^2 sr m),
    x fastest, then y, then z. LOG8_ZLIB (Watch) bytes v decode to 0 for v = 0, else
    max_radiance x 2^(16 (v / 255 - 1)); FLOAT32 (Export) is exact."""
    if update.encoding == pb.events.VOLUME_ENCODING_FLOAT32:
        values = decode_float(update.radiance)
    elif update.encoding == pb.events.VOLUME_ENCODING_LOG8_ZLIB:
        peak = update.max_radiance
        table = [0.0] + [peak * 2.0 ** (16.0 * (v / 255.0 - 1.0)) for v in range(1, 256)]
        values = array.array("f", (table[v] for v in zlib.decompress(update.radiance)))
    else:
        raise ValueError("unknown volume encoding %r" % enum_word(update, "encoding"))
    expected = update.resolution ** 3 * 3
    if len(values) != expected:
        raise ValueError("volume of resolution %d holds %d values, expected %d"
                         % (update.resolution, len(values), expected))
    return values


# ---------------------------------------------------------------------------------------------
# Uploads


@dataclasses.dataclass(frozen=True)
class LocalFile:
    """One file of an upload: where it is here, its path inside the upload, size and SHA-256."""
    path: str
    name: str
    size: int
    sha256: str

    @classmethod
    def from_path(cls, path, name=None):
        digest = hashlib.sha256()
        size = 0
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                digest.update(block)
                size += len(block)
        return cls(path, name or os.path.basename(path), size, digest.hexdigest())


@dataclasses.dataclass
class Upload:
    """An upload the server has begun: its id, files and largest accepted part."""
    upload_id: str
    files: list
    max_part_bytes: int


def missing_ranges(size, received_ranges):
    """[start, end) ranges of a file of `size` bytes not covered by `received_ranges` (the
    UploadStatus form: start0, end0, start1, end1, ...)."""
    pairs = sorted(zip(received_ranges[0::2], received_ranges[1::2]))
    missing, at = [], 0
    for start, end in pairs:
        if start > at:
            missing.append((at, min(start, size)))
        at = max(at, end)
    if at < size:
        missing.append((at, size))
    return [(a, b) for a, b in missing if b > a]


# ---------------------------------------------------------------------------------------------
# The Watch stream


class WatchStream:
    """Iterator over a session's Events (SessionService.Watch). cancel() ends it from any
    thread; iteration then stops quietly. Also a context manager that cancels on exit."""

    def __init__(self, call):
        self._call = call
        self._cancelled = False

    def __iter__(self):
        return self

    def __next__(self):
        try:
            return next(self._call)
        except grpc.RpcError as e:
            if self._cancelled and e.code() == grpc.StatusCode.CANCELLED:
                raise StopIteration from None
            raise

    def cancel(self):
        self._cancelled = True
        self._call.cancel()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.cancel()


def event_key(event):
    """"frame", "progress", "scene_changed", "tools_changed", "error", or "probe:ID" (likewise
    light_paths, volume, particles): the key under which EventPump keeps an event."""
    kind = event.WhichOneof("event")
    if kind in ("probe", "light_paths", "volume", "particles"):
        return "%s:%d" % (kind, getattr(event, kind).tool_id)
    return kind


class EventPump:
    """Reads a WatchStream on a daemon thread, keeping only the latest event per event_key (the
    server's latest-wins rule, continued to the consumer). take() and error are thread-safe;
    meant for Blender and other GUI loops that poll from their main thread.

    `prepare(event)`, when given, runs on the pump's thread for each event and take() returns
    what it returned: decode pixels or geometry there, so the GUI thread only copies them in.
    An exception in prepare ends the pump with it as `error`."""

    def __init__(self, stream, prepare=None):
        self._stream = stream
        self.prepare = prepare
        self._latest = {}
        self._lock = threading.Lock()
        self._thread = threading.Thread(target=self._run, name="lightscope-watch", daemon=True)
        self.error = None           # the grpc.RpcError that ended the stream, if any
        self.done = threading.Event()

    def start(self):
        self._thread.start()
        return self

    def _run(self):
        try:
            for event in self._stream:
                value = self.prepare(event) if self.prepare else event
                with self._lock:
                    self._latest[event_key(event)] = value
        except Exception as e:  # grpc.RpcError, or a bad event prepare() refused
            self.error = e
            if not isinstance(e, grpc.RpcError):
                self._stream.cancel()  # nobody reads it any more
        finally:
            self.done.set()

    def take(self, key):
        """The newest event under `key` not taken yet, or None."""
        with self._lock:
            return self._latest.pop(key, None)

    def take_all(self):
        """Every key's newest event not taken yet, as a dict {event_key: event}."""
        with self._lock:
            latest, self._latest = self._latest, {}
        return latest

    def stop(self, timeout=5.0):
        self._stream.cancel()
        self._thread.join(timeout)


# ---------------------------------------------------------------------------------------------
# The client


def vec3(v):
    """(x, y, z) or a Vec3 -> Vec3."""
    if isinstance(v, pb.common.Vec3):
        return v
    x, y, z = v
    return pb.common.Vec3(x=x, y=y, z=z)


def to_selection(s):
    """None, a preset ("direct", "SELECTION_PRESET_DIRECT" or the number),
    {"expression": "L.*S+D"} or a Selection."""
    if s is None or isinstance(s, pb.common.Selection):
        return s
    if isinstance(s, dict):
        return build(pb.common.Selection, **s)
    return build(pb.common.Selection, preset=s)


def rgb(v):
    """(r, g, b) or an Rgb -> Rgb."""
    if isinstance(v, pb.common.Rgb):
        return v
    r, g, b = v
    return pb.common.Rgb(r=r, g=g, b=b)


def camera(position, forward, up, vertical_fov_radians=0.0):
    """A Camera message: position (m), unit forward and up (orthogonal), vertical field of
    view in radians (0 = 40 degrees)."""
    return pb.common.Camera(position=vec3(position), forward=vec3(forward), up=vec3(up),
                            vertical_fov_radians=vertical_fov_radians)


def _set_selection(definition, selection):
    sel = to_selection(selection)
    if sel is not None:
        definition.selection.CopyFrom(sel)


def _set_fields(message, fields):
    """Sets a MaterialEdit's or LightEdit's fields from a dict; Rgb fields take (r, g, b)."""
    for name, value in fields.items():
        if message.DESCRIPTOR.fields_by_name[name].message_type is not None:
            getattr(message, name).CopyFrom(rgb(value))
        else:
            setattr(message, name, value)


def probe_definition(centre, radius, normal=None, side="", resolution=0, selection=None):
    """A ProbeDefinition: a sphere, or a disc when `normal` is given (see Client.add_probe)."""
    definition = pb.sessions.ProbeDefinition(resolution=resolution)
    if normal is None:
        definition.sphere.CopyFrom(pb.sessions.SphereShape(centre=vec3(centre), radius=radius))
    else:
        definition.disc.CopyFrom(build(pb.sessions.DiscShape, centre=vec3(centre),
                                       normal=vec3(normal), radius=radius, side=side))
    _set_selection(definition, selection)
    return definition


def volume_definition(centre, half_extent=None, axis_x=None, axis_y=None, resolution=0,
                      density=0.0, selection=None):
    """A VolumeDefinition (see Client.add_volume)."""
    definition = pb.sessions.VolumeDefinition(centre=vec3(centre), resolution=resolution,
                                              density=density)
    for field, value in (("half_extent", half_extent), ("axis_x", axis_x), ("axis_y", axis_y)):
        if value is not None:
            getattr(definition, field).CopyFrom(vec3(value))
    _set_selection(definition, selection)
    return definition


def emitter_definition(centre, radius, selection=None, **fields):
    """An EmitterDefinition (see Client.add_emitter)."""
    definition = pb.sessions.EmitterDefinition(centre=vec3(centre), radius=radius, **fields)
    _set_selection(definition, selection)
    return definition


class Client:
    """A connection to one server. Every call sends the bearer token, if any, and takes the
    client's default deadline (`timeout` seconds; Watch has none unless given). Failures raise
    grpc.RpcError; e.code() is the grpc.StatusCode. The raw stubs are `scenes` and `sessions`
    (pass metadata=client.metadata) for anything this class does not wrap."""

    def __init__(self, address, token=None, root_certificates=None, timeout=60.0,
                 max_message_bytes=256 << 20):
        options = [("grpc.max_receive_message_length", max_message_bytes),
                   ("grpc.max_send_message_length", max_message_bytes)]
        if root_certificates is not None:
            creds = grpc.ssl_channel_credentials(root_certificates)
            self.channel = grpc.secure_channel(address, creds, options)
        else:
            self.channel = grpc.insecure_channel(address, options)
        self.metadata = (("authorization", "Bearer " + token),) if token else ()
        self.timeout = timeout
        self.scenes = pb.scenes_grpc.SceneServiceStub(self.channel)
        self.sessions = pb.sessions_grpc.SessionServiceStub(self.channel)

    def close(self):
        self.channel.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def wait_ready(self, timeout=10.0):
        """Blocks until the channel is connected (grpc.FutureTimeoutError after `timeout`)."""
        grpc.channel_ready_future(self.channel).result(timeout=timeout)

    def _call(self, method, request, timeout=None):
        return method(request, metadata=self.metadata,
                      timeout=self.timeout if timeout is None else timeout)

    # Uploads -----------------------------------------------------------------------------

    def begin_upload(self, files):
        """BeginUpload for LocalFile entries; returns an Upload."""
        req = pb.scenes.BeginUploadRequest(files=[
            pb.scenes.UploadFile(path=f.name, size=f.size, sha256=f.sha256) for f in files])
        r = self._call(self.scenes.BeginUpload, req)
        return Upload(r.upload_id, list(files), r.max_part_bytes)

    def upload_part(self, upload, file_index, offset, data):
        """One UploadPart; returns the bytes of the whole upload received so far."""
        req = pb.scenes.UploadPartRequest(upload_id=upload.upload_id, file_index=file_index,
                                          offset=offset, data=data)
        return self._call(self.scenes.UploadPart, req).received_bytes

    def get_upload(self, upload_id):
        return self._call(self.scenes.GetUpload, pb.scenes.GetUploadRequest(upload_id=upload_id))

    def send_parts(self, upload, ranges=None, part_bytes=None, progress=None):
        """Sends file bytes in parts of at most part_bytes (default and cap: the server's
        max_part_bytes). `ranges` maps a file index to [start, end) ranges; default: every
        file whole. After each part, progress(received, total) gets the server's count of the
        upload's bytes received and the upload's size. Returns the bytes sent."""
        step = min(part_bytes or upload.max_part_bytes, upload.max_part_bytes)
        if ranges is None:
            ranges = {i: [(0, f.size)] for i, f in enumerate(upload.files)}
        sent = 0
        for index, spans in sorted(ranges.items()):
            with open(upload.files[index].path, "rb") as f:
                for start, end in spans:
                    for offset in range(start, end, step):
                        f.seek(offset)
                        data = f.read(min(step, end - offset))
                        if not data:
                            raise IOError("%s shrank while uploading" % upload.files[index].path)
                        received = self.upload_part(upload, index, offset, data)
                        sent += len(data)
                        if progress is not None:
                            progress(received, sum(f.size for f in upload.files))
        return sent

    def resume_upload(self, upload, part_bytes=None, progress=None):
        """Asks GetUpload what arrived and sends the rest. Returns the bytes sent."""
        status = self.get_upload(upload.upload_id)
        ranges = {}
        for index, f in enumerate(status.files):
            missing = missing_ranges(f.size, list(f.received_ranges))
            if missing:
                ranges[index] = missing
        return self.send_parts(upload, ranges, part_bytes, progress)

    def commit_upload(self, upload):
        """CommitUpload: checks sizes and SHA-256, loads the scene; returns its SceneInfo.
        The server forgets the upload whether or not the commit succeeds."""
        return self._call(self.scenes.CommitUpload,
                          pb.scenes.CommitUploadRequest(upload_id=upload.upload_id))

    def upload(self, paths, base=None, attempts=4, part_bytes=None, progress=None):
        """Uploads files as one scene and returns its SceneInfo. Paths inside the upload are
        relative to `base` (default: the first file's folder), so put the .glb/.gltf first and
        its buffers and images after it. Parts that fail with a retryable status are sent
        again after asking GetUpload what arrived, up to `attempts` rounds. `progress`: see
        send_parts()."""
        paths = [os.fspath(p) for p in paths]
        base = base or os.path.dirname(os.path.abspath(paths[0]))
        files = [LocalFile.from_path(p, os.path.relpath(os.path.abspath(p), base)
                                     .replace(os.sep, "/")) for p in paths]
        upload = self.begin_upload(files)
        for attempt in range(attempts):
            try:
                if attempt == 0:
                    self.send_parts(upload, part_bytes=part_bytes, progress=progress)
                else:
                    self.resume_upload(upload, part_bytes, progress)
                break
            except grpc.RpcError as e:
                if e.code() not in RETRYABLE or attempt + 1 == attempts:
                    raise
                time.sleep(min(0.25 * 2 ** attempt, 5.0))
        return self.commit_upload(upload)

    # Scenes -------------------------------------------------------------------------------

    def list_scenes(self):
        return list(self._call(self.scenes.ListScenes, pb.scenes.ListScenesRequest()).scenes)

    def get_scene(self, scene_id):
        return self._call(self.scenes.GetScene, pb.scenes.GetSceneRequest(scene_id=scene_id))

    def delete_scene(self, scene_id):
        self._call(self.scenes.DeleteScene, pb.scenes.DeleteSceneRequest(scene_id=scene_id))

    # Sessions -----------------------------------------------------------------------------

    def create_session(self, scene_id, camera=None, start_paused=False, **settings):
        """CreateSession. `settings` are RenderSettings fields (width, height,
        photons_per_iteration, max_depth, initial_radius, alpha, seed, max_iterations,
        selection: see to_selection()). `camera` is a Camera message or None."""
        if "selection" in settings:
            settings["selection"] = to_selection(settings["selection"])
        req = pb.sessions.CreateSessionRequest(
            scene_id=scene_id, settings=pb.sessions.RenderSettings(**settings),
            start_paused=start_paused)
        if camera is not None:
            req.camera.CopyFrom(camera)
        return self._call(self.sessions.CreateSession, req)

    def _session_call(self, method, session_id):
        return self._call(method, pb.sessions.SessionRef(session_id=session_id))

    def get_session(self, session_id):
        return self._session_call(self.sessions.GetSession, session_id)

    def list_sessions(self):
        return list(self._call(self.sessions.ListSessions,
                               pb.sessions.ListSessionsRequest()).sessions)

    def pause_session(self, session_id):
        return self._session_call(self.sessions.PauseSession, session_id)

    def resume_session(self, session_id):
        return self._session_call(self.sessions.ResumeSession, session_id)

    def close_session(self, session_id):
        return self._session_call(self.sessions.CloseSession, session_id)

    def add_probe(self, session_id, centre, radius, normal=None, side="", resolution=0,
                  selection=None):
        """AddProbe: a sphere (centre, radius in m), or a disc when `normal` is given (side:
        front, back or both; "" = front). resolution: cube-map texels per face edge (0 = 32).
        Returns ToolInfo (tool_id, kind TOOL_KIND_PROBE)."""
        definition = probe_definition(centre, radius, normal, side, resolution, selection)
        req = pb.sessions.AddProbeRequest(session_id=session_id, probe=definition)
        return self._call(self.sessions.AddProbe, req)

    def update_probe(self, session_id, tool_id, centre, radius, normal=None, side="",
                     resolution=0, selection=None):
        """UpdateProbe: replaces probe `tool_id`'s definition (arguments as add_probe); its
        accumulators start again. Returns ToolInfo."""
        definition = probe_definition(centre, radius, normal, side, resolution, selection)
        req = pb.sessions.UpdateProbeRequest(session_id=session_id, tool_id=tool_id,
                                             probe=definition)
        return self._call(self.sessions.UpdateProbe, req)

    def add_volume(self, session_id, centre, half_extent=None, axis_x=None, axis_y=None,
                   resolution=0, density=0.0, selection=None):
        """AddVolume: a box (centre, half extents in m, orthonormal axes; unset = the scene
        bounds and world axes) of resolution^3 voxels (0 = 64) that shows scattered light of
        `density` (1/m, 0 = 1). Returns ToolInfo (kind TOOL_KIND_VOLUME)."""
        definition = volume_definition(centre, half_extent, axis_x, axis_y, resolution, density,
                                       selection)
        req = pb.sessions.AddVolumeRequest(session_id=session_id, volume=definition)
        return self._call(self.sessions.AddVolume, req)

    def update_volume(self, session_id, tool_id, centre, half_extent=None, axis_x=None,
                      axis_y=None, resolution=0, density=0.0, selection=None):
        """UpdateVolume: replaces volume `tool_id`'s definition (arguments as add_volume); its
        grid starts again. Returns ToolInfo."""
        definition = volume_definition(centre, half_extent, axis_x, axis_y, resolution, density,
                                       selection)
        req = pb.sessions.UpdateVolumeRequest(session_id=session_id, tool_id=tool_id,
                                              volume=definition)
        return self._call(self.sessions.UpdateVolume, req)

    def add_emitter(self, session_id, centre, radius, selection=None, **fields):
        """AddEmitter: a particle emitter sphere (centre, radius in m). `fields` are the other
        EmitterDefinition fields (spawn_per_step, lifetime_steps, speed, trail_length,
        particle_radius, max_particles, attract, follow_reflections). Returns ToolInfo (kind
        TOOL_KIND_EMITTER)."""
        definition = emitter_definition(centre, radius, selection, **fields)
        req = pb.sessions.AddEmitterRequest(session_id=session_id, emitter=definition)
        return self._call(self.sessions.AddEmitter, req)

    def update_emitter(self, session_id, tool_id, centre, radius, selection=None, **fields):
        """UpdateEmitter: replaces emitter `tool_id`'s definition (arguments as add_emitter);
        its particles start again. Returns ToolInfo."""
        definition = emitter_definition(centre, radius, selection, **fields)
        req = pb.sessions.UpdateEmitterRequest(session_id=session_id, tool_id=tool_id,
                                               emitter=definition)
        return self._call(self.sessions.UpdateEmitter, req)

    def remove_tool(self, session_id, tool_id):
        self._call(self.sessions.RemoveTool,
                   pb.sessions.ToolRef(session_id=session_id, tool_id=tool_id))

    def set_camera(self, session_id, camera):
        """SetCamera (a Camera message, see camera()); the image starts again. Returns
        SessionInfo."""
        return self._call(self.sessions.SetCamera,
                          pb.sessions.SetCameraRequest(session_id=session_id, camera=camera))

    def set_render_settings(self, session_id, **settings):
        """SetRenderSettings: replaces all settings (create_session's `settings`; fields left
        out take their defaults). Returns SessionInfo."""
        if "selection" in settings:
            settings["selection"] = to_selection(settings["selection"])
        req = pb.sessions.SetRenderSettingsRequest(
            session_id=session_id, settings=pb.sessions.RenderSettings(**settings))
        return self._call(self.sessions.SetRenderSettings, req)

    def edit_scene(self, session_id, transforms=None, materials=None, lights=None):
        """EditScene, one call for all of:
        transforms: {object_id: 16 floats}, a column-major 4x4 world-space matrix applied to
          the object's current placement (a move, not a placement);
        materials: {material_id: {"base_color": (r, g, b), "metallic": m, "roughness": r,
          "transmission": t, "ior": n, "emission": (r, g, b), "specular": s,
          "specular_color": (r, g, b), "clearcoat": c, "clearcoat_roughness": r,
          "anisotropy_strength": a, "anisotropy_rotation_radians": angle,
          "attenuation": (r, g, b) in 1/m}}, any subset of the fields (MaterialEdit's);
        lights: {light_id: {"color": (r, g, b), "intensity": cd or lx, "inner_cone_radians":
          a, "outer_cone_radians": b}}, any subset.
        Everything restarts accumulating. Returns SessionInfo (scene_version increased)."""
        req = pb.sessions.EditSceneRequest(session_id=session_id)
        for object_id, matrix in sorted((transforms or {}).items()):
            req.transforms.add(object_id=object_id, matrix=[float(v) for v in matrix])
        for material_id, fields in sorted((materials or {}).items()):
            edit = req.materials.add(material_id=material_id)
            _set_fields(edit, fields)
        for light_id, fields in sorted((lights or {}).items()):
            edit = req.lights.add(light_id=light_id)
            _set_fields(edit, fields)
        return self._call(self.sessions.EditScene, req)

    def validate_selection(self, session_id, selection):
        """ValidateSelection: (valid, message, position) of a selection (see to_selection())
        against the session's scene; a bad one is an answer, not an error."""
        req = pb.sessions.ValidateSelectionRequest(session_id=session_id,
                                                   selection=to_selection(selection))
        return self._call(self.sessions.ValidateSelection, req)

    def query_light_paths(self, session_id, tool_id, epsilon=None, cluster_by=""):
        """QueryLightPaths: the probe's light paths now (LightPaths, by decreasing share);
        epsilon: the smallest share kept (None = 0.1); cluster_by: interaction or object."""
        req = build(pb.sessions.QueryLightPathsRequest, session_id=session_id, tool_id=tool_id,
                    cluster_by=cluster_by)
        if epsilon is not None:
            req.epsilon = epsilon
        return self._call(self.sessions.QueryLightPaths, req)

    def export_volume(self, session_id, tool_id):
        """ExportVolume: the volume now in float32 (volume_radiance() decodes it), with counts."""
        return self._call(self.sessions.ExportVolume,
                          pb.sessions.ToolRef(session_id=session_id, tool_id=tool_id))

    def export_probe(self, session_id, tool_id):
        """ExportProbe: the probe now in float32 (probe_radiance() decodes it), with counts."""
        return self._call(self.sessions.ExportProbe,
                          pb.sessions.ToolRef(session_id=session_id, tool_id=tool_id))

    def watch(self, session_id, frames=None, probes=None, progress=False, light_paths=None,
              volumes=None, particles=None, timeout=None, tools_version=0):
        """Opens Watch and returns a WatchStream of Events. Each subscription is a dict of the
        fields of its message, enums by word or number (e.g. frames={"encoding": "half",
        "max_rate_hz": 10}), the message itself, or None for none; frames=True means beauty
        frames in half floats. Every stream has tools_changed events; `tools_version` (the
        SessionInfo.tools_version the caller has) makes the first one come at once when the
        session's tools changed since."""
        req = pb.events.WatchRequest(session_id=session_id, progress=progress,
                                     tools_version=tools_version)
        subs = (("frames", frames, pb.events.FrameSubscription),
                ("probes", probes, pb.events.ProbeSubscription),
                ("light_paths", light_paths, pb.events.LightPathSubscription),
                ("volumes", volumes, pb.events.VolumeSubscription),
                ("particles", particles, pb.events.ParticleSubscription))
        for field, value, cls in subs:
            if value is None or value is False:
                continue
            if value is True:
                value = {"kind": "beauty", "encoding": "half"} if field == "frames" else {}
            getattr(req, field).CopyFrom(value if isinstance(value, cls) else build(cls, **value))
        return WatchStream(self.sessions.Watch(req, metadata=self.metadata, timeout=timeout))
