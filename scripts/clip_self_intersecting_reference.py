#!/usr/bin/env python3
"""Reference vectors for clipping self-intersecting polygons, computed with shapely (GEOS).

Writes core/tests/data/clip_self_intersecting.json, read by
core/tests/clip_self_intersecting.rs. Each case is a subject polygon, a window or a convex clip
polygon, whether the subject's ring intersects itself (shapely: `not LinearRing.is_simple`) and
the area shapely gives for `make_valid(Polygon(subject)).intersection(clip)`.

`make_valid` (GEOS "linework") keeps the parts of a self-intersecting polygon that the even-odd
rule covers: for a bow tie the two triangles, for a pentagram the five points without the
pentagon in the middle. The core reports that covered area; Sutherland–Hodgman keeps the
even-odd coverage (a half-plane cut changes no parity inside it), so the clipped area must equal
the area of the clipped valid polygon.

Coordinates are multiples of 1/8, exact in binary and in decimal. Rings with repeated vertices
or three consecutive collinear vertices (spikes, where is_simple and an edge test differ by
definition) are skipped.

Run:  pip install shapely && python3 scripts/clip_self_intersecting_reference.py
"""

import json
import random
from fractions import Fraction
from pathlib import Path

from shapely.geometry import LinearRing, Polygon, box
from shapely.validation import make_valid

SEED = 20261217
OUT = (
    Path(__file__).resolve().parent.parent
    / "core"
    / "tests"
    / "data"
    / "clip_self_intersecting.json"
)


def dec(x: Fraction) -> str:
    """The exact decimal of a multiple of 1/8."""
    s = f"{float(x):.3f}".rstrip("0").rstrip(".")
    assert Fraction(s) == x, (s, x)
    return "0" if s == "-0" else s


def grid(rng: random.Random, lo: int, hi: int) -> Fraction:
    return Fraction(rng.randint(lo * 8, hi * 8), 8)


def collinear(a, b, c) -> bool:
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) == 0


def usable(ring) -> bool:
    n = len(ring)
    if len(set(ring)) != n:
        return False
    return not any(collinear(ring[i], ring[(i + 1) % n], ring[(i + 2) % n]) for i in range(n))


def case(subject, clip, kind):
    poly = Polygon([(float(x), float(y)) for x, y in subject])
    if kind == "window":
        region = box(*(float(v) for v in clip))
    else:
        region = Polygon([(float(x), float(y)) for x, y in clip])
    return {
        "subject": [[dec(x), dec(y)] for x, y in subject],
        kind: [dec(v) for v in clip] if kind == "window" else [[dec(x), dec(y)] for x, y in clip],
        "self_intersecting": not LinearRing(poly.exterior.coords).is_simple,
        "area": make_valid(poly).intersection(region).area,
    }


def main() -> None:
    rng = random.Random(SEED)
    cases = []
    # Hand-picked: the bow tie inside the default window, a pentagram-like star, a bow tie
    # crossing the window.
    f = Fraction
    cases.append(case([(f(-1, 2), f(-1, 2)), (f(1, 2), f(1, 2)), (f(1, 2), f(-1, 2)), (f(-1, 2), f(1, 2))], (f(-1), f(-1), f(1), f(1)), "window"))
    star = [(f(0), f(2)), (f(1), f(-3, 2)), (f(-3, 2), f(1, 2)), (f(3, 2), f(1, 2)), (f(-1), f(-3, 2))]
    cases.append(case(star, (f(-1), f(-1), f(1), f(1)), "window"))
    cases.append(case([(f(-2), f(-2)), (f(2), f(2)), (f(2), f(-2)), (f(-2), f(2))], (f(-1), f(-1), f(1), f(1)), "window"))
    while len(cases) < 400:
        n = rng.randint(4, 9)
        subject = [(grid(rng, -2, 2), grid(rng, -2, 2)) for _ in range(n)]
        if not usable(subject):
            continue
        if rng.random() < 0.75:
            x0, x1 = sorted({grid(rng, -2, 2) for _ in range(2)} | {Fraction(9)})[:2]
            y0, y1 = sorted({grid(rng, -2, 2) for _ in range(2)} | {Fraction(9)})[:2]
            if x1 == 9 or y1 == 9:
                continue
            cases.append(case(subject, (x0, y0, x1, y1), "window"))
        else:
            # A convex triangle in either orientation.
            tri = [(grid(rng, -2, 2), grid(rng, -2, 2)) for _ in range(3)]
            if collinear(*tri):
                continue
            cases.append(case(subject, tri, "clip_polygon"))
    OUT.write_text(json.dumps({"seed": SEED, "cases": cases}, indent=1) + "\n")
    crossing = sum(c["self_intersecting"] for c in cases)
    print(f"{len(cases)} cases, {crossing} self-intersecting, written to {OUT}")


if __name__ == "__main__":
    main()
