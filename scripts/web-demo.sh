#!/usr/bin/env bash
# The browser demo in one command: builds the release tree with its WebAssembly part, encodes
# the default model (glmark2's bunny) to a 4000-byte .swg in the build tree if it is not there
# yet, and serves web/demo on 127.0.0.1. Open the printed URL; Ctrl-C stops the server.
# Usage: scripts/web-demo.sh [PORT]   (default 8080; 0 picks a free port)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build"
model="${SWW_DEMO_MODEL:-/usr/share/glmark2/models/bunny.obj}"
models="$build/web/models"
export CCACHE_BASEDIR="$here"

if [ ! -d "$here/web/node_modules" ]; then
  (cd "$here/web" && npm ci --no-audit --no-fund)
fi
cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSWW_BUILD_WEB=ON
cmake --build "$build"

mkdir -p "$models"
if [ ! -f "$models/bunny.swg" ]; then
  "$build/bin/swingwrapper" encode "$model" -o "$models/bunny.swg" --size 4000
fi
exec python3 "$here/web/demo/serve.py" "$build/web/dist" "$models" "${1:-8080}"
