#!/usr/bin/env bash
# Installs the npm packages of the Node client test (tests/server/node: @grpc/grpc-js and
# @grpc/proto-loader, pinned by its package-lock.json) with `npm ci`. Idempotent: does nothing
# when node_modules is at least as new as package-lock.json. Fails when node or npm is missing.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir="$root/tests/server/node"

for tool in node npm; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "npm-install: '$tool' not found; install Node.js 20 with npm (scripts/setup-debian.sh)" >&2
    exit 1
  fi
done

# npm ci writes node_modules/.package-lock.json last, so it marks a finished install.
stamp="$dir/node_modules/.package-lock.json"
if [ -f "$stamp" ] && [ ! "$dir/package-lock.json" -nt "$stamp" ] &&
   [ ! "$dir/package.json" -nt "$stamp" ]; then
  echo "npm-install: tests/server/node/node_modules is up to date"
  exit 0
fi
echo "npm-install: npm ci in tests/server/node"
(cd "$dir" && npm ci --no-audit --no-fund)
touch "$stamp"
