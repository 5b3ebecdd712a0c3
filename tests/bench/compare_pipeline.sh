#!/usr/bin/env bash
# The whole run, phase by phase, against the mesher alone: `frontmesh-cli mesh --stats` on the
# unit square minus a circle of radius 0.25 (boundary pre-split at h) for about 100k, 1M and 4M
# triangles, .msh out, one fresh process per run, with af and dc on 1 and 2 threads. For each
# run: the phases from --stats (mesh, cleanup, write, total), the whole process (wall) and the
# peak memory from /usr/bin/time -v; then gmsh on the same boundary (whole process), Triangle
# when a `triangle` binary is on the PATH, the log-log slope of the whole process against the
# triangles and the speed-up of dc on 2 threads.
#
#   tests/bench/compare_pipeline.sh                      # build/core, the three sizes, 1 run each
#   SIZES="100000 1000000" REPEAT=3 tests/bench/compare_pipeline.sh
#   GMSH_ALGO=front2d GMSH_MAX=1000000 tests/bench/compare_pipeline.sh
#
# Needs frontmesh-cli built (BUILD, default build/core), python3, GNU time; gmsh (optional).
# The table is the median of REPEAT runs (by whole-process time). Mind the machine's load: the
# script prints `uptime` before and after.
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD:-$root/build/core}
sizes=${SIZES:-"100000 1000000 4000000"}
repeat=${REPEAT:-1}
gmsh_algo=${GMSH_ALGO:-del2d}
gmsh_max=${GMSH_MAX:-4000000}
work=${WORK:-$(mktemp -d /tmp/frontmesh-pipeline.XXXXXX)}
mkdir -p "$work"
cli=$build/app/frontmesh-cli
for tool in "$cli" /usr/bin/time python3; do
  command -v "$tool" >/dev/null || { echo "compare_pipeline: $tool not found" >&2; exit 2; }
done
have_gmsh=$(command -v gmsh >/dev/null && echo 1 || echo 0)
have_triangle=$(command -v triangle >/dev/null && echo 1 || echo 0)
echo "compare_pipeline: load before: $(uptime)" >&2

results=$work/results.jsonl
: >"$results"

# One timed process: its stdout in $1.out, GNU time's report in $1.time.
timed() {
  local name=$1
  shift
  /usr/bin/time -v "$@" >"$name.out" 2>"$name.time"
}

for n in $sizes; do
  # The equilateral size for n triangles on the area 1 - pi/16, and the boundary split at it.
  h=$(python3 -c "import math; print(math.sqrt((1 - math.pi / 16) * 4 / (math.sqrt(3) * $n)))")
  poly=$work/sqhole_$n.poly
  python3 - "$h" "$poly" <<'PY'
import math, sys
h = float(sys.argv[1])
pts, segs = [], []
def loop(points, marker):
    first = len(pts)
    for p in points: pts.append((p, marker))
    for i in range(len(points)):
        segs.append((first + i, first + (i + 1) % len(points), marker))
k = max(1, round(1 / h))
square = [(i / k, 0) for i in range(k)] + [(1, i / k) for i in range(k)] + \
         [(1 - i / k, 1) for i in range(k)] + [(0, 1 - i / k) for i in range(k)]
loop(square, 1)
m = max(8, round(2 * math.pi * 0.25 / h))
loop([(0.5 + 0.25 * math.cos(2 * math.pi * i / m), 0.5 - 0.25 * math.sin(2 * math.pi * i / m))
      for i in range(m)], 2)
with open(sys.argv[2], "w") as out:
    out.write(f"{len(pts)} 2 0 1\n")
    for i, ((x, y), marker) in enumerate(pts): out.write(f"{i + 1} {x!r} {y!r} {marker}\n")
    out.write(f"{len(segs)} 1\n")
    for i, (a, b, marker) in enumerate(segs): out.write(f"{i + 1} {a + 1} {b + 1} {marker}\n")
    out.write("1\n1 0.5 0.5\n")
PY
  for run in "af 1" "af 2" "dc 1" "dc 2"; do
    read -r algorithm threads <<<"$run"
    echo "compare_pipeline: $n triangles, $algorithm on $threads thread(s)" >&2
    for ((r = 0; r < repeat; r++)); do
      name=$work/${algorithm}_${threads}_${n}_$r
      timed "$name" "$cli" mesh "$poly" -o "$work/out_$n.msh" --algorithm "$algorithm" \
        --threads "$threads" --size "$h" --force --stats
      python3 - "$name" "$n" "$algorithm" "$threads" >>"$results" <<'PY'
import json, re, sys
name, n, algorithm, threads = sys.argv[1:]
stats = json.load(open(name + ".out"))
time = open(name + ".time").read()
wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)", time)
wall = (int(wall.group(1) or 0) * 3600 + int(wall.group(2)) * 60 + float(wall.group(3)))
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", time).group(1)) * 1024
s = stats["seconds"]
print(json.dumps({"tool": "frontmesh", "size": int(n), "algorithm": algorithm,
                  "threads": int(threads), "triangles": stats["triangles"], "mesh": s["mesh"],
                  "cleanup": s["cleanup"], "write": s["write"], "verify": s["verify"],
                  "other": s["read"] + s["validate"] + s["sizing"] + s["guarantee"],
                  "total": s["total"], "process": wall, "peak_rss": rss,
                  "rho_min": stats["quality"]["radius_ratio"]["min"],
                  "rho_mean": stats["quality"]["radius_ratio"]["mean"]}))
PY
    done
  done
  if [[ $have_gmsh == 1 && $n -le $gmsh_max ]]; then
    echo "compare_pipeline: $n triangles, gmsh -algo $gmsh_algo" >&2
    python3 "$root/tests/bench/poly_to_geo.py" "$poly" "$work/sqhole_$n.geo"
    name=$work/gmsh_$n
    timed "$name" gmsh -2 -algo "$gmsh_algo" -nt 1 "$work/sqhole_$n.geo" -o "$work/gmsh_$n.msh"
    python3 - "$name" "$n" "$gmsh_algo" "$cli" "$work/gmsh_$n.msh" >>"$results" <<'PY'
import json, re, subprocess, sys
name, n, algo, cli, msh = sys.argv[1:]
log, time = open(name + ".out").read(), open(name + ".time").read()
wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)", time)
wall = (int(wall.group(1) or 0) * 3600 + int(wall.group(2)) * 60 + float(wall.group(3)))
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", time).group(1)) * 1024
mesh = re.search(r"Done meshing 2D \(Wall ([\d.e+-]+)s", log)
q = json.loads(subprocess.run([cli, "quality", msh, "--json"], capture_output=True,
                              text=True, check=True).stdout)
print(json.dumps({"tool": "gmsh " + algo, "size": int(n), "algorithm": algo, "threads": 1,
                  "triangles": q["triangles"], "mesh": float(mesh.group(1)) if mesh else None,
                  "process": wall, "peak_rss": rss, "rho_min": q["summary"]["min"],
                  "rho_mean": q["summary"]["mean"]}))
PY
  fi
  if [[ $have_triangle == 1 ]]; then
    echo "compare_pipeline: $n triangles, triangle -pq30" >&2
    area=$(python3 -c "import math; print(math.sqrt(3) / 4 * $h ** 2)")
    name=$work/triangle_$n
    timed "$name" triangle -pq30a"$area" -Q "$poly"
    python3 - "$name" "$n" "${poly%.poly}.1.ele" >>"$results" <<'PY'
import json, re, sys
name, n, ele = sys.argv[1:]
time = open(name + ".time").read()
wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)", time)
wall = (int(wall.group(1) or 0) * 3600 + int(wall.group(2)) * 60 + float(wall.group(3)))
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", time).group(1)) * 1024
triangles = int(open(ele).readline().split()[0])
print(json.dumps({"tool": "triangle -pq30", "size": int(n), "algorithm": "triangle",
                  "threads": 1, "triangles": triangles, "mesh": None, "process": wall,
                  "peak_rss": rss, "rho_min": None, "rho_mean": None}))
PY
  fi
done
echo "compare_pipeline: load after: $(uptime)" >&2

python3 - "$results" <<'PY'
import json, math, sys
from collections import defaultdict
runs = defaultdict(list)
for line in open(sys.argv[1]):
    r = json.loads(line)
    runs[(r["size"], r["tool"], r["algorithm"], r["threads"])].append(r)
rows = []
for key, group in runs.items():
    group.sort(key=lambda r: r["process"])
    rows.append(group[(len(group) - 1) // 2])
rows.sort(key=lambda r: (r["size"], r["tool"] != "frontmesh", r["algorithm"], r["threads"]))
f = lambda v, spec=".3f": "-" if v is None else format(v, spec)
print("| triangles | run | mesh s | cleanup s | verify s | write s | total (stats) s "
      "| whole process s | Mtri/s (process) | peak RSS MB | bytes/tri | rho min / mean |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    name = (f'{r["algorithm"]}, {r["threads"]} thread{"s" if r["threads"] > 1 else ""}'
            if r["tool"] == "frontmesh" else r["tool"])
    quality = "-" if r["rho_min"] is None else f'{r["rho_min"]:.3f} / {r["rho_mean"]:.4f}'
    print(f'| {r["triangles"]} | {name} | {f(r.get("mesh"))} | {f(r.get("cleanup"))} '
          f'| {f(r.get("verify"))} | {f(r.get("write"))} | {f(r.get("total"))} | {r["process"]:.2f} '
          f'| {r["triangles"] / r["process"] / 1e6:.2f} | {r["peak_rss"] / 2**20:.0f} '
          f'| {r["peak_rss"] / r["triangles"]:.0f} | {quality} |')
def slope(rs):
    xs = [math.log(r["triangles"]) for r in rs]; ys = [math.log(r["process"]) for r in rs]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((a - mx) * (b - my) for a, b in zip(xs, ys)) / sum((a - mx) ** 2 for a in xs)
print()
ours = [r for r in rows if r["tool"] == "frontmesh"]
for algorithm in ("af", "dc"):
    for threads in (1, 2):
        rs = [r for r in ours if r["algorithm"] == algorithm and r["threads"] == threads]
        if len(rs) > 1:
            print(f"log-log slope of the whole process, {algorithm} on {threads} thread(s): "
                  f"{slope(rs):.3f}")
for size in sorted({r["size"] for r in ours}):
    one = [r for r in ours if r["size"] == size and r["algorithm"] == "dc" and r["threads"] == 1]
    two = [r for r in ours if r["size"] == size and r["algorithm"] == "dc" and r["threads"] == 2]
    if one and two:
        print(f"dc whole-process speed-up 2 threads / 1 at {one[0]['triangles']}: "
              f"{one[0]['process'] / two[0]['process']:.2f}")
PY
echo "compare_pipeline: raw results in $results" >&2
