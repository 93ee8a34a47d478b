#!/usr/bin/env bash
# Every test: installs what is missing, builds, runs the whole ctest suite, then the tracer tests
# again under ThreadSanitizer and a short fuzzing run of the glTF loader (clang + libFuzzer).
# Usage: scripts/test.sh            (everything)
#        LIGHTSCOPE_QUICK=1 scripts/test.sh   (main suite only)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup-debian.sh"

echo "== build and run the test suite (build-test)"
"$root/scripts/build.sh" "$root/build-test"
ctest --test-dir "$root/build-test" --output-on-failure --parallel 2 --timeout 900

if [ "${LIGHTSCOPE_QUICK:-0}" = "1" ]; then
  exit 0
fi

echo "== tracer and renderer tests under ThreadSanitizer (build-tsan)"
cmake -S "$root" -B "$root/build-tsan" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DLIGHTSCOPE_TSAN=ON -DLIGHTSCOPE_BENCHMARKS=OFF >/dev/null
cmake --build "$root/build-tsan" --parallel "$(nproc)" --target determinism_test core_test
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
  ctest --test-dir "$root/build-tsan" --output-on-failure -R 'Determinism|ThreadPool' --timeout 900

echo "== fuzz the glTF loader"
"$root/scripts/fuzz-loader.sh" "${LIGHTSCOPE_FUZZ_SECONDS:-30}"
