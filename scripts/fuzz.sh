#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (core with coverage, ASan + UBSan) into build/fuzz and
# runs each for SECONDS (default 600) on a copy of its corpus; prints the executions and the
# crashes per target. New crashers are left in build/fuzz/crashes/<target>/: copy them into
# tests/fuzz/corpus/<target>/ once fixed, so that ctest replays them.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]   targets: poly node ele msh fmproj trace geojson svg mesh
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(poly node ele msh fmproj trace geojson svg mesh)
cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFRONTMESH_BUILD_GUI=OFF \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DFRONTMESH_FUZZ=ON \
  -DFRONTMESH_SANITIZE=address,undefined >/dev/null
cmake --build build/fuzz -j2 --target "${targets[@]/#/fuzz_}"
for t in "${targets[@]}"; do
  work="build/fuzz/corpus/$t" crashes="build/fuzz/crashes/$t"
  mkdir -p "$work" "$crashes"
  cp -n tests/fuzz/corpus/"$t"/* "$work"/ 2>/dev/null || true
  log="build/fuzz/$t.log"
  build/fuzz/tests/fuzz/fuzz_"$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$crashes/" -print_final_stats=1 "$work" >"$log" 2>&1 || true
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  echo "$t: $execs executions, $(find "$crashes" -type f | wc -l) crashes (log: $log)"
done
