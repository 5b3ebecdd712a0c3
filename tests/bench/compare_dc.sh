#!/usr/bin/env bash
# Divide and conquer against the iterative advancing front (bench_dc) at about 100k, 1M and 4M
# triangles, and a Markdown table: median wall seconds of the mesh phase (CPU seconds in
# brackets), D&C on 1 thread over the AF, the speed-up of 2 threads over 1, mean radius ratio,
# and the leaf zones' mean against the merge zones'.
#
#   tests/bench/compare_dc.sh                              # build/bench, the three sizes, 3 repeats
#   SIZES="100000" REPEAT=1 LEAF=20000 ZONE=1 tests/bench/compare_dc.sh
#
# Needs the bench preset built (cmake --preset bench && cmake --build build/bench --target
# bench_dc) and python3.
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD:-$root/build/bench}
sizes=${SIZES:-"100000 1000000 4000000"}
repeat=${REPEAT:-3}
bench=$build/tests/bench/bench_dc
for tool in "$bench" python3; do
  command -v "$tool" >/dev/null || { echo "compare_dc: $tool not found" >&2; exit 2; }
done
options=()
if [[ -n ${LEAF:-} ]]; then options+=(--leaf-size "$LEAF"); fi
if [[ -n ${ZONE:-} ]]; then options+=(--empty-zone "$ZONE"); fi

results=$(mktemp /tmp/frontmesh-dc.XXXXXX.jsonl)
for n in $sizes; do
  echo "compare_dc: $n triangles" >&2
  "$bench" --triangles "$n" --repeat "$repeat" "${options[@]}" >>"$results"
done

python3 - "$results" <<'PY'
import json, sys
rows = [json.loads(line) for line in open(sys.argv[1])]
print("| triangles (AF / D&C) | AF s | D&C 1 thread s | D&C 2 threads s | D&C1 / AF | speed-up 2/1 "
      "| mean rho AF | mean rho D&C | leaf zones rho (tris) | merge zones rho (tris) | same mesh 1/2 |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    af, one, two = r["af"], r["dc_1_thread"], r["dc_2_threads"]
    t = lambda run: f'{run["seconds"]:.3f} ({run["cpu_seconds"]:.3f})'
    zone = lambda z: f'{z["rho_mean"]:.4f} ({z["triangles"]})'
    print(f'| {af["triangles"]} / {one["triangles"]} | {t(af)} | {t(one)} | {t(two)} '
          f'| {r["dc1_over_af_time"]:.2f} | {r["speedup_2_over_1"]:.2f} | {af["rho_mean"]:.4f} '
          f'| {one["rho_mean"]:.4f} | {zone(one["leaf_zones"])} | {zone(one["merge_zones"])} '
          f'| {"yes" if r["same_mesh_1_and_2_threads"] else "NO"} |')
print(f'\nmedians of {rows[0]["repeat"]} runs; leaf_triangles {rows[0]["leaf_triangles"]}, '
      f'empty_zone {rows[0]["empty_zone"]}; seconds are wall (process CPU)')
PY
