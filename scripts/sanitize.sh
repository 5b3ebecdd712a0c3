#!/usr/bin/env bash
# Builds the core, the CLI and the core tests with AddressSanitizer + UBSan and runs the core
# tests, then the stress suite (divide and conquer on all threads) with ThreadSanitizer. Any
# sanitizer report ends its test with an error (-fno-sanitize-recover=all, halt_on_error), so it
# fails this script.
# No editor: both builds are core-only (presets asan-core and tsan in CMakePresets.json).
# Extra arguments go to both ctest runs, e.g. scripts/sanitize.sh -R divide_and_conquer
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-deps.sh
for preset in asan-core tsan; do
  echo "sanitize.sh: $preset"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset" "$@"
done
