#!/usr/bin/env bash
# Configures build-fuzz/: the clang build with AddressSanitizer and UndefinedBehaviorSanitizer
# everywhere (-DLIGHTSCOPE_ASAN=ON) that serves both the libFuzzer targets (tests/fuzz) and the
# server tests under ASan/LSan, so scripts/test.sh compiles the engine with clang only once.
# Environment: LIGHTSCOPE_FUZZ_CMAKE_ARGS  extra CMake configure arguments.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
# shellcheck disable=SC2086 # the extra arguments are meant to be split
CC=clang CXX=clang++ cmake -S "$root" -B "$root/build-fuzz" -G Ninja \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLIGHTSCOPE_ASAN=ON -DLIGHTSCOPE_BENCHMARKS=OFF \
    ${LIGHTSCOPE_FUZZ_CMAKE_ARGS:-} >/dev/null
