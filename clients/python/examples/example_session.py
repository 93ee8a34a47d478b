# Owns what every example shares: the command line (server, token, scene file, photons,
# passes), the connection, the upload and a session that renders a few passes and stops.
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

import lightscope_client as lc  # noqa: E402


def open_session(description, **extra_args):
    """Parses the command line, uploads the scene and opens a paused session of --passes
    passes. extra_args: more argparse options, name -> dict(type=..., default=..., help=...).
    Returns (client, session_id, args); resume the session once the tools are added."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("scene", help="glTF or GLB file (the CLI writes one: lightscope "
                        "demo-scene -o cornell.glb)")
    parser.add_argument("--server", default="127.0.0.1:50051", help="host:port")
    parser.add_argument("--token", default=os.environ.get("LIGHTSCOPE_TOKEN"),
                        help="bearer token (default $LIGHTSCOPE_TOKEN)")
    parser.add_argument("--photons", type=int, default=100000, help="photons per pass")
    parser.add_argument("--passes", type=int, default=8, help="photon passes")
    for name, options in extra_args.items():
        parser.add_argument("--" + name.replace("_", "-"), **options)
    args = parser.parse_args()
    client = lc.Client(args.server, token=args.token)
    scene = client.upload([args.scene])
    session = client.create_session(scene.scene_id, start_paused=True, width=64, height=64,
                                    photons_per_iteration=args.photons,
                                    max_iterations=args.passes)
    return client, session.session_id, args


def first_event(client, session_id, field, passes, **subscription):
    """The first event of Watch field `field` ("probe", "volume", ...) at iteration `passes`."""
    with client.watch(session_id, timeout=120, **subscription) as stream:
        for event in stream:
            if event.HasField(field) and getattr(event, field).iteration >= passes:
                return getattr(event, field)
    raise RuntimeError("the stream ended before iteration %d" % passes)


def vec(v):
    return [round(v.x, 6), round(v.y, 6), round(v.z, 6)]


def run_to_end(client, session_id, timeout=120.0):
    """Resumes the session and waits until it has made all its passes."""
    client.resume_session(session_id)
    deadline = time.monotonic() + timeout
    while client.get_session(session_id).state != lc.pb.sessions.SESSION_STATE_FINISHED:
        if time.monotonic() > deadline:
            raise RuntimeError("session %s did not finish in %.0f s" % (session_id, timeout))
        time.sleep(0.05)


def centre_of(text):
    return [float(v) for v in text.split(",")]
