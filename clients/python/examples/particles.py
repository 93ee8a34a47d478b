#!/usr/bin/env python3
# Example: particle flow (paper §4.5): particles spawned in a sphere drift with the light.
"""Prints JSON: how many particles live, were spawned, and their mean trail length (m).

    particles.py cornell.glb --centre 0,1,0 --radius 0.2 --attract
"""
import json
import math

from example_session import centre_of, first_event, open_session

client, sid, args = open_session(
    __doc__, centre=dict(default="0,1,0", help="emitter centre x,y,z (m)"),
    radius=dict(type=float, default=0.2, help="m"),
    attract=dict(action="store_true", help="move towards the lights"))
tool = client.add_emitter(sid, centre_of(args.centre), args.radius, attract=args.attract,
                          max_particles=200).tool_id
client.resume_session(sid)
states = first_event(client, sid, "particles", args.passes, particles={})


def trail_length(trail):
    points = [trail[i:i + 3] for i in range(0, len(trail), 3)]
    return sum(math.dist(a, b) for a, b in zip(points, points[1:]))


lengths = [trail_length(p.trail) for p in states.particles]
print(json.dumps({"tool": "particles", "passes": states.iteration,
                  "alive": len(states.particles), "spawned": states.spawned,
                  "mean_trail_m": sum(lengths) / max(1, len(lengths))}))
client.close_session(sid)
