# Owns turning Watch events into ready-to-copy data on the stream thread (no bpy): frames and
# cube maps as Blender image pixels (RGBA float32, row 0 at the bottom), light paths, spherical
# plots and particle trails in Blender's axes, volumes as .vdb files. The main thread's timer
# only copies these into Blender data, which keeps it within a few milliseconds.
import dataclasses

import numpy

from . import axes, encodings, volume_files

MIN_TRAIL_FLOATS = 2 * 3  # two points, xyz each: the shortest trail drawn as a polyline


@dataclasses.dataclass
class Decoded:
    """One event, decoded. `scene_version` is the newest scene version the stream had announced
    when the event arrived (events come in order, so a result stamped with version v was
    computed after edit v landed)."""
    kind: str              # "frame", "probe", "light_paths", "volume", "particles", ...
    tool_id: int
    iteration: int
    scene_version: int
    data: object


@dataclasses.dataclass
class Path:
    description: str
    share: float
    points: numpy.ndarray   # (n, 3) Blender space, from the farthest interaction to the probe
    chroma: list            # (r, g, b) per segment, largest component 1


@dataclasses.dataclass
class ProbeResult:
    irradiance: tuple       # W/m^2, RGB
    illuminance_lux: float
    cube_map: object        # None or (width, height, RGBA float32 flat) of the six faces in a row
    plot: object            # None or (positions (n, 3), colours (n, 3), indices (m,))


def rgba_rows_up(rgb, width, height):
    """Row-0-at-top RGB (flat) -> flat RGBA float32 with row 0 at the bottom (Blender's)."""
    img = numpy.asarray(rgb, dtype=numpy.float32).reshape(height, width, 3)[::-1]
    out = numpy.ones((height, width, 4), dtype=numpy.float32)
    out[:, :, :3] = img
    return out.reshape(-1)


def cube_map_strip(radiance, resolution):
    """Faces +X -X +Y -Y +Z -Z (each resolution^2 RGB texels, row 0 at the top) -> one image of
    the six side by side, left to right: (width, height, flat RGBA)."""
    faces = numpy.asarray(radiance, dtype=numpy.float32).reshape(6, resolution, resolution, 3)
    strip = numpy.concatenate(list(faces), axis=1)  # (res, 6 res, 3)
    return 6 * resolution, resolution, rgba_rows_up(strip.reshape(-1), 6 * resolution,
                                                    resolution)


class EventDecoder:
    """The EventPump's prepare(): call it on the stream thread for each event, in order."""

    def __init__(self):
        self.scene_version = 0
        self.volumes = volume_files.VolumeFiles()

    def __call__(self, event):
        kind = event.WhichOneof("event")
        body = getattr(event, kind)
        if kind in ("scene_changed", "frame", "progress"):
            self.scene_version = max(self.scene_version, body.scene_version)
        decode = getattr(self, "_" + kind, None)
        data = decode(body) if decode else body
        return Decoded(kind, getattr(body, "tool_id", 0), getattr(body, "iteration", 0),
                       self.scene_version, data)

    @staticmethod
    def _frame(frame):
        if frame.encoding != encodings.events().FRAME_ENCODING_HALF:  # as link.py subscribes
            raise ValueError("frame encoding %d; the add-on subscribes to half" % frame.encoding)
        rgb = numpy.frombuffer(frame.data, dtype=encodings.HALF).astype(numpy.float32)
        if rgb.size != frame.width * frame.height * 3:
            raise ValueError("half frame of %dx%d holds %d values"
                             % (frame.width, frame.height, rgb.size))
        return frame.width, frame.height, rgba_rows_up(rgb, frame.width, frame.height)

    @staticmethod
    def _light_paths(paths):
        out = []
        for p in paths.paths:
            points = axes.points_to_blender(
                [c for q in p.points for c in (q.position.x, q.position.y, q.position.z)])
            out.append(Path(p.description, p.share, points,
                            [(c.r, c.g, c.b) for c in p.segment_chroma]))
        return out

    @staticmethod
    def _probe(update):
        cube = None
        if update.radiance:
            half = update.radiance_encoding == encodings.events().RADIANCE_ENCODING_HALF
            dtype = encodings.HALF if half else encodings.FLOAT32
            cube = cube_map_strip(numpy.frombuffer(update.radiance, dtype=dtype),
                                  update.resolution)
        plot = None
        if update.plot.indices:
            plot = (axes.points_to_blender(update.plot.positions),
                    numpy.asarray(update.plot.colours, dtype=numpy.float32).reshape(-1, 3),
                    numpy.asarray(update.plot.indices, dtype=numpy.int32))
        irr = update.irradiance
        return ProbeResult((irr.r, irr.g, irr.b), update.illuminance_lux, cube, plot)

    def _volume(self, update):
        return self.volumes(update)

    @staticmethod
    def _particles(states):
        return [axes.points_to_blender(p.trail) for p in states.particles
                if len(p.trail) >= MIN_TRAIL_FLOATS]
