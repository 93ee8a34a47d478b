# Owns the add-on's live link to one server: the client, the request thread, the open session
# and its Watch stream, what the server has been sent (for live edits), the tools' ids, the
# connection state and message the panel shows, and the timings the panel and tests read.
# Main thread only, except what runs as jobs on the request thread.
import time

from . import decode, dependencies, worker

CALL_TIMEOUT = 30.0  # s, every unary call
FRAME_RATE_HZ = 10.0
TOOL_RATE_HZ = 4.0


def describe(error):
    """A grpc.RpcError -> "UNAVAILABLE: failed to connect ..."; anything else -> str()."""
    code = getattr(error, "code", None)
    if callable(code) and callable(getattr(error, "details", None)):
        return "%s: %s" % (code().name, error.details())
    return "%s: %s" % (type(error).__name__, error)


class Stats:
    """Timer-callback durations (ms) of the ticks that applied an update, wall clock and the
    main thread's CPU time (the difference is waiting: for the GIL, or for the cores), and the
    seconds from Send scene to the first image."""

    def __init__(self):
        self.update_ms = []
        self.update_cpu_ms = []
        self.first_image_s = None


class LiveLink:
    def __init__(self):
        self.client = None
        self.client_key = None
        self.worker = None
        self.state = "Not connected"
        self.message = ""
        self.errors = []  # every error reported, oldest first (the panel shows the latest)
        self.stats = Stats()
        self.reset_session()

    def reset_session(self):
        self.scene = None          # SceneInfo of the sent scene
        self.session_id = None
        self.pump = None
        self.size = (0, 0)         # the session's image, pixels
        self.objects = {}          # Blender object name -> server object id
        self.materials = {}        # material name -> material id
        self.lights = {}           # light datablock name -> light id
        self.sent = {}             # ("matrix", name) / ("material", name) / ... -> last sent
        self.tools = {}            # Empty name -> tools.ToolState
        # The scene version the server reported on accepting the latest edit; it applies
        # edits before its next pass, so results stamped with a later version include it.
        self.edit_base_version = 0
        self.edits_answered = 0
        self.paths = {}            # probe name -> [(description, share)] for the panel
        self.paths_version = {}    # probe name -> scene version its shown paths were made at
        self.probe_readouts = {}   # probe name -> illuminance (lx)
        self.upload_fraction = None
        self.send_started = None

    # -- connection -----------------------------------------------------------------------

    def connect(self, address, token):
        """A client for address/token (the same one while they do not change)."""
        lc = dependencies.client_module()
        if lc is None:
            raise RuntimeError(dependencies.error())
        if self.client is None or self.client_key != (address, token):
            self.close_client()
            self.client = lc.Client(address, token=token or None, timeout=CALL_TIMEOUT)
            self.client_key = (address, token)
        if self.worker is None:
            self.worker = worker.RequestWorker()
        return self.client

    def close_client(self):
        if self.client is not None:
            self.client.close()  # cancels every call still open on the channel
        self.client = None

    def submit(self, job, on_done=None, on_error=None):
        """Runs job() on the request thread; errors go to the panel's message."""
        self.worker.submit(job, on_done, on_error or self.report_error)

    def report_error(self, error):
        self.message = describe(error)
        self.state = "Error"
        self.errors.append(self.message)

    def report_success(self):
        """A call of the live session succeeded: a refused edit or tool before it is history."""
        if self.live and self.state == "Error" and not (self.pump and self.pump.done.is_set()):
            self.state, self.message = "Rendering", ""

    @property
    def live(self):
        return self.session_id is not None

    # -- the session's stream ---------------------------------------------------------------

    def start_watch(self, client, session_id, max_width, max_height):
        """Request thread: opens the session's Watch with every subscription the add-on draws
        and starts its pump (decoding on the pump's thread)."""
        lc = dependencies.client_module()
        stream = client.watch(
            session_id, progress=True,
            frames={"encoding": "half", "max_rate_hz": FRAME_RATE_HZ,
                    "max_width": max_width, "max_height": max_height},
            probes={"cube_map": True, "plot": True, "max_rate_hz": TOOL_RATE_HZ},
            light_paths={"max_rate_hz": TOOL_RATE_HZ},
            volumes={"max_rate_hz": TOOL_RATE_HZ}, particles={"max_rate_hz": TOOL_RATE_HZ})
        return lc.EventPump(stream, prepare=decode.EventDecoder()).start()

    def stop_session(self, wait=False):
        """Cancels the stream and closes the session on the server (without waiting unless
        `wait`)."""
        if self.pump is not None:
            self.pump.stop()
            self.pump.prepare.volumes.close()  # the decoder's scratch files
        if self.session_id is not None and self.client is not None:
            client, sid = self.client, self.session_id
            self.submit(lambda: client.close_session(sid), on_error=lambda e: None)
        self.reset_session()
        if wait and self.worker is not None:
            deadline = time.monotonic() + 3.0
            while self.worker.busy and time.monotonic() < deadline:
                self.worker.deliver()
                time.sleep(0.01)

    def shutdown(self):
        """Add-on disabled or Blender closing: every stream and call cancelled."""
        self.stop_session(wait=True)
        if self.worker is not None:
            self.worker.stop(timeout=2.0)
            self.worker = None
        self.close_client()
        self.state = "Not connected"


LINK = LiveLink()
