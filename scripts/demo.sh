#!/usr/bin/env bash
# The main job: installs what is missing, builds, and renders the built-in demo scene
# (Cornell box with a mirror box and a glass sphere) to out/demo.png and out/demo.exr.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup-debian.sh"
"$root/scripts/build.sh" "$root/build" -DLIGHTSCOPE_TESTS=OFF
mkdir -p "$root/out"
"$root/build/clients/cli/lightscope" render demo -o "$root/out/demo.exr" -o "$root/out/demo.png" "$@"
echo "demo image: $root/out/demo.png (linear radiance: $root/out/demo.exr)"
