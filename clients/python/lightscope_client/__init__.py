# The Python client package for the Lightscope render server (lightscope.v1 gRPC API).
"""Lightscope Python client: a thin, documented wrapper over the generated gRPC stubs.

See client.py for the details (where the generated modules come from, threading in Blender).
"""

from .client import (
    Client,
    EventPump,
    LocalFile,
    Upload,
    WatchStream,
    build,
    camera,
    decode_float,
    decode_half,
    enum_number,
    enum_word,
    enum_word_of,
    event_key,
    frame_pixels,
    missing_ranges,
    pb,
    probe_definition,
    probe_faces,
    probe_radiance,
    rgb,
    to_half_precision,
    to_selection,
    vec3,
    volume_radiance,
)

__all__ = [
    "Client",
    "EventPump",
    "LocalFile",
    "Upload",
    "WatchStream",
    "build",
    "camera",
    "decode_float",
    "decode_half",
    "enum_number",
    "enum_word",
    "enum_word_of",
    "event_key",
    "frame_pixels",
    "missing_ranges",
    "pb",
    "probe_definition",
    "probe_faces",
    "probe_radiance",
    "rgb",
    "to_half_precision",
    "to_selection",
    "vec3",
    "volume_radiance",
]
