#!/usr/bin/env python3
# Example: light paths (paper §4.3): where the light arriving at a probe comes from.
"""Prints JSON: the probe's light paths, by decreasing share of its luminous flux.

    light_paths.py cornell.glb --at 0,1,0 --epsilon 0.05 --cluster-by object
"""
import json

from example_session import centre_of, open_session, run_to_end, vec

client, sid, args = open_session(
    __doc__, at=dict(default="0,1,0", help="probe centre x,y,z (m)"),
    epsilon=dict(type=float, default=0.1, help="smallest share shown, [0, 1)"),
    cluster_by=dict(default="interaction", choices=["interaction", "object"]))
tool = client.add_probe(sid, centre_of(args.at), 0.1).tool_id
run_to_end(client, sid)
paths = client.query_light_paths(sid, tool, epsilon=args.epsilon, cluster_by=args.cluster_by)
print(json.dumps({"tool": "light_paths", "passes": paths.iteration, "paths": [
    {"description": p.description, "share": p.share,
     "points": [vec(q.position) for q in p.points]} for p in paths.paths]}, ensure_ascii=False))
client.close_session(sid)
