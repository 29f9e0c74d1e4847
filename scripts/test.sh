#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to every test: installs what is missing, builds the
# release tree (g++), installs the Python package into a venv, builds one sanitizer tree
# (clang-14, ASan+UBSan) that holds both the test suites and the libFuzzer targets, runs all
# tests of both trees under Xvfb, then runs each fuzz target for a bounded time
# (SWW_FUZZ_SECONDS, default 15). Prints the time of each phase.
# The shared test meshes are found through SWW_MODELS_DIR (default: ../shared/models).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"
export MESA_SHADER_CACHE_DISABLE=true
export SWW_MODELS_DIR="${SWW_MODELS_DIR:-$(cd "$here/.." && pwd)/shared/models}"
# Paths relative to the checkout, so that another clone of the same commit hits ccache.
export CCACHE_BASEDIR="$here"

phase_times=()
phase() {  # phase NAME COMMAND...: runs the command and records how long it took
  local name="$1" start=$SECONDS
  shift
  echo "== $name"
  "$@"
  phase_times+=("$name: $((SECONDS - start)) s")
  echo "== $name: $((SECONDS - start)) s"
}

build_tree() {  # build_tree DIR CMAKE_ARGS...
  local dir="$1"
  shift
  cmake -S "$here" -B "$dir" -G Ninja "$@"
  cmake --build "$dir"
}

release_build() {
  build_tree "$here/build" -DCMAKE_BUILD_TYPE=Release
}

# -O1 -g1: ASan's recommended optimisation, and line tables only, to keep the build short. The
# core libraries carry libFuzzer's coverage instrumentation (SWW_BUILD_FUZZERS), so the fuzz
# targets link against the very objects the sanitizer tests ran.
sanitizer_build() {
  local dir="$here/build-asan"
  # A tree configured with another compiler cannot switch: start it again.
  if [ -f "$dir/CMakeCache.txt" ] && ! grep -q "CMAKE_CXX_COMPILER:.*clang++-14" "$dir/CMakeCache.txt"; then
    rm -rf "$dir"
  fi
  CC=clang-14 CXX=clang++-14 build_tree "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" \
    -DSWW_SANITIZE=address,undefined -DSWW_BUILD_FUZZERS=ON -DSWW_BUILD_BENCHMARKS=OFF
}

# `pip install .` into a fresh venv without an index (python/build_backend.py builds in
# build-python/, whose core objects are ccache hits of the release build's), then the installed
# module decodes a committed file.
python_package() {
  local venv="$here/build/python-venv"
  rm -rf "$venv"
  /usr/bin/python3 -m venv --system-site-packages "$venv"
  "$venv/bin/pip" install --no-index --quiet "$here"
  (cd "$here/build" && "$venv/bin/python" -c 'import swingwrapper as s, sys; v, f = s.decode(open(sys.argv[1], "rb").read()); print(f"swingwrapper {s.__version__}: {len(f)} triangles")' \
    "$here/tests/fuzz_corpus/fuzz_decode_swg/torus_L03.swg")
}

run_ctest() {
  xvfb-run -a -s "-screen 0 1280x800x24" ctest --test-dir "$1" --output-on-failure -j "$jobs"
}
release_tests() { run_ctest "$here/build"; }
sanitizer_tests() {
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ASAN_OPTIONS=detect_leaks=1 \
    run_ctest "$here/build-asan"
}
fuzzing() { "$here/fuzz/run.sh" "$here/build-asan/bin" "${SWW_FUZZ_SECONDS:-15}"; }

phase "packages" "$here/scripts/setup.sh" --packages-only
phase "release build" release_build
phase "python package" python_package
phase "sanitizer build (tests and fuzzers)" sanitizer_build
phase "release tests" release_tests
phase "sanitizer tests" sanitizer_tests
phase "fuzzing" fuzzing
printf '%s\n' "== phase times" "${phase_times[@]}" "total: ${SECONDS} s"
