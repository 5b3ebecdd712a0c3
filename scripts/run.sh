#!/usr/bin/env bash
# Installs the dependencies, builds Release and opens the editor on a sample.
# Usage: scripts/run.sh [FILE] [editor options]   (default FILE: samples/plate_with_holes.poly)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-deps.sh
scripts/build.sh release
editor=build/release/app/frontmesh
if [ $# -eq 0 ]; then
  set -- samples/plate_with_holes.poly
fi
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "run.sh: no display found; starting the editor on a virtual X server (xvfb-run)." >&2
  exec xvfb-run -a -s "-screen 0 1920x1080x24" "$editor" "$@"
fi
exec "$editor" "$@"
