"""Reads the RGB channels of a scanline OpenEXR file (uncompressed, ZIPS or ZIP; half or float),
which is what Lightscope and Blender write, into a numpy array, so that the reference test needs
no image library beyond numpy."""

import struct
import zlib

import numpy

_COMPRESSIONS = {0: 1, 2: 1, 3: 16}   # compression code -> scanlines per chunk (none, ZIPS, ZIP)
_TYPES = {1: numpy.float16, 2: numpy.float32}


def _attributes(data):
    """The header attributes {name: (type, bytes)} and the offset just past the header."""
    pos, out = 8, {}
    while data[pos] != 0:
        name_end = data.index(b"\0", pos)
        type_end = data.index(b"\0", name_end + 1)
        (size,) = struct.unpack_from("<i", data, type_end + 1)
        start = type_end + 5
        out[data[pos:name_end].decode()] = (data[name_end + 1:type_end].decode(),
                                            data[start:start + size])
        pos = start + size
    return out, pos + 1


def _channels(chlist):
    """[(name, numpy dtype)] in file order (the order of the pixel data)."""
    pos, out = 0, []
    while chlist[pos] != 0:
        end = chlist.index(b"\0", pos)
        (pixel_type,) = struct.unpack_from("<i", chlist, end + 1)
        if pixel_type not in _TYPES:
            raise ValueError(f"EXR channel type {pixel_type} is not half or float")
        out.append((chlist[pos:end].decode(), _TYPES[pixel_type]))
        pos = end + 17
    return out


def _unzip(block, size):
    """OpenEXR's ZIP: zlib, then a delta predictor, then the two byte halves interleaved."""
    if len(block) == size:
        return block                                 # stored uncompressed
    t = numpy.frombuffer(zlib.decompress(block), numpy.uint8)
    t = numpy.cumsum(t.astype(numpy.int64) - 128) + 128
    t = (t % 256).astype(numpy.uint8)
    half = (len(t) + 1) // 2
    out = numpy.empty_like(t)
    out[0::2], out[1::2] = t[:half], t[half:]
    return out.tobytes()


def read_rgb(path):
    """The image as a float64 array of shape (height, width, 3), top row first."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"\x76\x2f\x31\x01":
        raise ValueError(f"{path}: not an OpenEXR file")
    if struct.unpack_from("<i", data, 4)[0] & 0x1a00:  # tiled, deep, multi-part (long names: fine)
        raise ValueError(f"{path}: tiled, deep or multi-part EXR is not supported")
    attrs, pos = _attributes(data)
    compression = attrs["compression"][1][0]
    if compression not in _COMPRESSIONS:
        raise ValueError(f"{path}: EXR compression {compression} is not supported")
    x0, y0, x1, y1 = struct.unpack("<4i", attrs["dataWindow"][1])
    width, height = x1 - x0 + 1, y1 - y0 + 1
    channels = _channels(attrs["channels"][1])
    lines = _COMPRESSIONS[compression]
    chunks = (height + lines - 1) // lines
    offsets = struct.unpack_from(f"<{chunks}Q", data, pos)
    planes = {name: numpy.empty((height, width)) for name, _ in channels}
    for offset in offsets:
        y, size = struct.unpack_from("<ii", data, offset)
        rows = min(lines, y1 + 1 - y)
        row_bytes = sum(width * numpy.dtype(t).itemsize for _, t in channels)
        block = data[offset + 8:offset + 8 + size]
        raw = block if compression == 0 else _unzip(block, rows * row_bytes)
        at = 0
        for r in range(rows):
            for name, dtype in channels:
                n = width * numpy.dtype(dtype).itemsize
                planes[name][y - y0 + r] = numpy.frombuffer(raw[at:at + n], dtype)
                at += n
    return numpy.stack([planes[c] for c in "RGB"], axis=-1)
