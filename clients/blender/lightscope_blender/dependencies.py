# Owns finding the Lightscope Python client and its generated gRPC modules without pip: the
# add-on's own vendor/ folder (what make_zip.py bundles), else the folders named by
# LIGHTSCOPE_CLIENT_PATH (holding lightscope_client/) and LIGHTSCOPE_PYTHON_PROTO (holding
# lightscope/v1/*_pb2*.py). grpcio and protobuf come from Blender's Python (Debian:
# python3-grpcio python3-protobuf).
import os
import sys

VENDOR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "vendor")

_client = None
_error = None


def client_module():
    """The lightscope_client module, or None with the reason in error()."""
    global _client, _error
    if _client is None and _error is None:
        for folder in (VENDOR, os.environ.get("LIGHTSCOPE_CLIENT_PATH")):
            if folder and os.path.isdir(folder) and folder not in sys.path:
                sys.path.insert(0, folder)
        try:
            import lightscope_client
            _client = lightscope_client
        except ImportError as e:
            _error = ("Lightscope client not found (%s). Install the add-on from the zip that "
                      "clients/blender/make_zip.py builds, or set LIGHTSCOPE_CLIENT_PATH and "
                      "LIGHTSCOPE_PYTHON_PROTO." % e)
    return _client


def error():
    client_module()
    return _error
