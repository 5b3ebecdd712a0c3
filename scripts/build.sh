#!/usr/bin/env bash
# Configures and builds FrontMesh (Release by default) into build/<preset>.
# Usage: scripts/build.sh [preset]   presets: release (default), debug, asan, bench
# FRONTMESH_STRICT=ON in the environment makes warnings errors (CI sets it).
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
cmake --preset "$preset" -DFRONTMESH_STRICT="${FRONTMESH_STRICT:-OFF}" >/dev/null
cmake --build --preset "$preset"
