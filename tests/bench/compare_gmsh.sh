#!/usr/bin/env bash
# The advancing front against Gmsh's frontal mesher (gmsh -2 -algo front2d -nt 1) on the same
# boundaries, in one run: the unit square minus a circle of radius 0.25, pre-discretised at h for
# about 10k, 100k, 1M and 4M triangles. For each size: time (wall and CPU), triangles, peak memory
# (/usr/bin/time -v), quality raw and after the light cleanup; then the log-log slope of time
# against triangles.
#
#   tests/bench/compare_gmsh.sh                       # build/bench, all four sizes, 3 repeats
#   SIZES="10000 100000" REPEAT=1 tests/bench/compare_gmsh.sh
#
# Needs the bench preset built (cmake --preset bench && cmake --build build/bench --target
# bench_af frontmesh-cli), gmsh, python3 and GNU time.
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD:-$root/build/bench}
sizes=${SIZES:-"10000 100000 1000000 4000000"}
repeat=${REPEAT:-3}
work=${WORK:-$(mktemp -d /tmp/frontmesh-compare.XXXXXX)}
mkdir -p "$work"
bench=$build/tests/bench/bench_af
cli=$build/app/frontmesh-cli
for tool in "$bench" "$cli" /usr/bin/time gmsh python3; do
  command -v "$tool" >/dev/null || { echo "compare_gmsh: $tool not found" >&2; exit 2; }
done

peak_kb() { sed -n 's/.*Maximum resident set size (kbytes): //p' "$1"; }

results=$work/results.jsonl
: >"$results"
for n in $sizes; do
  echo "compare_gmsh: $n triangles" >&2
  /usr/bin/time -v "$bench" --triangles "$n" --repeat "$repeat" --geo "$work/$n.geo" \
    >"$work/af_$n.json" 2>"$work/af_$n.time"
  af_rss=$(peak_kb "$work/af_$n.time")

  # Gmsh's frontal mesher needs minutes from 1M triangles on: one run there.
  gmsh_repeat=$repeat
  if ((n >= 1000000)); then gmsh_repeat=1; fi
  gmsh_rss=""
  for ((r = 0; r < gmsh_repeat; r++)); do
    /usr/bin/time -v gmsh -2 -algo front2d -nt 1 "$work/$n.geo" -o "$work/gmsh_$n.msh" \
      >"$work/gmsh_$n.log" 2>"$work/gmsh_$n.time"
    wall=$(sed -n 's/.*Done meshing 2D (Wall \([0-9.e+-]*\)s, CPU \([0-9.e+-]*\)s).*/\1/p' "$work/gmsh_$n.log")
    cpu=$(sed -n 's/.*Done meshing 2D (Wall \([0-9.e+-]*\)s, CPU \([0-9.e+-]*\)s).*/\2/p' "$work/gmsh_$n.log")
    walls+=("$wall")
    cpus+=("$cpu")
    gmsh_rss=$(peak_kb "$work/gmsh_$n.time")
  done
  gmsh_wall=$(printf '%s\n' "${walls[@]}" | sort -g | sed -n "$(( (gmsh_repeat + 1) / 2 ))p")
  gmsh_cpu=$(printf '%s\n' "${cpus[@]}" | sort -g | sed -n "$(( (gmsh_repeat + 1) / 2 ))p")
  unset walls cpus
  "$cli" quality "$work/gmsh_$n.msh" --json >"$work/gmsh_${n}_rho.json"
  "$cli" quality "$work/gmsh_$n.msh" --metric min-angle --json >"$work/gmsh_${n}_angle.json"
  python3 - "$work" "$n" "$af_rss" "$gmsh_wall" "$gmsh_cpu" "$gmsh_rss" >>"$results" <<'PY'
import json, sys
work, n, af_rss, gwall, gcpu, grss = sys.argv[1:]
af = json.load(open(f"{work}/af_{n}.json"))
rho = json.load(open(f"{work}/gmsh_{n}_rho.json"))
angle = json.load(open(f"{work}/gmsh_{n}_angle.json"))
af["peak_rss_bytes_time_v"] = int(af_rss) * 1024
af["gmsh"] = {"triangles": rho["triangles"], "wall": float(gwall), "cpu": float(gcpu),
              "peak_rss_bytes": int(grss) * 1024, "rho_mean": rho["summary"]["mean"],
              "rho_min": rho["summary"]["min"], "min_angle": angle["summary"]["min"]}
print(json.dumps(af))
PY
done

python3 - "$results" <<'PY'
import json, math, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
print("| triangles | AF mesh s (wall) | AF mesh s (CPU) | AF tri/s (wall) | AF tri/s (CPU) | AF bytes/tri | "
      "AF rho mean/min raw | AF min angle raw | AF rho mean cleaned | AF min angle cleaned | "
      "Gmsh triangles | Gmsh s (wall) | Gmsh s (CPU) | Gmsh bytes/tri | Gmsh rho mean/min | Gmsh min angle |")
print("|" + "---|" * 16)
for r in rows:
    g = r["gmsh"]; q = r["quality_raw"]; c = r["quality_cleaned"]
    print(f"| {r['triangles']} | {r['seconds']['mesh']:.3f} | {r['mesh_cpu_seconds']:.3f} | "
          f"{r['triangles_per_second']:.0f} | {r['triangles_per_cpu_second']:.0f} | "
          f"{r['peak_rss_bytes_time_v'] / r['triangles']:.0f} | {q['rho_mean']:.4f} / {q['rho_min']:.3f} | "
          f"{q['min_angle']:.1f} | {c['rho_mean']:.4f} | {c['min_angle']:.1f} | {g['triangles']} | "
          f"{g['wall']:.3f} | {g['cpu']:.3f} | {g['peak_rss_bytes'] / g['triangles']:.0f} | "
          f"{g['rho_mean']:.4f} / {g['rho_min']:.3f} | {g['min_angle']:.1f} |")
def slope(xs, ys):
    lx = [math.log(x) for x in xs]; ly = [math.log(y) for y in ys]
    mx = sum(lx) / len(lx); my = sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)
if len(rows) > 1:
    t = [r["triangles"] for r in rows]
    print()
    print(f"log-log slope of time vs triangles: AF wall {slope(t, [r['seconds']['mesh'] for r in rows]):.3f}, "
          f"AF CPU {slope(t, [r['mesh_cpu_seconds'] for r in rows]):.3f}, "
          f"Gmsh wall {slope([r['gmsh']['triangles'] for r in rows], [r['gmsh']['wall'] for r in rows]):.3f}, "
          f"Gmsh CPU {slope([r['gmsh']['triangles'] for r in rows], [r['gmsh']['cpu'] for r in rows]):.3f}")
PY
echo "compare_gmsh: raw results in $results" >&2
