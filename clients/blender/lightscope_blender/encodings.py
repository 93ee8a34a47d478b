# Owns the wire encodings of the Watch events as the add-on decodes them: their enums, from the
# generated lightscope.v1 events module (through the client's pb), the numpy dtypes of binary16
# and float32 payloads, and the parameters of the volumes' log8 code. No bpy.
from . import dependencies

HALF = "<f2"     # little-endian binary16: FRAME_ENCODING_HALF, RADIANCE_ENCODING_HALF
FLOAT32 = "<f4"  # little-endian float32: RADIANCE_ENCODING_FLOAT32, VOLUME_ENCODING_FLOAT32

# VOLUME_ENCODING_LOG8_ZLIB (proto/lightscope/v1/events.proto): code 0 is no light, code v > 0
# is max_radiance x 2^(LOG8_STOPS (v / LOG8_TOP - 1)). server/event_builder.cpp encodes and
# decodes it with the same stops (kLog8Stops) and top code (its 255).
LOG8_STOPS = 16.0
LOG8_TOP = 255


def events():
    """The generated lightscope.v1 events module, whose enums (FRAME_ENCODING_HALF, ...) name
    the encodings. The client is there whenever a stream is (link.start_watch needs it)."""
    return dependencies.client_module().pb.events
