#!/usr/bin/env bash
# Installs every build, test and run dependency of Lightscope from Debian 12 packages.
# Idempotent and non-interactive: does nothing when everything is already installed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang libclang-rt-14-dev
  libembree-dev
  libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler
  libtinygltf-dev
  libopenimageio-dev openimageio-tools fonts-dejavu-core
  libopenvdb-dev libboost-iostreams-dev
  libspdlog-dev libcli11-dev libcpp-httplib-dev
  ocl-icd-opencl-dev opencl-headers pocl-opencl-icd
  libgtest-dev nlohmann-json3-dev python3 python3-grpcio python3-protobuf
  blender python3-numpy
  chromium
)

# Node.js with npm (the Node client test): this machine kind ships NodeSource's Node 20, which
# bundles npm and conflicts with Debian's npm package, so Debian's are installed only without it.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages are installed"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
# Blender (the add-on's headless test) is not built for every architecture: without it the test
# reports itself skipped, and everything else is still installed.
if [[ " ${missing[*]} " == *" blender "* ]] && ! apt-cache show blender >/dev/null 2>&1; then
  echo "setup: Debian package blender is not available here; the Blender add-on test is skipped"
  available=()
  for p in "${missing[@]}"; do [ "$p" = blender ] || available+=("$p"); done
  missing=("${available[@]}")
fi
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
