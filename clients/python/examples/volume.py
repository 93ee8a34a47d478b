#!/usr/bin/env python3
# Example: a volume (paper §4.4): light scattered in a box of voxels, exported in float32.
"""Prints JSON: the grid's size, peak and mean radiance (W/(m^2 sr m)) and lit voxels.

    volume.py cornell.glb --centre 0,1,0 --half-extent 1,1,1 --resolution 32
"""
import json

from example_session import lc, centre_of, open_session, run_to_end

client, sid, args = open_session(
    __doc__, centre=dict(default="0,1,0", help="box centre x,y,z (m)"),
    half_extent=dict(default="1,1,1", help="box half extents x,y,z (m)"),
    resolution=dict(type=int, default=32, help="voxels per edge, [32, 256]"))
tool = client.add_volume(sid, centre_of(args.centre), centre_of(args.half_extent),
                         resolution=args.resolution).tool_id
run_to_end(client, sid)
volume = client.export_volume(sid, tool)
values = lc.volume_radiance(volume)
luminance = [0.2126 * values[i] + 0.7152 * values[i + 1] + 0.0722 * values[i + 2]
             for i in range(0, len(values), 3)]
print(json.dumps({"tool": "volume", "passes": volume.iteration,
                  "resolution": volume.resolution, "max_radiance": volume.max_radiance,
                  "mean_luminance": sum(luminance) / len(luminance),
                  "lit_voxels": sum(1 for v in luminance if v > 0)}))
client.close_session(sid)
