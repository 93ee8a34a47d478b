# Owns the change of axes between Blender (Z up) and glTF, the server's frame (Y up), as the glTF
# exporter applies it (export_yup): glTF (x, y, z) = Blender (x, z, -y). No bpy: plain tuples,
# mathutils-free matrices and numpy arrays, so it is usable on the stream threads.
import numpy

# Rows of the 3x3 matrix C that takes a Blender vector to glTF: C @ v.
TO_GLTF = numpy.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


def to_gltf(v):
    """A Blender point or direction -> the glTF (server) one, as a tuple."""
    x, y, z = v
    return (x, z, -y)


def to_gltf_matrix(m):
    """A 4x4 Blender-space affine matrix (rows; a mathutils.Matrix or nested lists) -> the
    same transform in glTF space, C M C^-1, as 16 floats column-major (EditScene's form)."""
    c = numpy.identity(4)
    c[:3, :3] = TO_GLTF
    out = c @ numpy.array([list(row) for row in m], dtype=float) @ c.T  # C^-1 = C^T
    return [float(v) for v in out.T.reshape(16)]


def points_to_blender(flat):
    """xyz xyz ... in glTF space (a sequence of floats) -> an (n, 3) float32 array in
    Blender space: Blender (x, y, z) = glTF (x, -z, y)."""
    p = numpy.asarray(flat, dtype=numpy.float32).reshape(-1, 3)
    return numpy.stack((p[:, 0], -p[:, 2], p[:, 1]), axis=1)
