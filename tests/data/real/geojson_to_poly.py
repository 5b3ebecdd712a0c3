#!/usr/bin/env python3
"""geojson_to_poly.py IN.geojson OUT.poly [--min-vertices N]

Projects a GeoJSON (Multi)Polygon to a local planar frame and writes it as a Triangle .poly
(1-based): equirectangular about the centroid of the vertices, in kilometres
(x = R (lon - lon0) cos lat0, y = R (lat - lat0), R = 6371). Each polygon's outer ring is a loop
with marker 1, each of its holes a loop with marker 2 and a hole point inside it. Rings with fewer
than N distinct vertices (default 4) are left out, as are repeated consecutive vertices and the
ring's closing vertex; nothing else is changed, so defects in the data stay in the file."""
import json
import math
import sys


def rings_of(geometry):
    polygons = [geometry["coordinates"]] if geometry["type"] == "Polygon" else geometry["coordinates"]
    for polygon in polygons:
        yield polygon


def clean(ring):
    out = []
    for p in ring:
        if not out or p != out[-1]:
            out.append(p)
    if len(out) > 1 and out[0] == out[-1]:
        out.pop()
    return out


def inside_point(loop):
    """A point strictly inside a simple polygon: the middle of the first inside stretch of the
    horizontal line halfway between two vertex heights near the middle."""
    ys = sorted(set(y for _, y in loop))
    mid = len(ys) // 2
    y = 0.5 * (ys[mid - 1] + ys[mid]) if len(ys) > 1 else ys[0]
    xs = []
    n = len(loop)
    for i in range(n):
        (x0, y0), (x1, y1) = loop[i], loop[(i + 1) % n]
        if (y0 > y) != (y1 > y):
            xs.append(x0 + (y - y0) * (x1 - x0) / (y1 - y0))
    xs.sort()
    return (0.5 * (xs[0] + xs[1]), y)


def main():
    args = sys.argv[1:]
    min_vertices = 4
    if "--min-vertices" in args:
        i = args.index("--min-vertices")
        min_vertices = int(args[i + 1])
        del args[i:i + 2]
    src, dst = args
    data = json.load(open(src))
    geometries = [f["geometry"] for f in data["features"]] if data["type"] == "FeatureCollection" else [data]
    polygons = []
    for g in geometries:
        for polygon in rings_of(g):
            rings = [clean(r) for r in polygon]
            if len(rings[0]) >= min_vertices:
                polygons.append([r for r in rings if len(r) >= min_vertices])
    pts = [p for polygon in polygons for ring in polygon for p in ring]
    lon0 = sum(p[0] for p in pts) / len(pts)
    lat0 = sum(p[1] for p in pts) / len(pts)
    r, c = 6371.0, math.cos(math.radians(lat0))

    def project(p):
        return (r * math.radians(p[0] - lon0) * c, r * math.radians(p[1] - lat0))

    vertices, segments, holes = [], [], []
    for polygon in polygons:
        for k, ring in enumerate(polygon):
            loop = [project(p) for p in ring]
            first = len(vertices)
            marker = 1 if k == 0 else 2
            for i, p in enumerate(loop):
                vertices.append((p, marker))
                segments.append((first + i, first + (i + 1) % len(loop), marker))
            if k > 0:
                holes.append(inside_point(loop))
    with open(dst, "w") as out:
        out.write(f"# {src.split('/')[-1]} projected by geojson_to_poly.py: equirectangular about "
                  f"lon {lon0:.6f}, lat {lat0:.6f}, in km\n")
        out.write(f"{len(vertices)} 2 0 1\n")
        for i, ((x, y), m) in enumerate(vertices):
            out.write(f"{i + 1} {x:.6f} {y:.6f} {m}\n")
        out.write(f"{len(segments)} 1\n")
        for i, (a, b, m) in enumerate(segments):
            out.write(f"{i + 1} {a + 1} {b + 1} {m}\n")
        out.write(f"{len(holes)}\n")
        for i, (x, y) in enumerate(holes):
            out.write(f"{i + 1} {x:.6f} {y:.6f}\n")


main()
