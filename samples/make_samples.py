#!/usr/bin/env python3
"""Writes the sample domains in samples/ as Triangle .poly files (1-based).

Each boundary is discretised here at a spacing that gives a few thousand triangles when a domain
is meshed with the sizes of its own boundary edges. Run from anywhere:

    python3 samples/make_samples.py

Markers: 1 outer boundary, 2 holes / targets, 3 interior constraints.
"""

import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


class Poly:
    def __init__(self):
        self.vertices = []  # (x, y, marker)
        self.segments = []  # (a, b, marker), 0-based here
        self.holes = []
        self.regions = []  # (x, y, attribute, max_area)

    def add_vertex(self, p, marker):
        self.vertices.append((float(p[0]), float(p[1]), marker))
        return len(self.vertices) - 1

    def add_loop(self, points, marker):
        first = len(self.vertices)
        for p in points:
            self.add_vertex(p, marker)
        n = len(points)
        for i in range(n):
            self.segments.append((first + i, first + (i + 1) % n, marker))
        return first

    def add_chain(self, points, marker):
        ids = [self.add_vertex(p, marker) for p in points]
        for a, b in zip(ids, ids[1:]):
            self.segments.append((a, b, marker))
        return ids

    def write(self, name, comments):
        path = os.path.join(HERE, name)
        with open(path, "w") as out:
            for line in comments:
                out.write("# " + line + "\n" if line else "#\n")
            out.write("# Written by samples/make_samples.py; numbering starts at 1.\n")
            out.write("# vertices: count, dimension, attributes, markers\n")
            out.write("%d 2 0 1\n" % len(self.vertices))
            for i, (x, y, m) in enumerate(self.vertices):
                out.write("%d %r %r %d\n" % (i + 1, x, y, m))
            out.write("# segments: count, markers\n")
            out.write("%d 1\n" % len(self.segments))
            for i, (a, b, m) in enumerate(self.segments):
                out.write("%d %d %d %d\n" % (i + 1, a + 1, b + 1, m))
            out.write("# holes\n%d\n" % len(self.holes))
            for i, (x, y) in enumerate(self.holes):
                out.write("%d %r %r\n" % (i + 1, float(x), float(y)))
            if self.regions:
                out.write("# regions: x y attribute maximum-area\n%d\n" % len(self.regions))
                for i, (x, y, a, area) in enumerate(self.regions):
                    out.write("%d %r %r %r %r\n" % (i + 1, float(x), float(y), float(a),
                                                    float(area)))
        return path


def lerp(p, q, t):
    return (p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t)


def dist(p, q):
    return math.hypot(q[0] - p[0], q[1] - p[1])


def split_polygon(corners, h, closed=True):
    """The corners with every side split evenly into pieces no longer than h."""
    points = []
    n = len(corners)
    for i in range(n if closed else n - 1):
        p, q = corners[i], corners[(i + 1) % n]
        pieces = max(1, math.ceil(dist(p, q) / h - 1e-9))
        for k in range(pieces):
            points.append(lerp(p, q, k / pieces))
    if not closed:
        points.append(corners[-1])
    return points


def resample_polyline(points, h, closed=True):
    """Evenly spaced points along a polyline (by arc length), pieces no longer than h."""
    pts = list(points) + ([points[0]] if closed else [])
    lengths = [dist(p, q) for p, q in zip(pts, pts[1:])]
    total = sum(lengths)
    pieces = max(3 if closed else 1, math.ceil(total / h - 1e-9))
    out, edge, before = [], 0, 0.0
    for k in range(pieces if closed else pieces + 1):
        s = total * k / pieces
        while edge + 1 < len(lengths) and before + lengths[edge] < s:
            before += lengths[edge]
            edge += 1
        t = 0.0 if lengths[edge] == 0 else min(1.0, (s - before) / lengths[edge])
        out.append(lerp(pts[edge], pts[edge + 1], t))
    if not closed:
        out[-1] = points[-1]
    return out


def circle(centre, radius, h, clockwise=False):
    n = max(8, math.ceil(2 * math.pi * radius / h))
    sign = -1 if clockwise else 1
    return [(centre[0] + radius * math.cos(sign * 2 * math.pi * k / n),
             centre[1] + radius * math.sin(sign * 2 * math.pi * k / n)) for k in range(n)]


def rectangle(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def square_circle_hole():
    h = 0.025
    p = Poly()
    p.add_loop(split_polygon(rectangle(0, 0, 1, 1), h), 1)
    p.add_loop(circle((0.5, 0.5), 0.25, h, clockwise=True), 2)
    p.holes.append((0.5, 0.5))
    return p.write("square_circle_hole.poly", [
        "Square with a circle hole: the unit square minus a circle of radius 0.25 at its centre,",
        "every boundary edge about 0.025 long (the seed's 'square with circle target', and the",
        "benchmark domain at a coarse spacing)."])


def ogive_target():
    # A tangent-ogive nose of length 1.5 on a body of radius 0.5, then a cylinder of length 3 and
    # a flat base, pointing into the flow from the left, in a 10 x 5 channel.
    radius, nose, body = 0.5, 1.5, 3.0
    rho = (radius ** 2 + nose ** 2) / (2 * radius)
    tip = (2.5, 2.5)
    h_target, h_far = 0.05, 0.25

    def ogive_y(x):  # half-thickness at distance x behind the tip
        return math.sqrt(rho ** 2 - (nose - x) ** 2) + radius - rho

    dense = [(tip[0] + nose * k / 1000, tip[1] + ogive_y(nose * k / 1000)) for k in range(1001)]
    upper = resample_polyline(dense, h_target, closed=False)  # tip to shoulder, upper side
    upper += split_polygon([upper[-1], (tip[0] + nose + body, tip[1] + radius)], h_target,
                           closed=False)[1:]
    lower = [(x, 2 * tip[1] - y) for x, y in upper]
    base = split_polygon([upper[-1], lower[-1]], h_target, closed=False)[1:-1]
    # Clockwise: tip, along the upper side, down the base, back along the lower side.
    target = upper + base + lower[::-1][:-1]
    p = Poly()
    p.add_loop(split_polygon(rectangle(0, 0, 10, 5), h_far), 1)
    p.add_loop(target, 2)
    p.holes.append((tip[0] + nose + 0.5 * body, tip[1]))
    return p.write("ogive_target.poly", [
        "Rectangle with an ogival target: a 10 x 5 channel around a projectile-like body, a",
        "tangent-ogive nose (length 1.5, radius 0.5) on a cylinder of length 3, flat base.",
        "Boundary edges: 0.25 on the channel, 0.05 on the body."])


def naca0012():
    # NACA 0012, chord 1, closed trailing edge; cosine spacing clusters points at both ends.
    def thickness(x):
        if x == 1.0:
            return 0.0  # the closed trailing edge, exactly
        return 0.6 * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x ** 2 + 0.2843 * x ** 3
                      - 0.1036 * x ** 4)

    n = 100  # pieces per side
    xs = [0.5 * (1 - math.cos(math.pi * k / n)) for k in range(n + 1)]
    upper = [(x, thickness(x)) for x in xs]  # leading edge to trailing edge
    lower = [(x, -thickness(x)) for x in xs]
    # Clockwise: from the trailing edge along the upper side to the leading edge, then back below.
    airfoil = upper[::-1] + lower[1:-1]
    p = Poly()
    far = split_polygon(rectangle(-5, -5, 6, 5), 1.0)
    p.add_loop(far, 1)
    p.add_loop(airfoil, 2)
    p.holes.append((0.5, 0.0))
    edges = [dist(a, b) for a, b in zip(airfoil, airfoil[1:] + airfoil[:1])]
    return p.write("naca0012.poly", [
        "Rectangle with a NACA 0012 airfoil: chord 1 (leading edge at the origin), closed trailing",
        "edge, %d cosine-spaced pieces per side: edges from %.2g (trailing edge) and %.2g"
        % (n, min(edges), edges[n - 1]),
        "(leading edge) to %.2g mid-chord, %.2g on average, in an 11 x 10 far field of unit"
        % (max(edges), sum(edges) / len(edges)),
        "edges: graded sizes, the far field's edges about 100 times the airfoil's."])


def e_shape():
    h = 0.08
    outline = [(0, 0), (3, 0), (3, 1), (1, 1), (1, 2), (2.5, 2), (2.5, 3), (1, 3), (1, 4), (3, 4),
               (3, 5), (0, 5)]
    p = Poly()
    p.add_loop(split_polygon(outline, h), 1)
    return p.write("e_shape.poly", [
        "An E-shape, 3 wide and 5 tall, arms 1 thick (the middle arm 1.5 long): re-entrant",
        "corners for the front to close around. Boundary edges about 0.08."])


def plate_with_holes():
    h = 0.07
    p = Poly()
    p.add_loop(split_polygon(rectangle(0, 0, 4, 2), h), 1)
    # Three rows of round holes of graded size, a slot and a square cut-out.
    for row, y in enumerate((0.4, 1.0, 1.6)):
        for col in range(6):
            x = 0.45 + 0.62 * col
            if row == 1 and col in (2, 3):
                continue  # the slot goes here
            r = 0.1 + 0.018 * col + 0.02 * (row % 2)
            p.add_loop(circle((x, y), r, h * 0.8, clockwise=True), 2)
            p.holes.append((x, y))
    slot = []  # a stadium between the two missing holes of the middle row
    cx, cy, half, r = 2.0, 1.0, 0.3, 0.12
    for k in range(13):
        a = -0.5 * math.pi + math.pi * k / 12
        slot.append((cx + half + r * math.cos(a), cy + r * math.sin(a)))
    for k in range(13):
        a = 0.5 * math.pi + math.pi * k / 12
        slot.append((cx - half + r * math.cos(a), cy + r * math.sin(a)))
    p.add_loop(resample_polyline(slot[::-1], h * 0.8), 2)
    p.holes.append((cx, cy))
    return p.write("plate_with_holes.poly", [
        "A plate with many holes: a 4 x 2 plate with 16 round holes of graded radius (0.1 to",
        "0.21) in three rows and a slot in the middle row. Boundary edges about 0.07 on the plate,",
        "0.056 around the holes. The editor opens this one by default."])


def map_outline():
    # A Kentucky-like outline from rough border points (longitude, latitude), in degrees of
    # latitude (longitudes scaled by cos 37.5 degrees). The northern border follows the Ohio
    # river: a deterministic midpoint displacement adds its meanders. The New Madrid bend, a
    # small separate piece in the south-west, makes the domain two disconnected parts.
    south_and_east = [(-89.42, 36.50), (-88.07, 36.50), (-88.05, 36.68), (-87.3, 36.64),
                      (-86.5, 36.65), (-85.6, 36.62), (-84.8, 36.59), (-83.68, 36.60),
                      (-83.35, 36.76), (-83.0, 36.85), (-82.8, 37.0), (-82.4, 37.25),
                      (-82.0, 37.55), (-82.45, 37.9), (-82.6, 38.17)]
    ohio = [(-82.6, 38.17), (-83.0, 38.7), (-83.6, 38.63), (-84.2, 38.8), (-84.8, 39.1),
            (-85.4, 38.73), (-85.8, 38.28), (-86.3, 38.0), (-86.5, 37.9), (-87.0, 37.9),
            (-87.6, 37.9), (-88.1, 37.5), (-88.5, 37.07), (-89.1, 37.0), (-89.2, 36.9),
            (-89.42, 36.50)]
    scale = math.cos(math.radians(37.5))

    def xy(lon_lat):
        return ((lon_lat[0] + 89.5) * scale, lon_lat[1] - 36.5)

    state = 12345

    def random01():
        nonlocal state
        state = (1103515245 * state + 12345) % (1 << 31)
        return state / float(1 << 31)

    def meander(points, depth):
        if depth == 0:
            return points
        out = [points[0]]
        for p, q in zip(points, points[1:]):
            m = lerp(p, q, 0.5)
            length = dist(p, q)
            nx, ny = -(q[1] - p[1]) / length, (q[0] - p[0]) / length
            offset = (random01() - 0.5) * 0.25 * length
            out += [(m[0] + nx * offset, m[1] + ny * offset), q]
        return meander(out, depth - 1)

    h = 0.08
    river = meander([xy(p) for p in ohio], 4)
    outline = [xy(p) for p in south_and_east[:-1]] + river[:-1]
    p = Poly()
    p.add_loop(resample_polyline(outline, h), 1)
    bend = [xy(p) for p in [(-89.56, 36.47), (-89.48, 36.47), (-89.465, 36.53), (-89.50, 36.57),
                            (-89.57, 36.54)]]
    p.add_loop(resample_polyline(bend, 0.025), 1)
    return p.write("map_outline.poly", [
        "A map-like outline: a Kentucky-like state border in degrees of latitude, straight",
        "southern borders, a jagged eastern one, the meandering Ohio river in the north, and a",
        "small separate piece (the New Madrid bend) in the south-west. Edges about 0.08,",
        "0.025 around the small piece."])


def interior_constraint():
    h = 0.04
    p = Poly()
    p.add_loop(split_polygon(rectangle(0, 0, 2, 1), h), 1)
    p.add_chain(split_polygon([(0.5, 0.3), (1.5, 0.7)], h, closed=False), 3)
    return p.write("interior_constraint.poly", [
        "A domain with an interior constraint segment: a 2 x 1 rectangle crossed by a straight",
        "constraint from (0.5, 0.3) to (1.5, 0.7) (a crack or a material seam) that the mesh",
        "must follow, with triangles on both sides. Edges about 0.04."])


def narrow_slit():
    h = 0.025
    w = 0.004
    outline = [(0, 0), (1, 0), (1, 1), (0.5 + w / 2, 1), (0.5 + w / 2, 0.3), (0.5 - w / 2, 0.3),
               (0.5 - w / 2, 1), (0, 1)]
    p = Poly()
    p.add_loop(split_polygon(outline, h), 1)
    return p.write("narrow_slit.poly", [
        "A narrow slit, the 'bad front' case: the unit square with a slit 0.004 wide cut from the",
        "top edge down to y = 0.3. Boundary edges are 0.025, six times the slit's width, so the",
        "front nodes across the slit sit inside every candidate ball and the optimal points of",
        "one side land beyond the other: only the front-crossing tests keep triangles out."])


def gigo_nearby_nodes():
    h = 0.025
    gap = 0.002
    p = Poly()
    p.add_loop(split_polygon(rectangle(0, 0, 1, 1), h), 1)
    # A diamond whose lowest corner sits straight above the bottom edge's vertex at x = 0.5.
    half = 0.2
    centre = (0.5, gap + half)
    diamond = [(0.5, gap), (0.5 - half, centre[1]), (0.5, centre[1] + half),
               (0.5 + half, centre[1])]  # clockwise
    p.add_loop(split_polygon(diamond, h), 2)
    p.holes.append(centre)
    return p.write("gigo_nearby_nodes.poly", [
        "Garbage in, garbage out: two nearby nodes. A diamond-shaped hole in the unit square",
        "comes within 0.002 of the bottom edge: its lowest corner sits straight above a vertex",
        "of that edge, though both loops have edges of 0.025. Valid, but the triangles between",
        "the two nodes cannot be good."])


def gigo_tiny_edge():
    h = 0.025
    points = split_polygon(rectangle(0, 0, 1, 1), h)
    # A vertex 1e-4 after the bottom edge's vertex at x = 0.5: one edge 250 times shorter than
    # its neighbours.
    i = points.index((0.5, 0.0))
    points.insert(i + 1, (0.5 + 1e-4, 0.0))
    p = Poly()
    p.add_loop(points, 1)
    return p.write("gigo_tiny_edge.poly", [
        "Garbage in, garbage out: a tiny edge. The unit square with boundary edges of 0.025, except",
        "one edge of 0.0001 on the bottom side at x = 0.5."])


def gigo_tiny_angle():
    h = 0.025
    # A needle 1 long and 0.02 wide at its base, sticking out of the square's left side: its tip
    # angle is about 1.15 degrees.
    corners = [(0, 0), (1, 0), (1, 1), (0, 1), (0, 0.51), (-1, 0.5), (0, 0.49)]
    p = Poly()
    p.add_loop(split_polygon(corners, h), 1)
    return p.write("gigo_tiny_angle.poly", [
        "Garbage in, garbage out: a tiny angle. The unit square with a needle 1 long and 0.02 wide",
        "at its base sticking out to the left; its tip angle is 1.15 degrees. Edges about 0.025."])


if __name__ == "__main__":
    for make in (square_circle_hole, ogive_target, naca0012, e_shape, plate_with_holes,
                 map_outline, interior_constraint, narrow_slit, gigo_nearby_nodes, gigo_tiny_edge,
                 gigo_tiny_angle):
        print(make())
