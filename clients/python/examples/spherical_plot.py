#!/usr/bin/env python3
# Example: the spherical plot (paper §4.2): a probe's incoming radiance as a displaced sphere,
# written as a Wavefront OBJ with vertex colours (chroma).
"""Prints JSON: the plot's vertex and triangle counts and the OBJ file written.

    spherical_plot.py cornell.glb --at 0,1,0 --subdivisions 3 --output plot.obj
"""
import json

from example_session import centre_of, first_event, open_session

client, sid, args = open_session(
    __doc__, at=dict(default="0,1,0", help="probe centre x,y,z (m)"),
    subdivisions=dict(type=int, default=3, help="geodesic level, [0, 6]"),
    output=dict(default="plot.obj", help="OBJ file to write"))
tool = client.add_probe(sid, centre_of(args.at), 0.1).tool_id
client.resume_session(sid)
probe = first_event(client, sid, "probe", args.passes,
                    probes={"plot": True, "plot_subdivisions": args.subdivisions})
plot = probe.plot
with open(args.output, "w") as f:
    for i in range(0, len(plot.positions), 3):
        f.write("v %g %g %g %g %g %g\n" % (tuple(plot.positions[i:i + 3])
                                           + tuple(plot.colours[i:i + 3])))
    for i in range(0, len(plot.indices), 3):
        f.write("f %d %d %d\n" % tuple(v + 1 for v in plot.indices[i:i + 3]))
print(json.dumps({"tool": "spherical_plot", "passes": probe.iteration,
                  "vertices": len(plot.positions) // 3, "triangles": len(plot.indices) // 3,
                  "output": args.output}))
client.close_session(sid)
