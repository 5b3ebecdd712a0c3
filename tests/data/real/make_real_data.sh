#!/usr/bin/env bash
# Remakes the real outlines in this folder from public map data: Natural Earth (world-atlas,
# countries at 1:110m and 1:50m) and the US Census Bureau (us-atlas, states at 1:10m), as
# TopoJSON on the npm registry, turned into GeoJSON by topojson-client and into .poly by
# geojson_to_poly.py. Needs node and npm; the packages go to a scratch folder.
#   tests/data/real/make_real_data.sh [SCRATCH]    (default /tmp/frontmesh-npm)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
scratch="${1:-/tmp/frontmesh-npm}"
mkdir -p "$scratch"
if [ ! -d "$scratch/node_modules/topojson-client" ]; then
  (cd "$scratch" && npm init -y >/dev/null && npm install world-atlas@2 us-atlas@3 topojson-client@3 >/dev/null)
fi
cp "$here/extract.mjs" "$scratch/extract.mjs"
world="$scratch/node_modules/world-atlas"
us="$scratch/node_modules/us-atlas"

make() {  # file object name stem
  node "$scratch/extract.mjs" "$1" "$2" "$3" "$here/$4.geojson"
  python3 "$here/geojson_to_poly.py" "$here/$4.geojson" "$here/$4.poly"
}
# 1:110m countries: small, for the tests.
make "$world/countries-110m.json" countries "Chile" chile_110m
make "$world/countries-110m.json" countries "Norway" norway_110m
make "$world/countries-110m.json" countries "Greece" greece_110m
make "$world/countries-110m.json" countries "Italy" italy_110m
make "$world/countries-110m.json" countries "Japan" japan_110m
make "$world/countries-110m.json" countries "New Zealand" new_zealand_110m
# 1:50m countries and 1:10m states: fjords, islands and peninsulas at 260-2000 vertices a loop.
make "$world/countries-50m.json" countries "Norway" norway_50m
make "$world/countries-50m.json" countries "Iceland" iceland_50m
make "$world/countries-50m.json" countries "Madagascar" madagascar_50m
make "$us/states-10m.json" states "Maine" maine_10m
make "$us/states-10m.json" states "Louisiana" louisiana_10m
make "$us/states-10m.json" states "Florida" florida_10m
# 1:10m Greece as GeoJSON only: refused as it comes (coincident vertices, a crossing), the
# repair tests' real case.
node "$scratch/extract.mjs" "$world/countries-10m.json" countries "Greece" "$here/greece_10m.geojson"
