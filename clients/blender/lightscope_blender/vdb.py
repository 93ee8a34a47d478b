# Owns writing a volume tool's grid as an OpenVDB file (format 224, uncompressed, one float
# grid "density" = luminance and one vec3 grid "color" = RGB radiance, W/(m^2 sr m)) in pure
# numpy, so that Blender loads it as a Volume object: Debian's Blender has no OpenVDB module.
# The tree is OpenVDB's standard 5-4-3 one; only leaves holding light are written.
import struct
import uuid

import numpy

MAGIC = 0x56444220          # "VDB "
FILE_VERSION = 224
LIBRARY_VERSION = (10, 0)
NO_MASK_AND_ALL_VALS = 6     # per value array: no mask compression, every value follows
LEAF, NODE4, NODE5 = 8, 128, 4096   # voxels per edge of a leaf, an internal node, a root child


def _string(s):
    data = s.encode("utf-8")
    return struct.pack("<I", len(data)) + data


def _metadata(entries):
    """A MetaMap: (name, type name, value bytes) entries."""
    out = struct.pack("<I", len(entries))
    for name, type_name, value in entries:
        out += _string(name) + _string(type_name) + struct.pack("<I", len(value)) + value
    return out


def _mask(bits, size):
    """A NodeMask of `size` bits with the given offsets on, as OpenVDB saves it: 64-bit words,
    little-endian, bit n in word n / 64 at position n % 64."""
    on = numpy.zeros(size, dtype=bool)
    on[list(bits)] = True
    return numpy.packbits(on, bitorder="little").tobytes()


def _values(array):
    return struct.pack("<b", NO_MASK_AND_ALL_VALS) + array.tobytes()


def _offset(x, y, z, child_edge, log2_dim):
    """Offset of the child holding (x, y, z) in a node with 2^log2_dim children per edge."""
    n = (1 << log2_dim) - 1
    return ((((x // child_edge) & n) << (2 * log2_dim)) | (((y // child_edge) & n) << log2_dim)
            | ((z // child_edge) & n))


def _tree(grid, channels, zero):
    """Topology and buffers of a tree holding grid[x, y, z(, c)] (index space from 0, at most
    4096 per edge: one root child), the voxels with a non-zero channel active."""
    dtype = "<f4"
    active = (numpy.abs(grid).max(axis=-1) if channels > 1 else grid) > 0
    leaves = [tuple(int(c) for c in o) for o in
              numpy.unique(numpy.argwhere(active) // LEAF, axis=0) * LEAF]
    by_node4 = {}  # each internal node's leaves
    for o in leaves:
        by_node4.setdefault(tuple(c // NODE4 * NODE4 for c in o), []).append(o)
    nodes4 = sorted(by_node4)
    shape = (LEAF, LEAF, LEAF) + ((channels,) if channels > 1 else ())
    # bytearrays: appending to bytes copies all written so far, quadratic in the leaves.
    topology = bytearray(struct.pack("<i", 1))  # one buffer
    topology += zero.tobytes() + struct.pack("<II", 0, 1 if leaves else 0)
    buffers = bytearray()
    if not leaves:
        return bytes(topology), bytes(buffers)
    topology += struct.pack("<iii", 0, 0, 0)  # the one root child (n <= 4096)
    topology += _mask([_offset(*o, NODE4, 5) for o in nodes4], 32 ** 3)
    topology += _mask([], 32 ** 3)
    topology += _values(numpy.zeros((32 ** 3,) + shape[3:], dtype=dtype))
    for origin4 in nodes4:
        mine = by_node4[origin4]
        topology += _mask([_offset(*o, LEAF, 4) for o in mine], 16 ** 3)
        topology += _mask([], 16 ** 3)
        topology += _values(numpy.zeros((16 ** 3,) + shape[3:], dtype=dtype))
        for x, y, z in sorted(mine, key=lambda o: _offset(*o, LEAF, 4)):
            block = numpy.zeros(shape, dtype=dtype)
            part = grid[x:x + LEAF, y:y + LEAF, z:z + LEAF]
            block[:part.shape[0], :part.shape[1], :part.shape[2]] = part
            on = numpy.zeros((LEAF,) * 3, dtype=bool)
            on[:part.shape[0], :part.shape[1], :part.shape[2]] = active[x:x + LEAF, y:y + LEAF,
                                                                        z:z + LEAF]
            mask = numpy.packbits(on.reshape(-1), bitorder="little").tobytes()
            topology += mask
            buffers += mask
            buffers += _values(block.reshape(-1))
    return bytes(topology), bytes(buffers)


def _grid(name, type_name, value_type, grid_class, index_to_world, tree):
    """One grid as (descriptor header, body: compression flags, metadata and transform,
    topology and buffers, the body's size); write() puts the stream offsets between them."""
    head = _string(name) + _string(type_name) + _string("")
    body = struct.pack("<I", 0)  # no compression
    body += _metadata([("class", "string", grid_class.encode()),
                       ("file_compression", "string", b"none"),
                       ("is_saved_as_half_float", "bool", b"\0"),
                       ("name", "string", name.encode()),
                       ("value_type", "string", value_type.encode())])
    body += _string("AffineMap") + index_to_world.astype("<f8").tobytes()
    topology, buffers = tree
    return head, body, topology + buffers, len(body)


def write(path, grid_rgb, index_to_world, metadata=()):
    """Writes grid_rgb[x, y, z, rgb] (float32, linear Rec.709) as "density" (its luminance) and
    "color" (RGB). index_to_world: 4x4 row-vector matrix (world = [i j k 1] @ M), in the
    caller's axes."""
    rgb = numpy.ascontiguousarray(grid_rgb, dtype=numpy.float32)
    if max(rgb.shape[:3]) > NODE5:
        raise ValueError("a grid of %s voxels does not fit one root child" % (rgb.shape[:3],))
    luminance = rgb @ numpy.array([0.2126, 0.7152, 0.0722], dtype=numpy.float32)
    grids = [
        _grid("density", "Tree_float_5_4_3", "float", "fog volume", index_to_world,
              _tree(luminance, 1, numpy.float32(0))),
        _grid("color", "Tree_vec3s_5_4_3", "vec3s", "unknown", index_to_world,
              _tree(rgb, 3, numpy.zeros(3, dtype=numpy.float32))),
    ]
    out = bytearray(struct.pack("<qIIIB", MAGIC, FILE_VERSION, *LIBRARY_VERSION, 1))
    out += str(uuid.uuid4()).encode("ascii")
    out += _metadata([(k, "string", v.encode("utf-8")) for k, v in metadata])
    out += struct.pack("<i", len(grids))
    for head, body, data, body_bytes in grids:
        out += head
        grid_pos = len(out) + 24
        block_pos = grid_pos + body_bytes
        end_pos = block_pos + len(data)
        out += struct.pack("<qqq", grid_pos, block_pos, end_pos) + body + data
    with open(path, "wb") as f:
        f.write(out)
