# Owns the add-on's request thread: unary gRPC calls (upload, session, edits, tools) run here in
# order, never on Blender's main thread; their results come back through deliver(), which the
# main thread's timer calls, so completion callbacks may touch bpy.
import queue
import threading


class RequestWorker:
    """A daemon thread running submitted jobs one at a time."""

    def __init__(self):
        self._jobs = queue.Queue()
        self._done = queue.Queue()
        self._thread = threading.Thread(target=self._run, name="lightscope-requests",
                                        daemon=True)
        self._thread.start()
        self.busy = 0  # jobs submitted and not yet delivered (main thread only)

    def submit(self, job, on_done=None, on_error=None):
        """Runs job() on the worker; later, on the main thread in deliver(), on_done(result)
        or on_error(exception)."""
        self.busy += 1
        self._jobs.put((job, on_done, on_error))

    def _run(self):
        while True:
            item = self._jobs.get()
            if item is None:
                return
            job, on_done, on_error = item
            try:
                self._done.put((on_done, job(), None, on_error))
            except Exception as e:  # grpc.RpcError or a bad request: reported, never fatal
                self._done.put((on_done, None, e, on_error))

    def deliver(self):
        """Main thread: runs the callbacks of finished jobs. Returns how many finished."""
        count = 0
        while True:
            try:
                on_done, result, error, on_error = self._done.get_nowait()
            except queue.Empty:
                return count
            self.busy -= 1
            count += 1
            if error is not None:
                if on_error is not None:
                    on_error(error)
            elif on_done is not None:
                on_done(result)

    def stop(self, timeout=5.0):
        """Lets queued jobs finish (up to `timeout` s), then ends the thread."""
        self._jobs.put(None)
        self._thread.join(timeout)
