#!/usr/bin/env python3
# Example: a sphere probe (paper §3.2): irradiance and illuminance at a point, and its cube map.
"""Prints JSON: the probe's irradiance (W/m^2, RGB), illuminance (lx) and its brightest texel.

    probe.py cornell.glb --server 127.0.0.1:50051 --at 0,1,0 --radius 0.1
"""
import json

from example_session import lc, centre_of, open_session, run_to_end

client, sid, args = open_session(
    __doc__, at=dict(default="0,1,0", help="probe centre x,y,z (m)"),
    radius=dict(type=float, default=0.1, help="m"))
tool = client.add_probe(sid, centre_of(args.at), args.radius, resolution=16).tool_id
run_to_end(client, sid)
probe = client.export_probe(sid, tool)
radiance = lc.probe_radiance(probe)
texel = max(range(len(radiance) // 3), key=lambda i: sum(radiance[3 * i:3 * i + 3]))
print(json.dumps({
    "tool": "probe", "passes": probe.iteration, "photons_emitted": probe.photons_emitted,
    "irradiance_W_per_m2": [probe.irradiance.r, probe.irradiance.g, probe.irradiance.b],
    "illuminance_lx": probe.illuminance_lux,
    "brightest_texel": {"face": "+X -X +Y -Y +Z -Z".split()[texel // probe.resolution ** 2],
                        "radiance_W_per_m2_sr": list(radiance[3 * texel:3 * texel + 3])}}))
client.close_session(sid)
