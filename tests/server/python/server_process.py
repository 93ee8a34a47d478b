# Owns starting and stopping a real lightscope-server for the Python, example and Blender tests:
# a loopback port it picks itself, its own data directory, the log in a file, "ready" awaited in
# the log; and an address that refuses connections, for tests of a server that is not there.
import contextlib
import os
import re
import signal
import socket
import subprocess
import time


@contextlib.contextmanager
def refusing_address():
    """A loopback address that refuses connections while the block runs: its port is bound here
    and never listened on, so no other process can take it meanwhile."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        yield "127.0.0.1:%d" % s.getsockname()[1]


class ServerProcess:
    """The real lightscope-server (the binary `server`, default $LIGHTSCOPE_SERVER) on a loopback
    port it picks itself (port 0, read back from what it prints: a port found free here could be
    taken by another test before the server binds it); its output goes to DATA_DIR.log. start()
    again after stop() restarts it on the same data directory (and a new port unless `port` is
    given)."""

    def __init__(self, data_dir, *extra, server=None):
        self.server = server or os.environ["LIGHTSCOPE_SERVER"]
        self.data_dir = data_dir
        self.extra = list(extra)
        self.process = None
        self.port = None

    def start(self, timeout=20.0, port=None):
        self.port, self.address = None, None
        self.log_path = os.path.join(self.data_dir + ".log")
        log = open(self.log_path, "a")
        self.log_start = log.tell()  # a restart appends: look for "ready" after this
        self.process = subprocess.Popen(
            [self.server, "--data-dir", self.data_dir, "--listen", "127.0.0.1:%d" % (port or 0),
             "--http", ""]
            + self.extra, stdout=log, stderr=subprocess.STDOUT)
        log.close()
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise AssertionError("lightscope-server exited with %d:\n%s"
                                     % (self.process.returncode, self.log()))
            output = self.log()[self.log_start:]
            if "lightscope-server: ready" in output:
                self.port = int(re.search(r"gRPC on 127\.0\.0\.1:(\d+)", output).group(1))
                self.address = "127.0.0.1:%d" % self.port
                return self
            time.sleep(0.02)
        raise AssertionError("lightscope-server not ready after %.0f s:\n%s"
                             % (timeout, self.log()))

    def log(self):
        with open(self.log_path) as f:
            return f.read()

    def alive(self):
        return self.process is not None and self.process.poll() is None

    def stop(self, kill=False):
        """SIGTERM, as an operator stops it (SIGKILL, as a crash, with kill=True); returns the
        exit code."""
        if self.process is None:
            return None
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGKILL if kill else signal.SIGTERM)
            try:
                self.process.wait(15)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        code, self.process = self.process.returncode, None
        return code
