#!/usr/bin/env bash
# Every test: installs what is missing, then
#   1. a short fuzzing run of the glTF loader (clang + libFuzzer, ASan, UBSan),
#   2. a short fuzzing run of the server's request handling (libFuzzer, ASan, UBSan),
#   3. the server tests under AddressSanitizer and LeakSanitizer (build-fuzz; a small quarantine
#      so that the memory-bound test measures the server, not ASan): clients killed
#      mid-stream, bad input, hostile HTTP clients, HTTPS, the gRPC-Web bridge, heavy calls
#      given up, store quotas, sessions restored after a restart and shutdown must leave no
#      leak and no memory error,
#   4. the tracer, renderer and thread-pool tests under ThreadSanitizer (build-tsan), then the
#      server tests there too (streams, parallel calls, heavy calls, HTTP, uploads, restarts),
#   5. the whole ctest suite (build-test): unit, physics, loader, server, client and CLI tests,
#      then a few tracer and tool tests again on the OpenCL backend (PoCL),
#   6. the browser page: its unit tests (vitest) and an end-to-end run in Debian's Chromium.
# Usage: scripts/test.sh                     everything
#        LIGHTSCOPE_QUICK=1 scripts/test.sh  the main suite only
#        LIGHTSCOPE_FUZZ_SECONDS=N           length of the fuzzing run (default 30)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup-debian.sh"

if [ "${LIGHTSCOPE_QUICK:-0}" != "1" ]; then
  echo "== fuzz the glTF loader for ${LIGHTSCOPE_FUZZ_SECONDS:-30} s"
  "$root/scripts/fuzz-loader.sh" "${LIGHTSCOPE_FUZZ_SECONDS:-30}"

  echo "== fuzz the server's request handling for ${LIGHTSCOPE_FUZZ_SECONDS:-30} s"
  "$root/scripts/fuzz-requests.sh" "${LIGHTSCOPE_FUZZ_SECONDS:-30}"

  echo "== server tests under AddressSanitizer (build-fuzz: the same clang ASan build)"
  asan_tests=(lightscope-server scene_upload_test request_validation_test stream_test
              http_port_test https_port_test concurrency_test grpc_web_frames_test
              heavy_calls_test scene_store_limits_test session_restart_test)
  cmake --build "$root/build-fuzz" --parallel "$(nproc)" --target "${asan_tests[@]}"
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:quarantine_size_mb=16"
  export LSAN_OPTIONS="suppressions=$root/tests/server/lsan.supp:print_suppressions=0"
  ctest --test-dir "$root/build-fuzz" --output-on-failure --timeout 900 \
    -R 'SceneUpload|RequestValidation|Stream\.|HttpPort|HttpsPort|Concurrency|GrpcWebFrames|HeavyCalls|SceneStoreLimits|SessionRestart'
  # The gRPC-Web bridge driven by a browser-style client, against the ASan server: a memory
  # error or leak makes the server's exit status, which the test checks, non-zero.
  "$root/scripts/npm-install.sh"
  LIGHTSCOPE_SERVER="$root/build-fuzz/server/lightscope-server" \
    node --test "$root/tests/server/node/test_grpc_web_bridge.mjs"
  unset ASAN_OPTIONS LSAN_OPTIONS

  echo "== tracer, renderer and thread-pool tests under ThreadSanitizer (build-tsan)"
  tsan_tests=(core_test determinism_test enriched_state_test photon_grid_test)
  cmake -S "$root" -B "$root/build-tsan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DLIGHTSCOPE_TSAN=ON -DLIGHTSCOPE_BENCHMARKS=OFF >/dev/null
  cmake --build "$root/build-tsan" --parallel "$(nproc)" --target "${tsan_tests[@]}"
  TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
    ctest --test-dir "$root/build-tsan" --output-on-failure --timeout 900 \
    -R 'Determinism|ThreadPool|EnrichedState|EventHistory|PhotonGrid|Rng|Sampling|DiscreteDistribution'

  echo "== server tests under ThreadSanitizer (build-tsan: the server and its test clients)"
  # gRPC is not instrumented: tests/server/tsan.supp says what that hides and what it does not.
  # Every process writes its reports to its own file under the log folder; any file fails the run
  # (a race in a server process does not fail the test that drove it).
  tsan_server_tests=(lightscope-server stream_test event_cache_test concurrency_test
                     heavy_calls_test http_port_test request_validation_test scene_upload_test
                     session_restart_test session_tools_test)
  cmake --build "$root/build-tsan" --parallel "$(nproc)" --target "${tsan_server_tests[@]}"
  tsan_logs=$(mktemp -d)
  TSAN_OPTIONS="halt_on_error=0 history_size=4 ignore_noninstrumented_modules=1 second_deadlock_stack=1 suppressions=$root/tests/server/tsan.supp log_path=$tsan_logs/report" \
    ctest --test-dir "$root/build-tsan" --output-on-failure --timeout 900 \
    -R 'Stream\.|StreamEventCache\.(WatchersArriving|Tapered)|ServerConcurrency|HeavyCalls|HttpPort|RequestValidation|SceneUpload|SessionRestart|SessionTools'
  if compgen -G "$tsan_logs/report.*" >/dev/null; then
    cat "$tsan_logs"/report.*
    echo "ThreadSanitizer reported races in the server tests (above)" >&2
    exit 1
  fi
  rm -rf "$tsan_logs"
fi

echo "== npm packages of the Node client test"
"$root/scripts/npm-install.sh"

echo "== build and run the test suite (build-test)"
"$root/scripts/build.sh" "$root/build-test"
ctest --test-dir "$root/build-test" --output-on-failure --parallel 2 --timeout 900

# The OpenCL backend (built when OpenCL is found; PoCL's CPU device in CI) through the tests that
# read the tracer's output via the shared fixture: LIGHTSCOPE_TEST_DEVICES picks the backend, and
# a fall back to Embree fails the test. Kept to the short ones; the rest run the same way by hand.
if [ -x "$root/build-test/tests/opencl/opencl_tracer_test" ]; then
  echo "== tracer and tool tests on the OpenCL backend (LIGHTSCOPE_TEST_DEVICES=opencl:0)"
  LIGHTSCOPE_TEST_DEVICES=opencl:0 ctest --test-dir "$root/build-test" --output-on-failure \
    --timeout 900 -R 'Determinism\.|EnrichedState\.|Probe\.PointLight|LightPathsTest\.|EnvironmentLight\.WhiteFurnace'
fi

echo "== the browser page (web/): vitest, then Chromium end to end against the server"
"$root/scripts/web-build.sh"
npm --prefix "$root/web" test --silent
# page.test.mjs: view, selections, probes, links; tools.test.mjs: volumes, particles, hover
# values, the token login (against the server through @grpc/grpc-js, installed above).
LIGHTSCOPE_SERVER="$root/build-test/server/lightscope-server" \
  node --test "$root/web/test/e2e/page.test.mjs" "$root/web/test/e2e/tools.test.mjs"
