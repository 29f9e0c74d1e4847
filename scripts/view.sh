#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to the viewer: installs what is missing, builds,
# and opens swingwrapper-viewer on the Stanford bunny (or the mesh given as argument).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh" "$here/build"
exec "$here/build/bin/swingwrapper-viewer" "$@"
