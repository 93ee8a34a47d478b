#!/usr/bin/env bash
# Fuzzes the server's request handling: configures the clang build in build-fuzz/, builds
# request_fuzz (libFuzzer + ASan + UBSan), writes seeds (one valid message of each request type,
# made with the generated Python modules) and runs libFuzzer for SECONDS (default 60). Exits
# non-zero on a finding; the reproducer is left in build-fuzz/fuzz-artifacts/.
#
# Usage: scripts/fuzz-requests.sh [SECONDS] [libFuzzer flags...]
set -euo pipefail

seconds=${1:-60}
shift $(($# > 0 ? 1 : 0))
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-fuzz
corpus=$build/fuzz-corpus/request
seeds=$build/fuzz-seeds/request
artifacts=$build/fuzz-artifacts/

"$root/scripts/configure-fuzz.sh"
cmake --build "$build" --target request_fuzz lightscope_proto_python

mkdir -p "$corpus" "$seeds" "$artifacts"
PYTHONPATH="$build/proto/python" PYTHONDONTWRITEBYTECODE=1 /usr/bin/python3 - "$seeds" <<'PY'
import sys
from lightscope.v1 import common_pb2 as c, sessions_pb2 as s, events_pb2 as e

seeds = sys.argv[1]
v = lambda x, y, z: c.Vec3(x=x, y=y, z=z)
messages = [
    s.RenderSettings(width=64, height=64, photons_per_iteration=5000, selection=c.Selection(preset="SELECTION_PRESET_CAUSTIC")),
    s.ProbeDefinition(sphere=s.SphereShape(centre=v(0, 1, 0), radius=0.1), resolution=16,
                      selection=c.Selection(expression="L<area_light> S+ D")),
    s.VolumeDefinition(centre=v(0, 1, 0), half_extent=v(1, 1, 1), axis_x=v(1, 0, 0), axis_y=v(0, 1, 0),
                       resolution=32, density=2),
    s.EmitterDefinition(centre=v(0, 1, 0), radius=0.2, max_particles=50, attract=True),
    s.EditSceneRequest(transforms=[s.ObjectTransform(object_id=6, matrix=[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0.1, 0, 1])],
                       materials=[s.MaterialEdit(material_id=1, roughness=0.3)],
                       lights=[s.LightEdit(light_id=0, intensity=3)]),
    e.WatchRequest(session_id="s", frames=e.FrameSubscription(kind="FRAME_KIND_FALSE_COLOUR", encoding="FRAME_ENCODING_PNG",
                                                              quantity="FALSE_COLOUR_QUANTITY_ILLUMINANCE",
                                                              colour_map="COLOUR_MAP_TURBO", logarithmic=True, range_min=1, range_max=100),
                   probes=e.ProbeSubscription(plot=True, plot_subdivisions=2), light_paths=e.LightPathSubscription(epsilon=0.05)),
    c.Camera(position=v(0, 1, 3), forward=v(0, 0, -1), up=v(0, 1, 0), vertical_fov_radians=0.7),
    c.Selection(expression="L (D|G)* S T+ D"),
    # Index 8 is read as kind 0 again (kind % 8): settings whose expression is past both caps.
    s.RenderSettings(width=64, height=64, selection=c.Selection(expression="(" * 3000 + "L" + ")" * 3000)),
]
for kind, m in enumerate(messages):
    open(f"{seeds}/seed{kind}", "wb").write(bytes([kind]) + m.SerializeToString())
PY

"$build/tests/fuzz/request_fuzz" -max_total_time="$seconds" -rss_limit_mb=4096 -timeout=30 \
    -max_len=1048576 \
    -artifact_prefix="$artifacts" -print_final_stats=1 "$@" "$corpus" "$seeds"
