#!/usr/bin/env bash
# Installs what SwingWrapper needs on Debian 12 (as root or with sudo) and the web demo's npm
# packages (web/node_modules), then configures and builds it.
# Usage: scripts/setup.sh [BUILD_DIR] [extra cmake arguments]
#        scripts/setup.sh --packages-only
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libopenmesh-dev libglm-dev libeigen3-dev
  libglfw3-dev libimgui-dev libstb-dev python3-glad libgl-dev libgl1-mesa-dri
  libgtest-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev libtinygltf-dev
  libdraco-dev draco libmeshoptimizer-dev
  glmark2-data gnuplot-nox
  xvfb xauth clang-14 libclang-rt-14-dev
  emscripten node-acorn chromium
  python3-dev python3-venv python3-numpy python3-pytest pybind11-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# The web demo's JavaScript packages (three.js), exactly as web/package-lock.json pins them.
web="$here/web"
if [ ! -d "$web/node_modules" ] || [ "$web/package-lock.json" -nt "$web/node_modules" ]; then
  if command -v npm >/dev/null; then
    echo "setup: npm ci in web/"
    (cd "$web" && npm ci --no-audit --no-fund)
    touch "$web/node_modules"
  else
    echo "setup: npm not found, skipping web/node_modules (the web demo and its test need it)"
  fi
fi

if [ "${1:-}" = "--packages-only" ]; then exit 0; fi

build="${1:-$here/build}"
shift || true
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build"
