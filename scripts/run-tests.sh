#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite: first the Release build
# (with the WebAssembly decoder its tests load), then the AddressSanitizer +
# UndefinedBehaviorSanitizer build (the readers' robustness tests must pass under both), then
# a short libFuzzer run of every fuzz target. This is what CI runs (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs=$(nproc)

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs"
# The WebAssembly decoder for tests/test_wasm.cpp (about a minute on 2 cores); without
# emscripten or web/node_modules those tests skip.
if command -v emcmake >/dev/null 2>&1 && [ -d web/node_modules/zstd-napi ]; then
  bash scripts/build-wasm.sh
else
  echo "run-tests: emscripten or web/node_modules missing; the wasm tests will be skipped" >&2
fi
ctest --test-dir build --output-on-failure -j "$jobs"

cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMRMESH_SANITIZE=ON
cmake --build build-asan -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -LE "slow|js|python|install"
# Release only: "slow" (statistics-heavy tests), "js" (node's clients, not our code), "python"
# (an instrumented extension would need libasan preloaded into the uninstrumented python3, so
# the ASan build makes none and those tests only report a skip) and "install" (an outside
# project linking the instrumented static libraries would need the sanitizer runtimes; the
# ASan build defines no such tests). The encoder API's own tests (mrmesh_api_tests) do run here.

# Each libFuzzer target briefly (fuzz/, docs/fuzzing.md): the clang build plus 9 × 10 s took
# about 3.5 minutes on 2 cores. The seeds and past crashes were already replayed by both
# ctest runs above (the fuzz_replay_* tests).
bash scripts/run-fuzz.sh 10
