#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to every test: installs what is missing, builds the
# release and sanitizer (ASan+UBSan) trees, and runs all tests of both under Xvfb; then builds
# the libFuzzer targets with clang-14 and runs each for a bounded time (SWW_FUZZ_SECONDS).
# The shared test meshes are found through SWW_MODELS_DIR (default: ../shared/models).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"
export MESA_SHADER_CACHE_DISABLE=true
export SWW_MODELS_DIR="${SWW_MODELS_DIR:-$(cd "$here/.." && pwd)/shared/models}"

"$here/scripts/setup.sh" "$here/build"
# -O1 -g1: ASan's recommended optimisation, and line tables only, to keep CI's build short.
cmake -S "$here" -B "$here/build-asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DSWW_SANITIZE=address,undefined -DSWW_BUILD_BENCHMARKS=OFF
cmake --build "$here/build-asan"

run_ctest() {
  xvfb-run -a -s "-screen 0 1280x800x24" ctest --test-dir "$1" --output-on-failure -j "$jobs"
}
echo "== release tests"
run_ctest "$here/build"
echo "== sanitizer tests"
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ASAN_OPTIONS=detect_leaks=1 run_ctest "$here/build-asan"

# Fuzzing (issue 5): every decoder's libFuzzer target, built with clang-14 and ASan + UBSan, runs
# for SWW_FUZZ_SECONDS (default 15) on a copy of its seed corpus in tests/fuzz_corpus/<target>/.
# Any finding (crash, sanitizer report, leak, timeout, out-of-memory) fails the script; the
# input that triggered it is kept in build-fuzz/findings/.
echo "== fuzzing"
fuzz_start=$SECONDS
CC=clang-14 CXX=clang++-14 cmake -S "$here" -B "$here/build-fuzz" -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSWW_BUILD_FUZZERS=ON -DSWW_BUILD_VIEWER=OFF \
  -DSWW_BUILD_TESTS=OFF -DSWW_BUILD_BENCHMARKS=OFF -DSWW_SANITIZE=address,undefined
cmake --build "$here/build-fuzz"
echo "fuzz build: $((SECONDS - fuzz_start)) s"
fuzz_seconds="${SWW_FUZZ_SECONDS:-15}"
fuzz_work="$(mktemp -d)"
trap 'rm -rf "$fuzz_work"' EXIT
mkdir -p "$here/build-fuzz/findings"
fuzz_failed=()
for corpus in "$here"/tests/fuzz_corpus/*/; do
  target="$(basename "$corpus")"
  [ -x "$here/build-fuzz/bin/$target" ] || { echo "fuzz: $target not built"; fuzz_failed+=("$target"); continue; }
  cp -r "$corpus" "$fuzz_work/$target"
  echo "-- $target (${fuzz_seconds} s)"
  if ! UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 "$here/build-fuzz/bin/$target" \
      -max_total_time="$fuzz_seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
      -artifact_prefix="$here/build-fuzz/findings/$target-" "$fuzz_work/$target" \
      >"$fuzz_work/$target.log" 2>&1; then
    tail -n 60 "$fuzz_work/$target.log"
    fuzz_failed+=("$target")
  else
    grep -E "^stat::(number_of_executed_units|peak_rss_mb)" "$fuzz_work/$target.log" || true
  fi
done
echo "fuzzing: $((SECONDS - fuzz_start)) s in all"
if ((${#fuzz_failed[@]})); then
  echo "fuzzing found problems in: ${fuzz_failed[*]} (inputs in build-fuzz/findings/)"
  exit 1
fi
