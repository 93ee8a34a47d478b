#!/usr/bin/env bash
# Builds the browser page (web/) into web/dist: `npm ci` when web/node_modules is missing or
# older than package-lock.json, then `npm run build` (protoc-gen-es code generation, type check,
# Vite) when a source is newer than web/dist. Safe to run again; does nothing when up to date.
# Usage: scripts/web-build.sh [--force]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
web="$root/web"

for tool in node npm protoc; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "web-build: '$tool' not found; run scripts/setup-debian.sh" >&2
    exit 1
  fi
done

stamp="$web/node_modules/.package-lock.json"  # npm ci writes it last
if [ ! -f "$stamp" ] || [ "$web/package-lock.json" -nt "$stamp" ]; then
  echo "web-build: npm ci in web/"
  (cd "$web" && npm ci --no-audit --no-fund)
  touch "$stamp"
fi

built="$web/dist/index.html"
if [ "${1:-}" != "--force" ] && [ -f "$built" ] &&
   [ -z "$(find "$web/src" "$web/index.html" "$web/package-lock.json" "$web/vite.config.ts" \
             "$web/tsconfig.json" "$root/proto" -newer "$built" -not -path '*/src/gen/*' -print -quit)" ]; then
  echo "web-build: web/dist is up to date"
  exit 0
fi
echo "web-build: npm run build in web/"
(cd "$web" && npm run build --silent)
touch "$built"
