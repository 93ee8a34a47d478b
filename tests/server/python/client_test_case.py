# Owns what the Python client tests share: the deadlines, the test server with clients that
# keep them, status assertions on grpc errors (unary and streaming) and waiting for a session
# to finish.
import time
import unittest

import grpc

import lightscope_client as lc
import server_process

CALL_TIMEOUT = 20.0   # s, every unary call
WATCH_TIMEOUT = 30.0  # s, longest a Watch loop may wait for the final state


class TestServer(server_process.ServerProcess):
    """The real server, with clients that take the tests' deadline."""

    def client(self, token=None):
        return lc.Client(self.address, token=token, timeout=CALL_TIMEOUT)


class ClientTestCase(unittest.TestCase):
    def assertStatus(self, code, fn, *args, **kwargs):
        """fn(...) raises grpc.RpcError with `code`; returns its details."""
        with self.assertRaises(grpc.RpcError) as cm:
            result = fn(*args, **kwargs)
            if isinstance(result, lc.WatchStream):  # a stream fails when read
                next(result)
        self.assertEqual(cm.exception.code(), code, cm.exception.details())
        return cm.exception.details()

    def wait_finished(self, client, session_id, timeout=WATCH_TIMEOUT):
        """Polls GetSession until the session reached max_iterations; returns its info."""
        deadline = time.monotonic() + timeout
        while True:
            info = client.get_session(session_id)
            if info.state == lc.pb.sessions.SESSION_STATE_FINISHED:
                return info
            self.assertLess(time.monotonic(), deadline, "session %s did not finish" % session_id)
            time.sleep(0.02)
