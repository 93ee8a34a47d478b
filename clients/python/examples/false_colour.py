#!/usr/bin/env python3
# Example: false colour (paper §4.1): the image as illuminance (lx) through a colour map, with
# the legend a client draws beside it.
"""Prints JSON: the frame's size, unit, range and ticks, and writes the PNG.

    false_colour.py cornell.glb --colour-map heated_body --logarithmic --output illuminance.png
"""
import json

from example_session import first_event, open_session

client, sid, args = open_session(
    __doc__, colour_map=dict(default="viridis", help="rainbow, heated_body, locs, hue, "
                             "viridis or turbo"),
    logarithmic=dict(action="store_true"),
    output=dict(default="false-colour.png", help="PNG file to write"))
client.resume_session(sid)
frame = first_event(client, sid, "frame", args.passes, frames={
    "kind": "false_colour", "encoding": "png", "quantity": "illuminance",
    "colour_map": args.colour_map, "logarithmic": args.logarithmic})
with open(args.output, "wb") as f:
    f.write(frame.data)
print(json.dumps({"tool": "false_colour", "passes": frame.iteration,
                  "size": [frame.width, frame.height], "unit": frame.unit,
                  "range": [frame.range_min, frame.range_max], "ticks": list(frame.ticks),
                  "legend_bytes": len(frame.legend_rgb), "output": args.output}))
client.close_session(sid)
