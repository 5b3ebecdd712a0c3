#!/usr/bin/env bash
# Configures and builds FrontMesh (Release by default) into build/<preset>.
# Usage: scripts/build.sh [preset]   presets: release (default), debug, asan, bench
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
