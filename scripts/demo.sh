#!/usr/bin/env bash
# The main job: installs what is missing, builds, and starts the render server with the built-in
# demo scene (Cornell box with a mirror box and a glass sphere) stored and a session rendering
# it. Prints the gRPC and HTTP addresses and the session id; stop it with Ctrl-C.
# Arguments go to lightscope-server (see `build/server/lightscope-server --help`).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup-debian.sh"
"$root/scripts/build.sh" "$root/build" -DLIGHTSCOPE_TESTS=OFF -DLIGHTSCOPE_BENCHMARKS=OFF
mkdir -p "$root/out"
echo "demo: watch it with   build/clients/cli/lightscope watch SESSION --frames out/frames --count 10"
echo "demo: or render once: build/clients/cli/lightscope render demo -o out/demo.png"
exec "$root/build/server/lightscope-server" --demo --data-dir "$root/out/server-data" "$@"
