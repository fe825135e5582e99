#!/usr/bin/env python3
"""Reference data for core/tests/raytrace_reference.rs (issue #14).

Point in polygon: random star-shaped polygons with integer coordinates in a random plane
(P = O + u·a + v·b with integer a, b), the point S in the same plane; shapely decides in the
(u, v) plane (the answer is invariant under the affine map): `covers` (inside or on the
boundary) and whether S lies on the boundary.

Intersections: random rays against spheres, planes and triangles, the α of every meeting
point computed with numpy (the quadratic's roots, the plane's α, the barycentric test).

Run: python3 scripts/raytrace_reference.py > core/tests/data/raytrace_reference.json
"""
import json
import math
import random

import numpy as np
from shapely.geometry import Point, Polygon

rng = random.Random(14)


def star_polygon(n):
    while True:
        cx, cy = rng.randint(-3, 3), rng.randint(-3, 3)
        pts = set()
        while len(pts) < n:
            pts.add((cx + rng.randint(-6, 6), cy + rng.randint(-6, 6)))
        pts = [p for p in pts if p != (cx, cy)]
        if len(pts) < 3:
            continue
        pts.sort(key=lambda p: (math.atan2(p[1] - cy, p[0] - cx), (p[0] - cx) ** 2 + (p[1] - cy) ** 2))
        poly = Polygon(pts)
        if poly.is_valid and poly.area > 0:
            return pts, poly


def plane_basis():
    while True:
        a = [rng.randint(-2, 2) for _ in range(3)]
        b = [rng.randint(-2, 2) for _ in range(3)]
        if np.linalg.norm(np.cross(a, b)) > 0:
            return a, b


cases = []
for k in range(400):
    n = rng.randint(3, 9)
    pts, poly = star_polygon(n)
    a, b = plane_basis()
    o = [rng.randint(-5, 5) for _ in range(3)]
    to3 = lambda u, v: [o[i] + u * a[i] + v * b[i] for i in range(3)]
    # Points on the integer grid hit vertices and edges often (the special cases).
    for _ in range(6):
        su, sv = rng.randint(-8, 8), rng.randint(-8, 8)
        if rng.random() < 0.3:
            su, sv = su + 0.5, sv
        p = Point(su, sv)
        cases.append({
            "polygon": [to3(u, v) for (u, v) in pts],
            "point": to3(su, sv),
            "covers": bool(poly.covers(p)),
            "boundary": bool(poly.boundary.distance(p) == 0.0),
        })

rays = []
for k in range(300):
    v = np.array([rng.randint(-5, 5) for _ in range(3)], dtype=float)
    r = np.array([rng.randint(-3, 3) for _ in range(3)], dtype=float)
    if not r.any():
        r[2] = 1.0
    kind = ["sphere", "plane", "triangle"][k % 3]
    if kind == "sphere":
        c = np.array([rng.randint(-4, 4) for _ in range(3)], dtype=float)
        radius = rng.randint(1, 4)
        a_, b_, c_ = r @ r, 2 * r @ (v - c), (v - c) @ (v - c) - radius ** 2
        d = b_ * b_ - 4 * a_ * c_
        alphas = [] if d < 0 else sorted({(-b_ - math.sqrt(d)) / (2 * a_), (-b_ + math.sqrt(d)) / (2 * a_)})
        rays.append({"kind": kind, "origin": v.tolist(), "direction": r.tolist(),
                     "center": c.tolist(), "radius": radius, "alphas": alphas})
    elif kind == "plane":
        p = np.array([rng.randint(-4, 4) for _ in range(3)], dtype=float)
        nrm = np.array([rng.randint(-2, 2) for _ in range(3)], dtype=float)
        if not nrm.any():
            nrm[1] = 1.0
        nr = nrm @ r
        alphas = [] if nr == 0 else [float(nrm @ (p - v) / nr)]
        rays.append({"kind": kind, "origin": v.tolist(), "direction": r.tolist(),
                     "point": p.tolist(), "normal": nrm.tolist(), "alphas": alphas})
    else:
        while True:
            tri = np.array([[rng.randint(-4, 4) for _ in range(3)] for _ in range(3)], dtype=float)
            n = np.cross(tri[1] - tri[0], tri[2] - tri[0])
            if n.any():
                break
        alphas = []
        nr = n @ r
        if nr != 0:
            al = n @ (tri[0] - v) / nr
            q = v + al * r
            # Solve q − A = β e1 + γ e2 by least squares (exact for a point in the plane).
            m = np.stack([tri[1] - tri[0], tri[2] - tri[0]], axis=1)
            (beta, gamma), *_ = np.linalg.lstsq(m, q - tri[0], rcond=None)
            if beta >= -1e-12 and gamma >= -1e-12 and beta + gamma <= 1 + 1e-12:
                alphas = [float(al)]
        rays.append({"kind": kind, "origin": v.tolist(), "direction": r.tolist(),
                     "vertices": tri.tolist(), "alphas": alphas})

print(json.dumps({"point_in_polygon": cases, "rays": rays}))
