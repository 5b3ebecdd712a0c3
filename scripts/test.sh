#!/usr/bin/env bash
# Installs the dependencies, builds Release and runs the whole test suite under a virtual X server.
# Extra arguments go to ctest, e.g. scripts/test.sh -R predicates
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-deps.sh
scripts/build.sh release
export QT_QPA_PLATFORM=xcb
cd build/release
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --output-on-failure -j2 "$@"
