#!/usr/bin/env bash
# GPU check for a lent machine (issue 12): builds what it needs (no network), runs the OpenCL
# kernel and parity tests and the backend and frame benchmarks, and prints one JSON document on
# stdout (progress goes to stderr). With no OpenCL GPU it says so in one line and tests the
# kernels on PoCL instead; it exits 0 either way unless a build or a test fails.
# Usage: tests/device/run.sh [BUILD_DIR]   (default build-device; about 5 minutes with a build)
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-"$root/build-device"}
log="$build/device-run.log"
mkdir -p "$build"
: >"$log"
start=$(date +%s)

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
echo "building in $build (log: $log)" >&2
if ! cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
    >>"$log" 2>&1 ||
    ! cmake --build "$build" --parallel "$(nproc)" --target flat_bvh_test opencl_tracer_test \
        backend_parity_test backend_bench frame_bench >>"$log" 2>&1; then
    echo "build failed; see $log" >&2
    tail -n 30 "$log" >&2
    exit 1
fi
built=$(date +%s)
bench="$build/tests/bench"
devices=$("$bench/backend_bench" --list-devices)
if grep -q '"gpu": true' <<<"$devices"; then
    gpu=true
    spec=gpu
else
    gpu=false
    spec=all
    echo "no OpenCL GPU found; testing the kernels on PoCL's CPU device instead" >&2
fi

# Each test binary's result as "name": true|false.
tests=""
status=0
for t in opencl/flat_bvh_test opencl/opencl_tracer_test opencl/backend_parity_test; do
    name=$(basename "$t")
    if "$build/tests/$t" >>"$log" 2>&1; then ok=true; else ok=false; status=1; fi
    tests+="${tests:+, }\"$name\": $ok"
done
threads=$(nproc)
backends=$("$bench/backend_bench" --devices "$spec" --threads "$threads" --repeats 5 2>>"$log")
frame_embree=$(LIGHTSCOPE_TEST_DEVICES=cpu "$bench/frame_bench" -j "$threads" --image 512 2>>"$log")
frame_opencl=$(LIGHTSCOPE_TEST_DEVICES=opencl:0 "$bench/frame_bench" -j "$threads" --image 512 2>>"$log")
end=$(date +%s)

printf '{"gpu_found": %s, "devices": %s,\n "build_seconds": %d, "total_seconds": %d,\n' \
    "$gpu" "$devices" $((built - start)) $((end - start))
printf ' "tests": {%s},\n "backend_bench": %s,\n' "$tests" "${backends:-null}"
printf ' "frame_bench": {"embree": %s, "opencl": %s}}\n' "${frame_embree:-null}" \
    "${frame_opencl:-null}"
exit $status
