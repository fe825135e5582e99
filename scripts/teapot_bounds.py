"""Independent reference for the teapot tessellation (core/src/render/teapot.rs).

Reads core/data/newell_teapot.txt, evaluates every bicubic patch with de Casteljau's algorithm
(the Rust code uses the Bernstein form) and prints, in the renderer's y-up frame
(x, z, -y of the data):
- the bounding box of the vertices of an n x n grid per patch, for n = 8 and 16;
- the bounding box of the surface itself, from a 100 x 100 grid refined by golden-section
  search on the spout's x maximum.
Run: python3 scripts/teapot_bounds.py
"""

import os

HERE = os.path.dirname(os.path.abspath(__file__))


def load():
    lines = [
        l.strip()
        for l in open(os.path.join(HERE, "..", "core", "data", "newell_teapot.txt"))
        if l.strip() and not l.startswith("#")
    ]
    n = int(lines[0])
    patches = [[int(x) - 1 for x in l.split(",")] for l in lines[1 : 1 + n]]
    m = int(lines[1 + n])
    pts = [tuple(float(x) for x in l.split(",")) for l in lines[2 + n : 2 + n + m]]
    return patches, pts


def casteljau(p, t):
    p = list(p)
    while len(p) > 1:
        p = [tuple(a + t * (b - a) for a, b in zip(p[i], p[i + 1])) for i in range(len(p) - 1)]
    return p[0]


def point(patch, pts, u, v):
    # Rows of the 4 x 4 grid run along v, columns along u.
    rows = [casteljau([pts[patch[4 * i + j]] for j in range(4)], v) for i in range(4)]
    x, y, z = casteljau(rows, u)
    return (x, z, -y)


def bounds(patches, pts, n):
    lo = [float("inf")] * 3
    hi = [float("-inf")] * 3
    for patch in patches:
        for i in range(n + 1):
            for j in range(n + 1):
                p = point(patch, pts, i / n, j / n)
                lo = [min(a, b) for a, b in zip(lo, p)]
                hi = [max(a, b) for a, b in zip(hi, p)]
    return lo, hi


def main():
    patches, pts = load()
    for n in (8, 16):
        lo, hi = bounds(patches, pts, n)
        print(f"grid {n}: min {lo} max {hi}")
    lo, hi = bounds(patches, pts, 100)
    print(f"surface (100): min {lo} max {hi}")
    # The spout's tip: maximise x over patches 16-19 along u at v = 0 (y = 0 section).
    best = 0.0
    for k in range(16, 20):
        for v in (0.0, 1.0):
            a, b = 0.0, 1.0
            g = (5 ** 0.5 - 1) / 2
            for _ in range(200):
                c, d = b - g * (b - a), a + g * (b - a)
                if point(patches[k], pts, c, v)[0] > point(patches[k], pts, d, v)[0]:
                    b = d
                else:
                    a = c
            best = max(best, point(patches[k], pts, (a + b) / 2, v)[0])
    print(f"spout tip x_max = {best:.10f}")


if __name__ == "__main__":
    main()
