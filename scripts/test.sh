#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to every test: installs what is missing, builds the
# release and sanitizer (ASan+UBSan) trees, and runs all tests of both under Xvfb.
# The shared test meshes are found through SWW_MODELS_DIR (default: ../shared/models).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"
export MESA_SHADER_CACHE_DISABLE=true
export SWW_MODELS_DIR="${SWW_MODELS_DIR:-$(cd "$here/.." && pwd)/shared/models}"

"$here/scripts/setup.sh" "$here/build"
cmake -S "$here" -B "$here/build-asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSWW_SANITIZE=address,undefined -DSWW_BUILD_BENCHMARKS=OFF
cmake --build "$here/build-asan"

run_ctest() {
  xvfb-run -a -s "-screen 0 1280x800x24" ctest --test-dir "$1" --output-on-failure -j "$jobs"
}
echo "== release tests"
run_ctest "$here/build"
echo "== sanitizer tests"
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ASAN_OPTIONS=detect_leaks=1 run_ctest "$here/build-asan"
