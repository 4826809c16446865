#!/usr/bin/env bash
# Builds the libFuzzer configuration (clang, -fsanitize=fuzzer,address,undefined; only the
# decoder core and the importers, never the encoder or the CLI) into build-fuzz and runs each
# fuzz target for SECONDS, one at a time, on a scratch copy of its seeds and past crashes (so
# the repository's corpus is not polluted) with its dictionary. Fails when any target finds a
# crash, leak, timeout or out-of-memory; the input is kept in build-fuzz/artifacts/<target>/.
#
#   scripts/run-fuzz.sh SECONDS [TARGET...]   (targets as in fuzz/CMakeLists.txt, default all)
#
# Environment: FUZZ_BUILD_DIR (default build-fuzz), FUZZ_JOBS (build parallelism, default nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:?usage: scripts/run-fuzz.sh SECONDS [TARGET...]}
shift
targets=("$@")
# Default: every target that fuzz/CMakeLists.txt declares.
((${#targets[@]})) || mapfile -t targets < <(sed -n 's/^mrmesh_fuzz_target(\([a-z_]*\) .*/\1/p' fuzz/CMakeLists.txt)
build=${FUZZ_BUILD_DIR:-build-fuzz}

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
start=$(date +%s)
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DMRMESH_FUZZ=ON -DBUILD_TESTING=OFF "${launcher[@]}" >/dev/null
cmake --build "$build" --target mrmesh_fuzz_all -j "${FUZZ_JOBS:-$(nproc)}"
echo "run-fuzz: built in $(($(date +%s) - start)) s" >&2

dictionary() {
  case $1 in
  mrm_*) echo fuzz/dict/mrm.dict ;;
  import_obj) echo fuzz/dict/obj.dict ;;
  import_ply) echo fuzz/dict/ply.dict ;;
  import_gltf) echo fuzz/dict/gltf.dict ;;
  esac
}

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failed=()
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${targets[@]}"; do
  corpus="$scratch/$t"
  mkdir -p "$corpus" "$build/artifacts/$t" "$build/fuzz-logs"
  cp -r "fuzz/corpus/$t/." "$corpus/"
  [ -d "fuzz/crashes/$t" ] && cp -r "fuzz/crashes/$t/." "$corpus/"
  args=(-max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
        -artifact_prefix="$build/artifacts/$t/")
  dict=$(dictionary "$t")
  [ -n "$dict" ] && args+=(-dict="$dict")
  log="$build/fuzz-logs/$t.log"
  if "$build/fuzz/fuzz_$t" "${args[@]}" "$corpus" >"$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | grep -o '[0-9]*$' || true)
    last=$(grep -E '^#[0-9]+' "$log" | tail -1)
    stats=$(echo ${last#*DONE}) # unquoted: drops the padding; cov (edges), ft (features), corpus, exec/s, rss
    echo "run-fuzz: $t: ${runs:-?} runs in ${seconds} s, clean ($stats)" >&2
  else
    echo "run-fuzz: $t FAILED; log $log, input in $build/artifacts/$t/:" >&2
    grep -E 'ERROR|SUMMARY|fuzz invariant|terminate|Test unit written' "$log" | head -20 >&2 || true
    failed+=("$t")
  fi
done
echo "run-fuzz: total $(($(date +%s) - start)) s" >&2
if ((${#failed[@]})); then
  echo "run-fuzz: crashes in ${failed[*]}" >&2
  exit 1
fi
