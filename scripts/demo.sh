#!/usr/bin/env bash
# The main job: installs what is missing, builds, and starts the render server with the built-in
# demo scene (Cornell box with a mirror box and a glass sphere) stored and a session rendering
# it, with the browser page (web/, built into web/dist) on the HTTP port. Prints the page's URL
# (http://127.0.0.1:8080/ by default: it opens the demo session), the gRPC address and the
# session id; stop it with Ctrl-C.
# Arguments go to lightscope-server (see `build/server/lightscope-server --help`).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup-debian.sh"
"$root/scripts/build.sh" "$root/build" -DLIGHTSCOPE_TESTS=OFF -DLIGHTSCOPE_BENCHMARKS=OFF
"$root/scripts/web-build.sh"
mkdir -p "$root/out"
echo "demo: open the page the server prints below (open http://HOST:PORT/ in a browser)"
echo "demo: or watch from a shell: build/clients/cli/lightscope watch SESSION --frames out/frames --count 10"
exec "$root/build/server/lightscope-server" --demo --data-dir "$root/out/server-data" \
  --web-root "$root/web/dist" "$@"
