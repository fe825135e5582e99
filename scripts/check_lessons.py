#!/usr/bin/env python3
"""Checks the lesson texts in lessons/*/{en,de}.md.

1. Numbers: every worked example of the lessons is recomputed here, with exact fractions
   (fractions.Fraction) wherever the lesson's numbers are rational, and compared with the
   values the lessons print. The functions follow the conventions of /work/shared/SYLLABUS.md
   (clip edges L, R, B, T; the scanline's half-open rule; ties go NE; ...), not the Rust code,
   so a disagreement between the two shows up as a failing test on the Rust side.
2. Form: code lines short enough for the lesson pane (about 380 px, some 50 characters of
   monospace), tables narrow enough to need no scrolling, one German word per concept (the
   glossary of the syllabus), no decimal comma inside a tuple or matrix of a German lesson,
   no Unicode subscript digits outside the canvas labels P₀, P₁ and d₀, and no lesson text
   that would duplicate a label the UI tests look up exactly.

Run from the repository root:  python3 scripts/check_lessons.py   (standard library only)
Exit status 1 when anything fails; every failure is printed with file and line.
"""

import math
import re
import sys
from fractions import Fraction as F
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LESSONS = ROOT / "lessons"
FAILURES = []


def check(what, got, want):
    """Records a failure when `got` differs from `want` (numbers within 5e-5 when floats)."""
    if isinstance(got, float) or isinstance(want, float):
        ok = abs(float(got) - float(want)) <= 5e-5
    elif isinstance(got, (tuple, list)) and isinstance(want, (tuple, list)):
        ok = len(got) == len(want) and all(
            (abs(float(a) - float(b)) <= 5e-5) if isinstance(a, float) or isinstance(b, float)
            else a == b
            for a, b in zip(got, want)
        )
    else:
        ok = got == want
    if not ok:
        FAILURES.append(f"numbers: {what}: got {got!r}, lesson says {want!r}")


def q(s):
    """An exact number from its decimal text."""
    return F(s)


# ---------------------------------------------------------------------------------------------
# Bresenham (lessons/bresenham)
# ---------------------------------------------------------------------------------------------

def bresenham(p0, p1, ties_ne=True):
    """The midpoint algorithm with the reduction of the syllabus; rows (u, v, d, choice, pixel)."""
    (x0, y0), (x1, y1) = p0, p1
    dx, dy = x1 - x0, y1 - y0
    swap = abs(dy) > abs(dx)
    a0, b0, a1, b1 = (y0, x0, y1, x1) if swap else (x0, y0, x1, y1)
    rev = a1 < a0
    if rev:
        a0, a1, b0, b1 = a1, a0, b1, b0
    mirror = b1 < b0
    u0, v0, u1, v1 = (a0, -b0, a1, -b1) if mirror else (a0, b0, a1, b1)
    big_dx, big_dy = u1 - u0, v1 - v0

    def back(u, v):
        b = -v if mirror else v
        return (b, u) if swap else (u, b)

    d, u, v, rows = 2 * big_dy - big_dx, u0, v0, []
    while u < u1:
        ne = d >= 0 if ties_ne else d > 0
        rows.append((u, v, d, "NE" if ne else "E", back(u, v)))
        if ne:
            d, v = d + 2 * (big_dy - big_dx), v + 1
        else:
            d += 2 * big_dy
        u += 1
    rows.append((u, v, None, None, back(u, v)))
    return {"swap": swap, "reversed": rev, "mirror": mirror, "reduced": ((u0, v0), (u1, v1)),
            "Dx": big_dx, "Dy": big_dy, "rows": rows}


def check_bresenham():
    r = bresenham((0, 0), (8, 3))
    check("bresenham (0,0)→(8,3) d column", [row[2] for row in r["rows"][:-1]],
          [-2, 4, -6, 0, -10, -4, 2, -8])
    check("bresenham (0,0)→(8,3) choices", [row[3] for row in r["rows"][:-1]],
          ["E", "NE", "E", "NE", "E", "E", "NE", "E"])
    check("bresenham (0,0)→(8,3) pixels", [row[4] for row in r["rows"]],
          [(0, 0), (1, 0), (2, 1), (3, 1), (4, 2), (5, 2), (6, 2), (7, 3), (8, 3)])
    # Ties to E: row 3 picks (4, 1) instead of (4, 2).
    check("bresenham ties to E, pixel 4", bresenham((0, 0), (8, 3), False)["rows"][4][4], (4, 1))
    # Start value: d = 2 F(x0 + 1, y0 + ½) with F(x, y) = Dy·x − Dx·y (b = 0 through the origin).
    f = lambda x, y: 3 * x - 8 * y  # noqa: E731
    check("bresenham d0 = 2F(1, 1/2)", 2 * f(1, F(1, 2)), -2)
    check("bresenham wrong midpoint 2F(1/2, 1/2)", 2 * f(F(1, 2), F(1, 2)), -5)
    # The wrong δ = m_y − y_line with the rule δ < 0 → E: the line runs up the diagonal.
    x, y, deltas, pix = 0, 0, [], [(0, 0)]
    while x < 8:
        delta = (y + F(1, 2)) - F(3, 8) * (x + 1)
        deltas.append(delta)
        if delta >= 0:
            y += 1
        x += 1
        pix.append((x, y))
    check("bresenham wrong δ at the first midpoint", deltas[0], F(1, 8))
    check("bresenham d = −2·Dx·δ", -2 * 8 * deltas[0], -2)
    check("bresenham wrong δ end pixel", pix[-1], (8, 8))
    # Ties on (0,0)→(6,3) differ in columns 1, 3, 5.
    ne = [row[4] for row in bresenham((0, 0), (6, 3), True)["rows"]]
    e = [row[4] for row in bresenham((0, 0), (6, 3), False)["rows"]]
    check("bresenham ties differ in columns", [i for i in range(7) if ne[i] != e[i]], [1, 3, 5])
    # The reduced octant: (1, 9) → (3, 0).
    r = bresenham((1, 9), (3, 0))
    check("bresenham (1,9)→(3,0) reduction", (r["swap"], r["reversed"], r["mirror"]),
          (True, True, True))
    check("bresenham (1,9)→(3,0) reduced line", r["reduced"], ((0, -3), (9, -1)))
    check("bresenham (1,9)→(3,0) Dx, Dy, d", (r["Dx"], r["Dy"], 2 * r["Dy"] - r["Dx"]), (9, 2, -5))
    check("bresenham (1,9)→(3,0) rows", [row[:4] for row in r["rows"]],
          [(0, -3, -5, "E"), (1, -3, -1, "E"), (2, -3, 3, "NE"), (3, -2, -11, "E"),
           (4, -2, -7, "E"), (5, -2, -3, "E"), (6, -2, 1, "NE"), (7, -1, -13, "E"),
           (8, -1, -9, "E"), (9, -1, None, None)])
    check("bresenham (1,9)→(3,0) pixels", [row[4] for row in r["rows"]],
          [(3, 0), (3, 1), (3, 2), (2, 3), (2, 4), (2, 5), (2, 6), (1, 7), (1, 8), (1, 9)])
    pix = [row[4] for row in r["rows"]]
    compass = {(0, 1): "N", (-1, 1): "NW"}
    check("bresenham (1,9)→(3,0) step column",
          [compass[(b[0] - a[0], b[1] - a[1])] for a, b in zip(pix, pix[1:])],
          ["N", "N", "NW", "N", "N", "N", "NW", "N", "N"])
    # Drawn the other way round: the same pixels.
    check("bresenham reversed gives the same pixels",
          sorted(row[4] for row in bresenham((3, 0), (1, 9))["rows"]),
          sorted(row[4] for row in r["rows"]))


# ---------------------------------------------------------------------------------------------
# Window to viewport (lessons/window-viewport)
# ---------------------------------------------------------------------------------------------

def wtv(window, viewport, p, y_down=False):
    (wx0, wy0, wx1, wy1), (vx0, vy0, vx1, vy1) = window, viewport
    sx, sy = F(vx1 - vx0, 1) / (wx1 - wx0), F(vy1 - vy0, 1) / (wy1 - wy0)
    qx = vx0 + sx * (p[0] - wx0)
    qy = vy0 + sy * ((wy1 - p[1]) if y_down else (p[1] - wy0))
    return qx, qy


def check_wtv():
    w, v = (-1, -1, 3, 2), (0, 0, 400, 300)
    check("wtv P1", wtv(w, v, (0, 0)), (100, 100))
    check("wtv P2", wtv(w, v, (2, q("1.5"))), (300, 250))
    check("wtv P3", wtv(w, v, (-1, 2)), (0, 300))
    check("wtv thirds", wtv((0, 0, 3, 3), (0, 0, 100, 100), (1, 1)), (F(100, 3), F(100, 3)))
    check("wtv y down", wtv((0, 0, 4, 3), (0, 0, 800, 600), (0, 3), True), (0, 0))
    check("wtv y up formula on a screen", wtv((0, 0, 4, 3), (0, 0, 800, 600), (0, 3)), (0, 600))


# ---------------------------------------------------------------------------------------------
# Line clipping (lessons/clipping-lines)
# ---------------------------------------------------------------------------------------------

def wec4(p, win):
    x0, y0, x1, y1 = win
    return {"L": p[0] - x0, "R": x1 - p[0], "B": p[1] - y0, "T": y1 - p[1]}


def outcode(p, win):
    w = wec4(p, win)
    return "".join("1" if w[e] < 0 else "0" for e in "LRBT")


def outcode_loop(p1, p2, win, snap=True):
    """Cohen–Sutherland with WEC, edges L, R, B, T; returns (steps, visible or None)."""
    steps = []
    for e in "LRBT":
        c1, c2 = outcode(p1, win), outcode(p2, win)
        a = int(c1, 2) & int(c2, 2)
        o = int(c1, 2) | int(c2, 2)
        if a:
            steps.append((e, "reject"))
            return steps, None
        if o == 0:
            steps.append((e, "accept"))
            return steps, (p1, p2)
        w1, w2 = wec4(p1, win)[e], wec4(p2, win)[e]
        if w1 < 0 or w2 < 0:
            alpha = w1 / (w1 - w2)
            pt = (p1[0] + alpha * (p2[0] - p1[0]), p1[1] + alpha * (p2[1] - p1[1]))
            if snap:
                x0, y0, x1, y1 = win
                pt = {"L": (x0, pt[1]), "R": (x1, pt[1]), "B": (pt[0], y0), "T": (pt[0], y1)}[e]
            if w1 < 0:
                p1 = pt
                steps.append((e, "P1", alpha, pt))
            else:
                p2 = pt
                steps.append((e, "P2", alpha, pt))
        else:
            steps.append((e, "nothing"))
    c1, c2 = outcode(p1, win), outcode(p2, win)
    if int(c1, 2) | int(c2, 2):
        return steps, None
    return steps, (p1, p2)


def liang_barsky(p1, p2, win):
    rows, a_in, a_out, reject = [], F(0), F(1), False
    w1, w2 = wec4(p1, win), wec4(p2, win)
    for k in "LRBT":
        p, qk = w1[k] - w2[k], w1[k]
        if p == 0:
            reject |= qk < 0
            rows.append((k, p, qk, None, a_in, a_out))
            continue
        r = qk / p
        if p < 0:
            a_in = max(a_in, r)
        else:
            a_out = min(a_out, r)
        rows.append((k, p, qk, r, a_in, a_out))
    return rows, (None if reject or a_in > a_out else (a_in, a_out))


def check_clip_lines():
    ndc = (F(-1), F(-1), F(1), F(1))
    p1, p2 = (F(-2), q("-0.5")), (F(2), q("1.5"))
    check("clip-lines wec P1", tuple(wec4(p1, ndc).values()), (-1, 3, F(1, 2), F(3, 2)))
    check("clip-lines wec P2", tuple(wec4(p2, ndc).values()), (3, -1, F(5, 2), F(-1, 2)))
    check("clip-lines outcodes", (outcode(p1, ndc), outcode(p2, ndc)), ("1000", "0101"))
    steps, vis = outcode_loop(p1, p2, ndc)
    check("clip-lines outcode loop", steps,
          [("L", "P1", F(1, 4), (-1, 0)), ("R", "P2", F(2, 3), (1, 1)), ("B", "accept")])
    rows, iv = liang_barsky(p1, p2, ndc)
    check("clip-lines LB p_k", [r[1] for r in rows], [-4, 4, -2, 2])
    check("clip-lines LB q_k/p_k", [r[3] for r in rows], [F(1, 4), F(3, 4), F(-1, 4), F(3, 4)])
    check("clip-lines LB interval", iv, (F(1, 4), F(3, 4)))
    pt = lambda a: (p1[0] + a * (p2[0] - p1[0]), p1[1] + a * (p2[1] - p1[1]))  # noqa: E731
    check("clip-lines LB ends", (pt(F(1, 4)), pt(F(3, 4))), ((-1, 0), (1, 1)))
    check("clip-lines α = 2/3 on the original segment", pt(F(2, 3)), (F(2, 3), F(5, 6)))
    # Degenerate segments.
    steps, vis = outcode_loop((F(-2), F(0)), (F(0), F(-2)), ndc)
    check("clip-lines through a corner", vis, ((-1, -1), (-1, -1)))
    check("clip-lines through a corner, α at B", steps[2][2], 0)
    check("clip-lines through a corner LB", liang_barsky((F(-2), F(0)), (F(0), F(-2)), ndc)[1],
          (F(1, 2), F(1, 2)))
    steps, vis = outcode_loop((F(-3), F(0)), (F(0), F(-3)), ndc)
    check("clip-lines past a corner", (vis, steps[0][3], steps[1]), (None, (-1, -2), ("R", "reject")))
    vis = outcode_loop((F(-1), q("0.5")), (F(2), F(0)), (F(0), F(0), F(1), F(1)))[1]
    check("clip-lines exact thirds", vis, ((0, F(1, 3)), (1, F(1, 6))))
    # Snapping: exact result, and the float loop without the assignment rejects.
    a, b = (q("0.21"), q("1.55")), (q("0.51"), q("-1.94"))
    vis = outcode_loop(a, b, ndc)[1]
    check("clip-lines snapping exact", vis, ((F(8979, 34900), 1), (F(14979, 34900), -1)))
    check("clip-lines snapping α at B", F(255, 349), (a[1] + 1) / ((a[1] + 1) - (b[1] + 1)))
    fl = outcode_loop((0.21, 1.55), (0.51, -1.94), (-1.0, -1.0, 1.0, 1.0), snap=False)
    check("clip-lines snapping: y after B in doubles", fl[0][2][3][1], -1.0000000000000002)
    check("clip-lines snapping: doubles reject", fl[1], None)


# ---------------------------------------------------------------------------------------------
# Polygon clipping (lessons/clipping-polygons)
# ---------------------------------------------------------------------------------------------

def sutherland_hodgman(poly, wec_of, edges, course=False, snap=None):
    """Clips `poly` edge by edge; wec_of(P, edge). The workbench writes a vertex on the edge once;
    `course=True` writes I whenever the case is in → out or out → in (so such a vertex twice).
    Returns the list of (edge, output list) stages."""
    stages, lst = [], list(poly)
    for e in edges:
        if not lst:
            break
        out = []
        for i in range(len(lst)):
            s, t = lst[i - 1], lst[i]
            ws, wt = wec_of(s, e), wec_of(t, e)

            def cut():
                a = ws / (ws - wt)
                p = tuple(sc + a * (tc - sc) for sc, tc in zip(s, t))
                return snap(p, e) if snap else p

            if ws >= 0 and wt >= 0:
                out.append(t)
            elif ws < 0 <= wt:
                if course or wt != 0:
                    out.append(cut())
                out.append(t)
            elif ws >= 0 > wt:
                if course or ws != 0:
                    out.append(cut())
        stages.append((e, out))
        lst = out
    return stages


def area(poly):
    s = 0
    for i in range(len(poly)):
        (x1, y1), (x2, y2) = poly[i - 1], poly[i]
        s += x1 * y2 - x2 * y1
    return s / 2


def check_clip_polygons():
    ndc = (F(-1), F(-1), F(1), F(1))
    w = lambda p, e: wec4(p, ndc)[e]  # noqa: E731
    tri = [(q("-0.5"), q("-0.5")), (F(2), F(0)), (F(0), F(2))]
    st = sutherland_hodgman(tri, w, "LRBT")
    check("clip-polygons triangle after R", st[1][1],
          [tri[0], (1, q("-0.2")), (1, 1), tri[2]])
    check("clip-polygons triangle after T", st[3][1],
          [(q("-0.2"), 1), tri[0], (1, q("-0.2")), (1, 1)])
    check("clip-polygons triangle area", area(st[3][1]), q("1.8"))
    course = sutherland_hodgman(tri, w, "LRBT", course=True)
    check("clip-polygons course: T output", course[3][1],
          [(q("-0.2"), 1), tri[0], (1, q("-0.2")), (1, 1), (1, 1)])
    check("clip-polygons course: area unchanged", area(course[3][1]), q("1.8"))
    # The U with its base outside the window (above T): two arms joined along T.
    u = [(q("-1.5"), F(2)), (q("-1.5"), F(0)), (q("-0.5"), F(0)), (q("-0.5"), q("1.5")),
         (q("0.5"), q("1.5")), (q("0.5"), F(0)), (q("1.5"), F(0)), (q("1.5"), F(2))]
    st = sutherland_hodgman(u, w, "LRBT")
    h = F(1, 2)
    check("clip-polygons U after L", st[0][1],
          [(-1, 2), (-1, 0), (-h, 0), (-h, F(3, 2)), (h, F(3, 2)), (h, 0), (F(3, 2), 0),
           (F(3, 2), 2)])
    check("clip-polygons U after R", st[1][1],
          [(1, 2), (-1, 2), (-1, 0), (-h, 0), (-h, F(3, 2)), (h, F(3, 2)), (h, 0), (1, 0)])
    check("clip-polygons U after B", st[2][1], st[1][1])
    check("clip-polygons U after T", st[3][1],
          [(1, 1), (-1, 1), (-1, 0), (-h, 0), (-h, 1), (h, 1), (h, 0), (1, 0)])
    check("clip-polygons U area", area(st[3][1]), 1)
    check("clip-polygons U course rule: same list",
          sutherland_hodgman(u, w, "LRBT", course=True)[3][1], st[3][1])
    # The old preset (base inside): one connected polygon of 8 vertices, area 2.
    old = [(q("-1.5"), q("-0.5")), (q("1.5"), q("-0.5")), (q("1.5"), q("1.5")),
           (q("0.5"), q("1.5")), (q("0.5"), F(0)), (q("-0.5"), F(0)), (q("-0.5"), q("1.5")),
           (q("-1.5"), q("1.5"))]
    res = sutherland_hodgman(old, w, "LRBT")[3][1]
    check("clip-polygons old U: 8 vertices, area 2", (len(res), area(res)), (8, 2))
    # Vertices on the edges: 4 vertices with either rule.
    oe = [(F(-1), F(-1)), (F(1), F(0)), (F(0), F(1)), (F(-1), q("0.5"))]
    check("clip-polygons on the edges", len(sutherland_hodgman(oe, w, "LRBT")[3][1]), 4)
    # Against a convex polygon (counter-clockwise triangle).
    qs = [(F(1), F(-1)), (F(5), F(3)), (F(-1), F(3))]

    def wec_convex(p, i):
        (ax, ay), (bx, by) = qs[i], qs[(i + 1) % 3]
        nx, ny = by - ay, -(bx - ax)
        return -(nx * (p[0] - ax) + ny * (p[1] - ay))

    sq = [(F(0), F(0)), (F(4), F(0)), (F(4), F(4)), (F(0), F(4))]
    st = sutherland_hodgman(sq, wec_convex, [0, 1, 2])
    check("clip-polygons convex Q1Q2", st[0][1], [(0, 0), (2, 0), (4, 2), (4, 4), (0, 4)])
    check("clip-polygons convex Q2Q3", st[1][1], [(0, 3), (0, 0), (2, 0), (4, 2), (4, 3)])
    check("clip-polygons convex Q3Q1", st[2][1],
          [(0, 3), (0, 1), (F(1, 2), 0), (2, 0), (4, 2), (4, 3)])
    check("clip-polygons convex area", area(st[2][1]), q("9.75"))
    check("clip-polygons convex wec at (0,0)", [wec_convex((0, 0), i) for i in range(3)], [8, 18, -2])
    # Homogeneous clip space: A, B, C with six WEC each.
    def wec6(p, e):
        x, y, z, ww = p
        return {"L": ww + x, "R": ww - x, "B": ww + y, "T": ww - y, "N": ww + z, "F": ww - z}[e]

    tri = [(F(0), F(0), F(0), F(1)), (F(3), F(0), F(1), F(2)), (F(0), F(3), F(1), F(2))]
    check("clip-polygons hom WEC B", [wec6(tri[1], e) for e in "LRBTNF"], [5, -1, 2, 2, 3, 1])
    st = sutherland_hodgman(tri, wec6, "LRBTNF")
    ndc_pts = [tuple(c / p[3] for c in p[:3]) for p in st[-1][1]]
    check("clip-polygons hom pentagon", ndc_pts,
          [(0, 1, F(1, 3)), (0, 0, 0), (1, 0, F(1, 3)), (1, h, h), (h, 1, h)])
    tri = [(F(0), F(0), F(0), F(2)), (h, F(0), F(-3), F(1)), (F(0), h, F(-2), F(1))]
    st = sutherland_hodgman(tri, wec6, "LRBTNF")
    check("clip-polygons hom near plane", st[-1][1],
          [(0, F(1, 3), F(-4, 3), F(4, 3)), (0, 0, 0, 2), (F(1, 4), 0, F(-3, 2), F(3, 2))])
    check("clip-polygons hom near plane NDC", [tuple(c / p[3] for c in p[:3]) for p in st[-1][1]],
          [(0, F(1, 4), -1), (0, 0, 0), (F(1, 6), 0, -1)])
    # Snapping in doubles.
    s, e = (-0.9, -0.5), (1.2, -0.5)
    a = (1 - s[0]) / ((1 - s[0]) - (1 - e[0]))
    check("clip-polygons snapping α in doubles", a, 0.9047619047619049)
    check("clip-polygons snapping x in doubles", s[0] + a * (e[0] - s[0]), 1.0000000000000004)
    corner = [(q("-1"), q("-0.7")), (q("3"), q("2.7")), (q("-0.5"), q("-0.8"))]
    check("clip-polygons corner triangle exact", len(sutherland_hodgman(corner, w, "LRBT")[3][1]), 4)
    wf = lambda p, e: wec4(p, (-1.0, -1.0, 1.0, 1.0))[e]  # noqa: E731

    def snap(p, e):
        return {"L": (-1.0, p[1]), "R": (1.0, p[1]), "B": (p[0], -1.0), "T": (p[0], 1.0)}[e]

    fl = [(-1.0, -0.7), (3.0, 2.7), (-0.5, -0.8)]
    check("clip-polygons corner triangle in doubles",
          len(sutherland_hodgman(fl, wf, "LRBT", snap=snap)[3][1]), 5)
    # Dividing before clipping.
    check("clip-polygons divide first", tuple(c / -1 for c in (h, -h, h)), (-h, h, -h))
    seg = [(h, F(0), F(0), F(1)), (h, F(0), F(0), F(-1))]
    alpha = wec6(seg[0], "R") / (wec6(seg[0], "R") - wec6(seg[1], "R"))
    check("clip-polygons segment α at R", alpha, F(1, 4))


# ---------------------------------------------------------------------------------------------
# Scanline fill (lessons/scanline)
# ---------------------------------------------------------------------------------------------

EXAM_POLYGON = [(2, 1), (8, 1), (11, 5), (6, 3), (3, 7)]


def edge_table(vs, truncate=False):
    et = []
    for i in range(len(vs)):
        a, b = vs[i], vs[(i + 1) % len(vs)]
        if a[1] == b[1]:
            continue
        lo, hi = (a, b) if a[1] < b[1] else (b, a)
        ddx, ddy = hi[0] - lo[0], hi[1] - lo[1]
        dx = int(ddx / ddy) if truncate else ddx // ddy
        et.append({"id": i + 1, "x": lo[0], "k": 0, "ymin": lo[1], "ymax": hi[1], "dx": dx,
                   "rx": ddx - dx * ddy, "dy": ddy})
    et.sort(key=lambda e: (e["ymin"], e["x"], F(e["dx"] * e["dy"] + e["rx"], e["dy"])))
    return et


def scanline(vs, remove_after=False, closed_right=False, truncate=False):
    """The loop of the lesson. The pixel of a crossing uses the shortcut ⌈s_x⌉ = x + (k > 0),
    as the AET table does; `closed_right` ends a pair at ⌊s_x⌋ (the course's loop)."""
    et, aet, rows = edge_table(vs, truncate), [], {}
    y = et[0]["ymin"]
    while et or aet:
        while et and et[0]["ymin"] == y:
            aet.append(dict(et.pop(0)))
        if not remove_after:
            aet = [e for e in aet if e["ymax"] != y]
        aet.sort(key=lambda e: (e["x"] + F(e["k"], e["dy"]), F(e["dx"] * e["dy"] + e["rx"], e["dy"])))
        spans = []
        for i in range(0, len(aet) - 1, 2):
            left, right = aet[i], aet[i + 1]
            lo = left["x"] + (left["k"] > 0)
            hi = right["x"] if closed_right else right["x"] + (right["k"] > 0) - 1
            spans.append((lo, hi))
        rows[y] = {"aet": [(e["id"], e["x"], e["k"]) for e in aet], "spans": spans}
        if remove_after:
            aet = [e for e in aet if e["ymax"] != y]
        y += 1
        for e in aet:
            if e["k"] + e["rx"] < e["dy"]:
                e["x"], e["k"] = e["x"] + e["dx"], e["k"] + e["rx"]
            else:
                e["x"], e["k"] = e["x"] + e["dx"] + 1, e["k"] + e["rx"] - e["dy"]
    return rows


def pixels(rows):
    return {(x, y) for y, r in rows.items() for a, b in r["spans"] for x in range(a, b + 1)}


def check_scanline():
    et = edge_table(EXAM_POLYGON)
    check("scanline ET", [(e["id"], e["x"], e["k"], e["ymin"], e["ymax"], e["dx"], e["rx"], e["dy"])
                          for e in et],
          [(5, 2, 0, 1, 7, 0, 1, 6), (2, 8, 0, 1, 5, 0, 3, 4), (4, 6, 0, 3, 7, -1, 1, 4),
           (3, 6, 0, 3, 5, 2, 1, 2)])
    d = scanline(EXAM_POLYGON)
    check("scanline AET y=4", d[4]["aet"], [(5, 2, 3), (4, 5, 1), (3, 8, 1), (2, 10, 1)])
    check("scanline AET y=6", d[6]["aet"], [(5, 2, 5), (4, 3, 3)])
    check("scanline spans", {y: r["spans"] for y, r in d.items()},
          {1: [(2, 7)], 2: [(3, 8)], 3: [(3, 5), (6, 9)], 4: [(3, 5), (9, 10)], 5: [(3, 4)],
           6: [(3, 3)], 7: []})
    check("scanline pixel count", len(pixels(d)), 27)
    c = scanline(EXAM_POLYGON, remove_after=True, closed_right=True)
    check("scanline course loop spans", {y: r["spans"] for y, r in c.items()},
          {1: [(2, 8)], 2: [(3, 8)], 3: [(3, 6), (6, 9)], 4: [(3, 5), (9, 10)],
           5: [(3, 4), (11, 11)], 6: [(3, 3)], 7: [(3, 3)]})
    check("scanline course loop pixel count", len(pixels(c)), 30)
    check("scanline course loop extra pixels", sorted(pixels(c) - pixels(d)),
          [(3, 7), (8, 1), (11, 5)])
    # Truncating division: edge 4 gets dx = 0, rx = −3; s_x as written stays right, k leaves
    # [0, Δy), and the shortcut for ⌈s_x⌉ ends rows 5 and 6 at x = 5.
    e4 = [e for e in edge_table(EXAM_POLYGON, truncate=True) if e["id"] == 4][0]
    check("scanline truncation dx, rx", (e4["dx"], e4["rx"]), (0, -3))
    t = scanline(EXAM_POLYGON, truncate=True)
    check("scanline truncation edge 4 at y=4..6",
          [[a for a in t[y]["aet"] if a[0] == 4][0][1:] for y in (4, 5, 6)],
          [(6, -3), (6, -6), (6, -9)])
    check("scanline truncation s_x of edge 4 (as written)",
          [6 + F(k, 4) for k in (-3, -6, -9)], [F(21, 4), F(9, 2), F(15, 4)])
    check("scanline floor division edge 4 at y=5", [a for a in d[5]["aet"] if a[0] == 4][0][1:],
          (4, 2))
    check("scanline truncation rows 5, 6", (t[5]["spans"], t[6]["spans"]), ([(3, 5)], [(3, 5)]))
    # The pitfall quad, row 6.
    quad = [(6, 1), (16, 6), (11, 11), (1, 6)]
    check("scanline quad row 6", scanline(quad)[6]["spans"], [(1, 15)])
    check("scanline quad row 6 removed after drawing",
          scanline(quad, remove_after=True)[6]["spans"], [(1, 0), (16, 15)])
    check("scanline quad row 6 removed after, closed spans",
          scanline(quad, remove_after=True, closed_right=True)[6]["spans"], [(1, 1), (16, 16)])
    hz = [(2, 1), (12, 1), (12, 4), (7, 4), (5, 8), (2, 8)]
    check("scanline horizontal edges row 4", scanline(hz)[4]["spans"], [(2, 6)])


# ---------------------------------------------------------------------------------------------
# Phong (lessons/phong)
# ---------------------------------------------------------------------------------------------

def vec_sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def norm(a):
    n = math.sqrt(dot(a, a))
    return tuple(x / n for x in a)


def phong(p, n, light, viewer, ka=0.1, kd=0.5, ks=0.4, shin=2, drop_unlit=True, spot=None,
          spot_on_ambient=False, directional=False):
    nh = norm(n)
    lh = norm(light if directional else vec_sub(light, p))
    vh = norm(vec_sub(viewer, p))
    nv = dot(nh, vh)
    rv = tuple(2 * nv * a - b for a, b in zip(nh, vh))
    cos_t, cos_a = dot(nh, lh), dot(lh, rv)
    f = 1.0
    if spot:
        d0, e, cutoff = spot
        d0h, dh = norm(d0), tuple(-c for c in lh)
        cosang = dot(d0h, dh)
        f = cosang ** e if math.degrees(math.acos(cosang)) < cutoff else 0.0
    spec = max(cos_a, 0) ** shin
    if drop_unlit and cos_t <= 0:
        spec = 0.0
    amb = ka * (f if spot_on_ambient else 1.0)
    return amb + f * max(cos_t, 0) * kd + f * spec * ks


def check_phong():
    p, n, light, viewer = (0, 0, 0), (0, 0, 3), (3, 0, 4), (0, 4, 3)
    check("phong grey", phong(p, n, light, viewer), 0.59216)
    check("phong grey r̂_v", tuple(2 * 0.6 * a - b for a, b in zip((0, 0, 1), (0, 0.8, 0.6))),
          (0, -0.8, 0.6))
    # RGB task: exact thirds and ninths.
    nh, lh, vh = (F(1, 3), F(2, 3), F(2, 3)), (F(2, 3), F(1, 3), F(2, 3)), (F(0), F(0), F(1))
    rv = tuple(2 * dot(nh, vh) * a - b for a, b in zip(nh, vh))
    check("phong rgb n̂·l̂", dot(nh, lh), F(8, 9))
    check("phong rgb r̂_v", rv, (F(4, 9), F(8, 9), F(-1, 9)))
    check("phong rgb cos α", dot(lh, rv), F(14, 27))
    kdl = (q("0.9") * 1, q("0.45") * 1, q("0.27") * q("0.5"))
    check("phong rgb k_d*L_d", kdl, (q("0.9"), q("0.45"), q("0.135")))
    check("phong rgb I_d", tuple(F(8, 9) * c for c in kdl), (q("0.8"), q("0.4"), q("0.12")))
    i_s = float(F(14, 27) ** 3 / 2)
    check("phong rgb I_s", i_s, 0.0697)
    check("phong rgb I", tuple(0.1 + float(F(8, 9) * c) + i_s for c in kdl), (0.9697, 0.5697, 0.2897))
    # Spot light inside and outside the cone; the course scales the ambient term too.
    sp = dict(p=(3, 0, 0), n=(0, 0, 1), light=(0, 0, 4), viewer=(3, 0, 5))
    check("phong spot inside", phong(**sp, spot=((0, 0, -2), 2, 45)), 0.51984)
    check("phong spot inside, course", phong(**sp, spot=((0, 0, -2), 2, 45), spot_on_ambient=True),
          0.48384)
    check("phong spot outside", phong(**sp, spot=((0, 0, -2), 2, 30)), 0.1)
    check("phong spot outside, course", phong(**sp, spot=((0, 0, -2), 2, 30), spot_on_ambient=True),
          0.0)
    check("phong spot angle", math.degrees(math.acos(0.8)), 36.8699)
    check("phong spot with l̂ instead of d̂", math.degrees(math.acos(-0.8)), 143.1301)
    # Light behind the surface: the default drops I_s, the course's formula keeps it.
    lb = dict(p=(0, 0, 0), n=(0, 0, 1), light=(-24, 0, -7), viewer=(4, 0, 3))
    check("phong light behind, default", phong(**lb), 0.1)
    check("phong light behind, course", phong(**lb, drop_unlit=False), 0.244)
    check("phong light behind n̂·l̂", dot((0, 0, 1), norm((-24, 0, -7))), -0.28)
    # Pitfalls.
    check("phong viewer behind", phong(p, n, light, (0, 4, -3)), 0.5)
    check("phong two lights", phong(p, n, light, viewer) + phong(p, n, (0, 0, 1), viewer,
                                                                  directional=True), 1.33616)
    check("phong Blinn n̂·ĥ", 1.4 / math.sqrt(2.96), 0.8137)
    check("phong Blinn (n̂·ĥ)²", 1.4 ** 2 / 2.96, 0.6622)
    check("phong sharp (cos 18°)^50", math.cos(math.radians(18)) ** 50, 0.0813)


# ---------------------------------------------------------------------------------------------
# Colour (lessons/colour)
# ---------------------------------------------------------------------------------------------

def inv3(m):
    a, b, c = m
    det = (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
           + a[2] * (b[0] * c[1] - b[1] * c[0]))
    cof = [[b[1] * c[2] - b[2] * c[1], a[2] * c[1] - a[1] * c[2], a[1] * b[2] - a[2] * b[1]],
           [b[2] * c[0] - b[0] * c[2], a[0] * c[2] - a[2] * c[0], a[2] * b[0] - a[0] * b[2]],
           [b[0] * c[1] - b[1] * c[0], a[1] * c[0] - a[0] * c[1], a[0] * b[1] - a[1] * b[0]]]
    return [[x / det for x in row] for row in cof]


def mul3(m, v):
    return tuple(sum(a * b for a, b in zip(row, v)) for row in m)


def hsv_to_rgb(h, s, v):
    hh = F(h) / 60
    i = math.floor(hh)
    f = hh - i
    p, qq, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    return [(v, t, p), (qq, v, p), (p, v, t), (p, qq, v), (t, p, v), (v, p, qq)][i], (hh, i, f, p, qq, t)


def hsi_to_rgb(h, s, i):
    if h < 120:
        sector, off, order = "RG", 0, (2, 0, 1)
    elif h < 240:
        sector, off, order = "GB", 120, (0, 1, 2)
    else:
        sector, off, order = "BR", 240, (1, 2, 0)
    hp = h - off
    rgb = [0.0] * 3
    rgb[order[0]] = i * (1 - s)
    rgb[order[1]] = i * (1 + s * math.cos(math.radians(hp)) / math.cos(math.radians(60 - hp)))
    rgb[order[2]] = 3 * i - (rgb[order[0]] + rgb[order[1]])
    return tuple(rgb), sector, hp


def check_colour():
    m = [[q("0.49"), q("0.31"), q("0.20")], [q("0.17697"), q("0.81240"), q("0.01063")],
         [F(0), q("0.01"), q("0.99")]]
    check("colour xyz_from_rgb row sums", [sum(r) for r in m], [1, 1, 1])
    inv = inv3(m)
    check("colour rgb_from_xyz", [round(float(x), 4) for r in inv for x in r],
          [2.3646, -0.8965, -0.4681, -0.5152, 1.4264, 0.0888, 0.0052, -0.0144, 1.0092])
    check("colour red chromaticity", (float(q("0.49") / q("0.66697")), float(q("0.17697") / q("0.66697"))),
          (0.7347, 0.2653))
    bad = [[2.3646, -0.875, -0.4681], [-0.5028, 1.3922, 0.0867], [0.0052, -0.0144, 1.0092]]
    check("colour misprinted row sums", [sum(r) for r in bad], [1.0215, 0.9761, 1.0])
    x, y, yy = 0.0082, 0.5384, 0.323
    xx, zz = x * yy / y, (1 - x - y) * yy / y
    check("colour 500 nm X, Z", (xx, zz), (0.004919, 0.27201))
    check("colour 500 nm RGB", mul3([[float(c) for c in r] for r in inv], (xx, yy, zz)),
          (-0.4053, 0.4823, 0.2699))
    check("colour sRGB decode 0.5", ((0.5 + 0.055) / 1.055) ** 2.4, 0.2140)
    # CMYK.
    cmy = tuple(1 - c for c in (q("0.8"), q("0.4"), q("0.2")))
    k = min(cmy)
    check("colour CMYK subtract", tuple(c - k for c in cmy) + (k,), (0, q("0.4"), q("0.6"), q("0.2")))
    check("colour CMYK normalised", tuple((c - k) / (1 - k) for c in cmy) + (k,),
          (0, q("0.5"), q("0.75"), q("0.2")))
    # HLS forward and back.
    r, g, b = q("0.8"), q("0.2"), q("0.4")
    mx, mn = max(r, g, b), min(r, g, b)
    lum = (mx + mn) / 2
    check("colour HLS (0.8, 0.2, 0.4)", (60 * (g - b) / (mx - mn) + 360, lum, (mx - mn) / (mx + mn)),
          (340, q("0.5"), q("0.6")))

    def hls_to_rgb(h, l, s):
        m2 = l * (1 + s) if l <= q("0.5") else l + s - l * s
        m1 = 2 * l - m2

        def chan(hh):
            hh %= 360
            if hh < 60:
                return m1 + (m2 - m1) * hh / 60
            if hh < 180:
                return m2
            if hh < 240:
                return m1 + (m2 - m1) * (240 - hh) / 60
            return m1
        return chan(h + 120), chan(h), chan(h - 120)

    check("colour HLS (210, 0.25, 0.8)", hls_to_rgb(210, q("0.25"), q("0.8")),
          (q("0.05"), q("0.25"), q("0.45")))
    check("colour HLS (0, 0.75, 1)", hls_to_rgb(0, q("0.75"), 1), (1, q("0.5"), q("0.5")))
    # HSV forward (0.2, 0.6, 0.4).
    r, g, b = q("0.2"), q("0.6"), q("0.4")
    check("colour HSV (0.2, 0.6, 0.4)", (60 * (2 + (b - r) / (g - r)), (g - r) / g, g),
          (150, F(2, 3), q("0.6")))
    # HSV → RGB: (200°, 0.5, 0.8).
    rgb, (hh, i, f, p, qq, t) = hsv_to_rgb(200, q("0.5"), q("0.8"))
    check("colour HSV→RGB h, i, f", (hh, i, f), (F(10, 3), 3, F(1, 3)))
    check("colour HSV→RGB p, q, t", (p, qq, t), (q("0.4"), F(2, 3), F(8, 15)))
    check("colour HSV→RGB result", rgb, (q("0.4"), F(2, 3), q("0.8")))
    # And back: RGB (0.4, 2/3, 0.8) → HSV (200°, 0.5, 0.8).
    r, g, b = rgb
    check("colour HSV round trip", (60 * (4 + (r - g) / (b - r)), (b - r) / b, b), (200, q("0.5"), q("0.8")))
    # HSI forward (0.8, 0.4, 0.2) and (0.2, 0.6, 0.4).
    def rgb_to_hsi(r, g, b):
        i = (r + g + b) / 3
        s = 1 - min(r, g, b) / i
        num = 0.5 * ((r - g) + (r - b))
        den = math.sqrt((r - g) ** 2 + (r - b) * (g - b))
        th = math.degrees(math.acos(num / den))
        return (th if b <= g else 360 - th), s, i, num, den

    h, s, i, num, den = rgb_to_hsi(0.8, 0.4, 0.2)
    check("colour HSI (0.8, 0.4, 0.2)", (h, s, i, num, den), (19.1066, 0.5714, 0.4667, 0.5, 0.5292))
    h, s, i, num, den = rgb_to_hsi(0.2, 0.6, 0.4)
    check("colour HSI (0.2, 0.6, 0.4)", (h, s, i, num, den ** 2), (150.0, 0.5, 0.4, -0.3, 0.12))
    # HSI → RGB: (150°, 0.5, 0.4) is the sector GB with H′ = 30°.
    rgb, sector, hp = hsi_to_rgb(150, 0.5, 0.4)
    check("colour HSI→RGB sector", (sector, hp), ("GB", 30))
    check("colour HSI→RGB cos 30°/cos 30°",
          math.cos(math.radians(30)) / math.cos(math.radians(30)), 1.0)
    check("colour HSI→RGB result", rgb, (0.2, 0.6, 0.4))
    rgb, sector, hp = hsi_to_rgb(10, 1.0, 0.9)
    check("colour HSI (10°, 1, 0.9)", rgb, (2.2789, 0.4211, 0.0))


# ---------------------------------------------------------------------------------------------
# 3D: pipeline, transformations, viewing, shading
# ---------------------------------------------------------------------------------------------

def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(len(b))) for j in range(len(b[0]))]
            for i in range(len(a))]


def apply(m, p):
    v = list(p) + [1]
    return tuple(sum(m[i][k] * v[k] for k in range(4)) for i in range(3))


def T(t):
    return [[1, 0, 0, t[0]], [0, 1, 0, t[1]], [0, 0, 1, t[2]], [0, 0, 0, 1]]


def S(s):
    return [[s[0], 0, 0, 0], [0, s[1], 0, 0], [0, 0, s[2], 0], [0, 0, 0, 1]]


RZ90 = [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
RZM90 = [[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]


def check_pipeline():
    # Perspective-correct interpolation, end points at depths 1 and 3.
    z1, z2 = F(1), F(3)
    beta = lambda a: a * z2 / ((1 - a) * z1 + a * z2)  # noqa: E731
    alpha = lambda b: b * z1 / ((1 - b) * z2 + b * z1)  # noqa: E731
    check("pipeline α of the image midpoint", alpha(F(1, 2)), F(1, 4))
    check("pipeline β of the segment midpoint", beta(F(1, 2)), F(3, 4))
    check("pipeline β and α are inverse", alpha(beta(F(1, 3))), F(1, 3))
    # The hand example: S1 = 0.2, S2 = 0.8.
    s1, s2 = q("0.2"), q("0.8")
    check("pipeline S at the image midpoint", (1 - F(1, 4)) * s1 + F(1, 4) * s2, q("0.35"))
    check("pipeline affine S at the image midpoint", (s1 + s2) / 2, q("0.5"))
    check("pipeline S/w and 1/w at β = 1/2", ((s1 / z1 + s2 / z2) / 2, (1 / z1 + 1 / z2) / 2),
          (F(7, 30), F(2, 3)))
    check("pipeline S = (S/w)/(1/w)", F(7, 30) / F(2, 3), q("0.35"))
    # P1 = (1, 0, −1), P2 = (1, 0, −3), n = 1: images x' = n x / (−z).
    P1, P2, n = (F(1), F(0), F(-1)), (F(1), F(0), F(-3)), 1
    img = lambda P: n * P[0] / (-P[2])  # noqa: E731
    check("pipeline images of P1, P2", (img(P1), img(P2)), (1, F(1, 3)))
    mid = tuple((a + b) / 2 for a, b in zip(P1, P2))
    check("pipeline image of P(1/2)", img(mid), F(1, 2))
    b = beta(F(1, 2))
    check("pipeline image by β", (1 - b) * img(P1) + b * img(P2), F(1, 2))
    check("pipeline extra division by α z2", img(mid) / (F(1, 2) * z2), F(1, 3))
    quarter = tuple((1 - F(1, 4)) * a + F(1, 4) * c for a, c in zip(P1, P2))
    check("pipeline image of P(1/4) is the image midpoint", img(quarter), F(2, 3))
    check("pipeline image midpoint", (img(P1) + img(P2)) / 2, F(2, 3))
    # The worked vertex (floats).
    nn, ff = 0.1, 10.0
    h = 2 * nn * math.tan(math.radians(22.5))
    xc = (2 / h) * 0.5
    zc = (nn + ff) / (nn * (nn - ff)) * (-3.6) + 2 * ff / (nn - ff)
    w = 3.6 / nn
    check("pipeline h", h, 0.08284)
    check("pipeline clip", (xc, zc, w), (12.0711, 34.7071, 36.0))
    check("pipeline NDC", (xc / w, zc / w), (0.3353, 0.9641))
    check("pipeline RC", ((xc / w + 1) / 2 * 100, (1 - xc / w) / 2 * 100, (zc / w + 1) / 2),
          (66.7654, 33.2346, 0.9820))
    # T_O z rows with n = 1, f = 3.
    check("pipeline correct z row", [(-1) * z - 2 for z in (-1, -3)], [-1, 1])
    check("pipeline printed z row", [1 * z + 4 for z in (-3, -1)], [1, 3])


def check_transformations():
    m = matmul(matmul(T((5, 0, 0)), RZ90), S((2, 1, 1)))
    check("transformations T·R·S·P", apply(m, (1, 0, 0)), (5, 2, 0))
    check("transformations S·R·T·P", apply(matmul(matmul(S((2, 1, 1)), RZ90), T((5, 0, 0))), (1, 0, 0)),
          (0, 6, 0))
    check("transformations M = TRS", m, [[0, -1, 0, 5], [2, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    minv = matmul(matmul(S((F(1, 2), 1, 1)), RZM90), T((-5, 0, 0)))
    check("transformations (TRS)^-1 = S^-1 R^-1 T^-1", minv,
          [[0, F(1, 2), 0, 0], [-1, 0, 0, 5], [0, 0, 1, 0], [0, 0, 0, 1]])
    check("transformations M^-1 M = I", matmul(minv, m), [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    check("transformations M^-1 (5, 2, 0)", apply(minv, (5, 2, 0)), (1, 0, 0))
    wrong = matmul(matmul(T((-5, 0, 0)), RZM90), S((F(1, 2), 1, 1)))
    check("transformations T^-1 R^-1 S^-1 (5, 2, 0)", apply(wrong, (5, 2, 0)), (-3, F(-5, 2), 0))
    check("transformations R_z(90°)·T(−C)", matmul(RZ90, T((-2, -1, 0))),
          [[0, -1, 0, 1], [1, 0, 0, -2], [0, 0, 1, 0], [0, 0, 0, 1]])
    rc = matmul(matmul(T((2, 1, 0)), RZ90), T((-2, -1, 0)))
    check("transformations T(C)·R·T(−C)", rc, [[0, -1, 0, 3], [1, 0, 0, -1], [0, 0, 1, 0], [0, 0, 0, 1]])
    check("transformations rotation about C", apply(rc, (3, 1, 0)), (2, 2, 0))
    check("transformations C stays", apply(rc, (2, 1, 0)), (2, 1, 0))
    check("transformations normal (M^-1)^T", (F(1, 2) * 1, -1, 0), (F(1, 2), -1, 0))


def check_viewing():
    V = (4, 0, 0)
    vx, vy, vz = (0, 0, -1), (0, 1, 0), (1, 0, 0)
    at = [vx, vy, vz]                     # rows of Aᵀ are the axes
    a = [list(c) for c in zip(*at)]        # A has the axes as columns
    t = [-dot(r, V) for r in at]
    check("viewing −AᵀV", t, [0, 0, -4])
    tv = [list(at[i]) + [t[i]] for i in range(3)] + [[0, 0, 0, 1]]
    check("viewing T_V origin", apply(tv, (0, 0, 0)), (0, 0, -4))
    check("viewing T_V eye", apply(tv, V), (0, 0, 0))
    check("viewing T_V (0, 0, 1)", apply(tv, (0, 0, 1)), (-1, 0, -4))
    wrong_a = [a[i] + [-dot(a[i], V)] for i in range(3)] + [[0, 0, 0, 1]]
    check("viewing A instead of Aᵀ: origin", apply(wrong_a, (0, 0, 0)), (0, 0, 4))
    check("viewing A instead of Aᵀ: (0, 0, 1)", apply(wrong_a, (0, 0, 1)), (1, 0, 4))
    wrong_v = [list(at[i]) + [-V[i]] for i in range(3)] + [[0, 0, 0, 1]]
    check("viewing −V instead of −AᵀV: origin", apply(wrong_v, (0, 0, 0)), (-4, 0, 0))
    check("viewing −V instead of −AᵀV: eye", apply(wrong_v, V), (-4, 0, 4))
    # v_z towards the target instead of back towards the viewer.
    vz2 = (-1, 0, 0)
    vx2 = cross((0, 1, 0), vz2)
    check("viewing v_z towards the target: v_x", vx2, (0, 0, 1))
    at2 = [vx2, cross(vz2, vx2), vz2]
    tv2 = [list(at2[i]) + [-dot(at2[i], V)] for i in range(3)] + [[0, 0, 0, 1]]
    check("viewing v_z towards the target: origin", apply(tv2, (0, 0, 0)), (0, 0, 4))
    check("viewing A (axes as columns)", a, [[0, 0, 1], [0, 1, 0], [-1, 0, 0]])
    check("viewing AᵀV", [dot(r, V) for r in at], [0, 0, 4])
    # T_O z row, n = 2, f = 10; T_P example n = 1, f = 3; depth compression n = 1, f = 100.
    check("viewing T_O z row", [F(-1, 4) * z - F(3, 2) for z in (-2, -10)], [-1, 1])
    check("viewing printed z row", [F(1, 4) * z + F(7, 2) for z in (-10, -2)], [1, 3])
    nn, ff = F(1), F(3)
    al, be = (nn + ff) / (nn * (nn - ff)), 2 * ff / (nn - ff)
    check("viewing T_P α, β", (al, be), (-2, -3))
    check("viewing (1, 1, −2) NDC", (F(1, 2), F(1, 2), (al * -2 + be) / 2), (F(1, 2), F(1, 2), F(1, 2)))
    nn, ff = F(1), F(100)
    al, be = (nn + ff) / (nn * (nn - ff)), 2 * ff / (nn - ff)
    check("viewing depth compression", [float(-nn * (al + be / z)) for z in (-1, -2, -10, -100)],
          [-1.0, 0.0101, 0.8182, 1.0])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def check_shading():
    A, B, C = (0, 0, 0), (2, 0, 0), (0, 2, 1)
    n = cross(vec_sub(B, A), vec_sub(C, A))
    check("shading face normal", n, (0, -2, 4))
    check("shading face normal length²", dot(n, n), 20)
    check("shading face normal normalised", norm(n), (0.0, -0.4472, 0.8944))
    s = (1, 1, 1)  # the three faces of a cube corner
    check("shading vertex normal", norm(s), (0.5774, 0.5774, 0.5774))
    u, v = 1, F(1, 2)                      # F(u, v) = (u, v, u² + v²)
    check("shading F(1, 1/2)", (u, v, u ** 2 + v ** 2), (1, F(1, 2), F(5, 4)))
    fu, fv = (1, 0, 2 * u), (0, 1, 2 * v)
    check("shading ∂F/∂u, ∂F/∂v", (fu, fv), ((1, 0, 2), (0, 1, 1)))
    check("shading ∂F/∂u × ∂F/∂v", cross(fu, fv), (-2, -1, 1))
    check("shading parametric normal normalised", norm(cross(fu, fv)), (-0.8165, -0.4082, 0.4082))
    check("shading lost highlight 0.8^32", 0.8 ** 32, 0.0008)
    check("shading unnormalised mean length", math.sqrt(0.5), 0.7071)


# ---------------------------------------------------------------------------------------------
# Vectors and planes (lessons/vectors)
# ---------------------------------------------------------------------------------------------

def r4(x):
    """A value as the lessons print it: four decimals."""
    return round(float(x), 4)


def length(a):
    return math.sqrt(dot(a, a))


def angle_deg(u, v):
    return math.degrees(math.acos(dot(u, v) / (length(u) * length(v))))


def project(v, n):
    """(v·n̂)n̂ = (v·n)/(n·n)·n, exact."""
    k = F(dot(v, n)) / dot(n, n)
    return tuple(k * c for c in n)


def reflect(v, n):
    """2(v·n̂)n̂ − v."""
    return tuple(2 * a - b for a, b in zip(project(v, n), v))


def det3(u, v, w):
    """det(u, v, w) = u·(v×w)."""
    return dot(u, cross(v, w))


def dependent_combination(u, v, w):
    """(a, b, −1) with a·u + b·v − w = 0 for w in the plane of u ∦ v (Cramer in the cross
    products, as the calculator does)."""
    c = cross(u, v)
    cc = dot(c, c)
    return (F(dot(cross(w, v), c)) / cc, F(dot(cross(u, w), c)) / cc, -1)


def plane_forms(p, n):
    """The normal form's right side n·p, |n|, n̂ and the Hesse d = n·p/|n| (exact here)."""
    np_ = dot(n, p)
    ln = F(math.isqrt(dot(n, n)))
    assert ln * ln == dot(n, n), "the lesson's normals have rational length"
    return np_, ln, tuple(F(c) / ln for c in n), F(np_) / ln


def directions_of(n):
    """r1 = e_k × n with e_k the axis of the smallest |component| (the first such), r2 = n × r1."""
    k = min(range(3), key=lambda i: abs(n[i]))
    e = tuple(1 if i == k else 0 for i in range(3))
    r1 = cross(e, n)
    return k, r1, cross(n, r1)


def inv2(m):
    (a, b), (c, d) = m
    det = F(a * d - b * c)
    return [[d / det, -b / det], [-c / det, a / det]]


def mat_vec(m, v):
    return tuple(sum(F(a) * b for a, b in zip(row, v)) for row in m)


def change_of_basis(b, b2):
    """B′ id B = B′⁻¹·B for bases given as lists of vectors in standard coordinates."""
    cols = [list(c) for c in zip(*b2)]          # B′ with its vectors as columns
    inv = inv2(cols) if len(b) == 2 else inv3([[F(x) for x in r] for r in cols])
    coords = [mat_vec(inv, bj) for bj in b]      # b_j written in B′: column j
    return [list(r) for r in zip(*coords)], coords


def check_vectors():
    # Dot product, norm, normalisation, angle (preset "Dot product").
    u, v = (1, 2, 3), (4, -5, 6)
    check("vectors u·v", dot(u, v), 12)
    check("vectors |u|², |v|²", (dot(u, u), dot(v, v)), (14, 77))
    check("vectors |u|, |v|", (r4(length(u)), r4(length(v))), (3.7417, 8.7750))
    check("vectors û", tuple(r4(x) for x in norm(u)), (0.2673, 0.5345, 0.8018))
    cos = dot(u, v) / (length(u) * length(v))
    check("vectors cos θ", (r4(cos), 14 * 77), (0.3655, 1078))
    check("vectors cos θ at six places", round(cos, 6), 0.365487)
    check("vectors θ", r4(angle_deg(u, v)), 68.5624)
    check("vectors θ from arccos(0.365487)", r4(math.degrees(math.acos(0.365487))), 68.5624)
    check("vectors θ from the rounded cosine", r4(math.degrees(math.acos(0.3655))), 68.5616)
    # Preset "A 45° angle": cos²θ = 1/2 exactly.
    a, b = (1, 0, 0), (1, 1, 0)
    check("vectors 45°: u·v, |u|², |v|²", (dot(a, b), dot(a, a), dot(b, b)), (1, 1, 2))
    check("vectors 45°: cos²θ", F(dot(a, b) ** 2, dot(a, a) * dot(b, b)), F(1, 2))
    check("vectors 45°: θ", r4(angle_deg(a, b)), 45.0)
    # Cross product and area with the same vectors.
    c = cross(u, v)
    check("vectors u×v", c, (27, 6, -13))
    check("vectors (u×v)·u, (u×v)·v", (dot(c, u), dot(c, v)), (0, 0))
    check("vectors (u×v)·u terms", (27 * 1, 6 * 2, -13 * 3), (27, 12, -39))
    check("vectors (u×v)·v terms", (27 * 4, 6 * -5, -13 * 6), (108, -30, -78))
    check("vectors |u×v|²", (dot(c, c), 27 ** 2, 6 ** 2, 13 ** 2), (934, 729, 36, 169))
    check("vectors area, triangle", (r4(length(c)), r4(length(c) / 2)), (30.5614, 15.2807))
    check("vectors |u|²|v|² − (u·v)²", dot(u, u) * dot(v, v) - dot(u, v) ** 2, 934)
    # Projection and reflection (preset "Reflection at n") and the fractions example.
    v, n = (1, 1, 0), (0, 2, 0)
    check("vectors v·n, |n|, v·n̂", (dot(v, n), length(n), dot(v, n) / length(n)), (2, 2.0, 1.0))
    check("vectors projection", project(v, n), (0, 1, 0))
    r = reflect(v, n)
    check("vectors reflection", r, (-1, 1, 0))
    check("vectors r·r = v·v", (dot(r, r), dot(v, v)), (2, 2))
    check("vectors projection (3,4,0) on (1,1,0)",
          (dot((3, 4, 0), (1, 1, 0)), project((3, 4, 0), (1, 1, 0))), (7, (F(7, 2), F(7, 2), 0)))
    check("vectors reflection (3,4,0) at (1,1,0)", reflect((3, 4, 0), (1, 1, 0)), (4, 3, 0))
    check("vectors mirror at the plane is −r",
          tuple(a - 2 * b for a, b in zip(v, project(v, n))), tuple(-x for x in r))
    # Independence (preset "Three dependent vectors").
    u, v, w = (1, 0, 1), (0, 1, 1), (1, 1, 2)
    check("vectors v×w", cross(v, w), (1, 1, -1))
    check("vectors det(u, v, w)", det3(u, v, w), 0)
    comb = dependent_combination(u, v, w)
    check("vectors combination", comb, (1, 1, -1))
    check("vectors combination is 0",
          tuple(comb[0] * a + comb[1] * b + comb[2] * c for a, b, c in zip(u, v, w)), (0, 0, 0))
    check("vectors w = (1,1,3): v×w, det", (cross(v, (1, 1, 3)), det3(u, v, (1, 1, 3))),
          ((2, 1, -1), 1))
    # Planes: preset "From the parametric form".
    p, r1, r2 = (1, 2, 3), (1, 0, 2), (0, 1, 2)
    n = cross(r1, r2)
    check("vectors plane n = r1×r2", n, (-2, -2, 1))
    np_, ln, nh, d = plane_forms(p, n)
    check("vectors plane n·p, |n|, n̂, d", (np_, ln, nh, d),
          (-3, 3, (F(-2, 3), F(-2, 3), F(1, 3)), -1))
    check("vectors plane origin's signed distance", dot((0, 0, 0), nh) - d, 1)
    check("vectors plane p + r1 in the plane",
          (tuple(a + b for a, b in zip(p, r1)), dot(n, tuple(a + b for a, b in zip(p, r1)))),
          ((2, 2, 5), -3))
    # Preset "From a point and a normal": the way back.
    p, n = (1, 1, 1), (1, 2, 2)
    np_, ln, nh, d = plane_forms(p, n)
    check("vectors point-normal n·p, |n|, n̂, d", (np_, ln, nh, d),
          (5, 3, (F(1, 3), F(2, 3), F(2, 3)), F(5, 3)))
    k, r1, r2 = directions_of(n)
    check("vectors point-normal directions", (k, r1, r2), (0, (0, -2, 2), (8, -2, -2)))
    check("vectors point-normal directions ⊥ n", (dot(r1, n), dot(r2, n)), (0, 0))
    # Preset "From n·x = d".
    n, rhs = (0, 0, 2), 6
    foot = tuple(F(rhs, dot(n, n)) * c for c in n)
    check("vectors n·x = d: foot", (F(rhs, dot(n, n)), foot), (F(6, 4), (0, 0, 3)))
    check("vectors n·x = d: n̂, d", plane_forms(foot, n)[2:], ((0, 0, 1), 3))
    # The Hesse pitfall: the distance of −2x − 2y + z = −3 is 3/|n| = 1.
    check("vectors Hesse pitfall", F(3, math.isqrt(9)), 1)
    # Change of basis: preset "Two bases of the plane".
    b, b2 = [(1, 1), (1, -1)], [(1, 0), (1, 1)]
    check("vectors det B, det B′", (1 * -1 - 1 * 1, 1 * 1 - 1 * 0), (-2, 1))
    m, coords = change_of_basis(b, b2)
    check("vectors b1, b2 in B′", coords, [(0, 1), (2, -1)])
    check("vectors B′ id B", m, [[0, 2], [1, -1]])
    mi = inv2(m)
    check("vectors B id B′", mi, [[F(1, 2), 1], [F(1, 2), 0]])
    check("vectors B id B′ via adjugate", [[x / -2 for x in row] for row in [[-1, -2], [-1, 0]]], mi)
    check("vectors product is I", [[sum(m[i][k] * mi[k][j] for k in range(2)) for j in range(2)]
                                   for i in range(2)], [[1, 0], [0, 1]])
    check("vectors b′1, b′2 in B", [tuple(r[j] for r in mi) for j in range(2)],
          [(F(1, 2), F(1, 2)), (1, 0)])
    check("vectors (3, 1) in B", tuple(3 * x + y for x, y in zip(*b)), (4, 2))
    check("vectors (3, 1) to B′", mat_vec(m, (3, 1)), (2, 2))
    check("vectors (2, 2) in B′", tuple(2 * x + 2 * y for x, y in zip(*b2)), (4, 2))
    mt = [list(r) for r in zip(*m)]
    check("vectors transpose", mt, [[0, 1], [2, -1]])
    check("vectors transpose pitfall", (mat_vec(mt, (2, 2)), mat_vec(mi, (2, 2))), ((2, 2), (3, 1)))
    # Preset "Standard basis to a skew basis".
    m3, coords = change_of_basis([(1, 0, 0), (0, 1, 0), (0, 0, 1)],
                                 [(1, 1, 0), (0, 1, 1), (1, 0, 1)])
    h = F(1, 2)
    check("vectors skew basis", m3, [[h, h, -h], [-h, h, h], [h, -h, h]])
    check("vectors e1 in the skew basis", coords[0], (h, -h, h))
    # The cross product pitfall.
    e1, e2, e3 = (1, 0, 0), (0, 1, 0), (0, 0, 1)
    left = lambda u, v, w: cross(cross(u, v), w)  # noqa: E731
    right = lambda u, v, w: cross(u, cross(v, w))  # noqa: E731
    check("vectors pitfall e1, e3, e2", (cross(e1, e3), cross(e3, e2), left(e1, e3, e2),
                                         right(e1, e3, e2)),
          ((0, -1, 0), (-1, 0, 0), (0, 0, 0), (0, 0, 0)))
    check("vectors pitfall w = (1, 1, 0)", (left(e1, e3, (1, 1, 0)), right(e1, e3, (1, 1, 0))),
          (e3, e3))
    check("vectors pitfall u = v = e1, w = e2",
          (left(e1, e1, e2), right(e1, e1, e2), cross(cross(e2, e1), e1)),
          ((0, 0, 0), (0, -1, 0), (0, -1, 0)))
    # The claim itself, on all vectors with components in {−1, 0, 1}: the difference is
    # (w×u)×v, and the two sides are equal iff u ∥ w, or v ⊥ u and v ⊥ w.
    vs = [(x, y, z) for x in (-1, 0, 1) for y in (-1, 0, 1) for z in (-1, 0, 1)]
    wrong_diff = wrong_iff = 0
    for u in vs:
        for v in vs:
            for w in vs:
                diff = vec_sub(right(u, v, w), left(u, v, w))
                wrong_diff += diff != cross(cross(w, u), v)
                claim = cross(u, w) == (0, 0, 0) or (dot(v, u) == 0 and dot(v, w) == 0)
                wrong_iff += (diff == (0, 0, 0)) != claim
    check("vectors pitfall: difference = (w×u)×v, all small vectors", wrong_diff, 0)
    check("vectors pitfall: equal iff u ∥ w or v ⊥ u, w, all small vectors", wrong_iff, 0)


# ---------------------------------------------------------------------------------------------
# Refraction and lenses (lessons/optics)
# ---------------------------------------------------------------------------------------------

def sin_deg(deg):
    return {0: 0.0, 30: 0.5, 90: 1.0}.get(deg, math.sin(math.radians(deg)))


def snell(n1, n2, theta1):
    """Snell's law with θ from the normal: (sin θ1, sin θ2, θ2 or None on total internal
    reflection, θ_c or None when n1 ≤ n2)."""
    s1 = sin_deg(theta1)
    s2 = n1 / n2 * s1
    theta2 = None if s2 > 1 else math.degrees(math.asin(s2))
    crit = math.degrees(math.asin(n2 / n1)) if n1 > n2 else None
    return s1, s2, theta2, crit


def thin_lens(f, g):
    """1/f = 1/g + 1/b: (1/b, b or None in the focal plane, m = −b/g or None)."""
    inv_b = F(1) / f - F(1) / g
    if inv_b == 0:
        return inv_b, None, None
    b = 1 / inv_b
    return inv_b, b, -b / g


def line_through(p, q):
    """y = a x + c through p and q."""
    a = F(q[1] - p[1]) / (q[0] - p[0])
    return a, p[1] - a * p[0]


def meet(l1, l2):
    (a1, c1), (a2, c2) = l1, l2
    x = (c2 - c1) / (a1 - a2)
    return x, a1 * x + c1


def check_optics():
    c = 3.0e8
    check("optics v in water, flint glass", (r4(c / 1.333 / 1e8), r4(c / 1.62 / 1e8)),
          (2.2506, 1.8519))
    # Preset "Air into water".
    s1, s2, t2, tc = snell(1.0, 1.333, 45)
    check("optics water sin θ1, sin θ2", (r4(s1), r4(s2)), (0.7071, 0.5305))
    check("optics water six places", (round(s1, 6), round(s2, 6)), (0.707107, 0.530463))
    check("optics water θ2, θ_c", (r4(t2), tc), (32.0367, None))
    check("optics water θ2 from the rounded sine", r4(math.degrees(math.asin(0.5305))), 32.0392)
    check("optics water θ2 from six places", r4(math.degrees(math.asin(0.530463))), 32.0367)
    check("optics reversed: water into air at θ2", r4(snell(1.333, 1.0, t2)[2]), 45.0)
    # Preset "Flint glass into air: total internal reflection".
    s1, s2, t2, tc = snell(1.62, 1.0, 60)
    check("optics flint sin θ1, sin θ2", (r4(s1), r4(s2), round(s1, 6)), (0.8660, 1.4030, 0.866025))
    check("optics flint TIR, θ_c", (t2, r4(tc)), (None, 38.1181))
    s1, s2, t2, tc = snell(1.62, 1.0, 30)
    check("optics flint at 30°", (s2, r4(t2)), (0.81, 54.0959))
    check("optics water into air θ_c", r4(snell(1.333, 1.0, 0)[3]), 48.6066)
    check("optics flint range θ_c", (r4(snell(1.57, 1.0, 0)[3]), r4(snell(1.75, 1.0, 0)[3])),
          (39.5642, 34.8499))
    check("optics the angle from the surface", (90 - 30, snell(1.62, 1.0, 60)[2]), (60, None))
    check("optics sin 45 in radians", r4(math.sin(45)), 0.8509)
    # Preset "A real, inverted image": f = 2, g = 3, G = 1.
    inv_b, b, m = thin_lens(2, 3)
    check("optics lens 1/b, b, m, B", (inv_b, b, m, m * 1), (F(1, 6), 6, -2, -2))
    check("optics lens b = f·g/(g − f)", F(2 * 3, 3 - 2), 6)
    tip = (-3, 1)
    parallel = line_through((0, 1), (2, 0))          # through F′ after the lens
    central = line_through(tip, (0, 0))
    focal_in = line_through(tip, (-2, 0))             # through F, to the lens
    check("optics parallel ray, central ray", (parallel, central), ((F(-1, 2), 1), (F(-1, 3), 0)))
    check("optics parallel ray at x = 6", parallel[0] * 6 + parallel[1], -2)
    check("optics rays meet", meet(parallel, central), (6, -2))
    check("optics focal ray at the lens", focal_in[1], -2)
    # The table of cases for f = 2.
    cases = []
    for g in (6, 4, 3, 2, 1):
        _, bb, mm = thin_lens(2, g)
        cases.append(None if bb is None else (bb > 0, mm < 0, abs(mm) > 1, abs(mm) == 1))
    check("optics the cases for f = 2, g = 6, 4, 3, 2, 1", cases,
          [(True, True, False, False), (True, True, False, True), (True, True, True, False),
           None, (False, False, True, False)])
    check("optics g > 2f: f < b < 2f", 2 < thin_lens(2, 6)[1] < 4, True)
    # Preset "Inside the focal length": f = 4, g = 2.
    inv_b, b, m = thin_lens(4, 2)
    check("optics virtual 1/b, b, m", (inv_b, b, m), (F(-1, 4), -4, 2))
    parallel = line_through((0, 1), (4, 0))
    central = line_through((-2, 1), (0, 0))
    check("optics virtual image point", meet(parallel, central), (-4, 2))
    # Presets "In the focal plane" and "A diverging lens".
    check("optics focal plane", thin_lens(2, 2), (0, None, None))
    check("optics diverging", thin_lens(-3, 6), (F(-1, 2), -2, F(1, 3)))
    # Pitfall: 1/f + 1/g.
    check("optics wrong lens equation", (F(1, 2) + F(1, 3), 1 / (F(1, 2) + F(1, 3))),
          (F(5, 6), F(6, 5)))
    # Blur: c = D·|s − b|/b.
    blur = lambda d, s, b: d * abs(s - b) / b  # noqa: E731
    check("optics blur s = 5, D = 1", blur(1, 5, F(6)), F(1, 6))
    b = thin_lens(50, 2000)[1]
    check("optics camera b", (b, r4(b)), (F(2000, 39), 51.2821))
    check("optics camera |s − b|", (abs(50 - b), r4(abs(50 - b))), (F(50, 39), 1.2821))
    check("optics camera blur", blur(25, 50, b), q("0.625"))


# ---------------------------------------------------------------------------------------------
# Ray tracing (lessons/raytracing)
# ---------------------------------------------------------------------------------------------

def sphere_roots(v, r, c, radius):
    """Both roots of a α² + b α + c = 0 for the ray V + α r and the sphere |x − C| = R."""
    vc = vec_sub(v, c)
    a, b, cc = dot(r, r), 2 * dot(r, vc), dot(vc, vc) - radius * radius
    disc = b * b - 4 * a * cc
    root = math.isqrt(disc) if disc >= 0 and math.isqrt(disc) ** 2 == disc else None
    return a, b, cc, disc, sorted([F(-b - root, 2 * a), F(-b + root, 2 * a)])


def point_in_polygon(poly, s):
    """The course's test, with the vertex rule; returns (dropped axis, moved, cases, count)."""
    n = [0, 0, 0]
    for i, p in enumerate(poly):
        q = poly[(i + 1) % len(poly)]
        c = cross(p, q)
        n = [n[k] + c[k] for k in range(3)]
    drop = max(range(3), key=lambda k: (abs(n[k]), -k))
    keep = [k for k in range(3) if k != drop]
    moved = [(F(p[keep[0]] - s[keep[0]]), F(p[keep[1]] - s[keep[1]])) for p in poly]
    cases, count = [], 0
    m = len(moved)
    for i in range(m):
        (xa, ya), (xb, yb) = moved[i], moved[(i + 1) % m]
        if xa > 0 and xb > 0 and ya * yb < 0:
            cases.append("sure")
            count += 1
        elif (xa < 0 and xb < 0) or (ya < 0 and yb < 0) or (ya > 0 and yb > 0):
            cases.append("none")
        elif ya == 0 or yb == 0:
            cases.append("vertex")
        else:
            alpha = -ya / (yb - ya)
            x = xa + alpha * (xb - xa)
            cases.append(("alpha", alpha, x))
            count += x > 0
    # Runs of vertices on the positive x axis: their neighbours decide.
    on = [y == 0 and x > 0 for (x, y) in moved]
    for i in range(m):
        if on[i] and not on[i - 1]:
            j = i
            while on[(j + 1) % m]:
                j += 1
            before, after = moved[i - 1][1], moved[(j + 1) % m][1]
            count += (before > 0) != (after > 0)
    return n, "xyz"[drop], moved, cases, count


def slab(lo, hi, v, r, pitfall=False):
    amin = amax = None
    rows = []
    for k in range(3):
        if r[k] == 0:
            rows.append(("skip" if lo[k] <= v[k] <= hi[k] else "miss", amin, amax))
            continue
        a1, a2 = F(lo[k] - v[k], r[k]), F(hi[k] - v[k], r[k])
        near, far = min(a1, a2), max(a1, a2)
        amin = near if amin is None else max(amin, near)
        amax = far if amax is None else (max(amax, far) if pitfall else min(amax, far))
        rows.append((near, far, amin, amax))
    return rows, amin, amax, amin <= amax and amax > 0


def ray_sum(nodes, background):
    """I = I_local + k_s I_r + k_t I_t from the leaves up; missing children bring the background."""
    def intensity(path):
        if path not in nodes:
            return background
        local, ks, kt = nodes[path]
        return local + ks * intensity(path + "r") + kt * intensity(path + "t")
    return intensity


def check_raytrace():
    a, b, c, disc, roots = sphere_roots((0, 0, 0), (0, 0, -1), (0, 0, -5), 3)
    check("raytracing sphere a, b, c, disc", (a, b, c, disc), (1, -10, 16, 36))
    check("raytracing sphere roots", roots, [2, 8])
    check("raytracing sphere hit point", tuple(0 + roots[0] * d for d in (0, 0, -1)), (0, 0, -2))
    check("raytracing sphere from inside", sphere_roots((0, 0, -5), (0, 0, -1), (0, 0, -5), 3)[4],
          [-3, 3])
    n, drop, moved, cases, count = point_in_polygon(
        [(0, 0, 0), (4, 0, 0), (4, 4, 0), (2, 2, 0), (0, 4, 0)], (1, 2, 0))
    check("raytracing pip normal, dropped", (n, drop), ([0, 0, 24], "z"))
    check("raytracing pip moved", moved, [(-1, -2), (3, -2), (3, 2), (1, 0), (-1, 2)])
    check("raytracing pip cases", cases, ["none", "sure", "vertex", "vertex", "none"])
    check("raytracing pip crossings", count, 1)
    n, drop, moved, cases, count = point_in_polygon(
        [(0, 0, 0), (4, 1, 0), (1, 4, 0)], (2, q("1.5"), 0))
    check("raytracing pip triangle moved", moved[1:],
          [(2, q("-0.5")), (-1, q("2.5"))])
    check("raytracing pip triangle α, x", cases[1], ("alpha", F(1, 6), q("1.5")))
    check("raytracing pip triangle crossings", count, 1)
    box = ((1, 1, 1), (3, 3, 3))
    rows, amin, amax, hit = slab(*box, (0, 0, 2), (1, 2, 0))
    check("raytracing slab rows", rows, [(1, 3, 1, 3), (F(1, 2), F(3, 2), 1, F(3, 2)),
                                          ("skip", 1, F(3, 2))])
    check("raytracing slab hit", (amin, amax, hit), (1, F(3, 2), True))
    rows, amin, amax, hit = slab(*box, (0, 0, 2), (1, 4, 0))
    check("raytracing slab miss y", rows[1][:2], (F(1, 4), F(3, 4)))
    check("raytracing slab miss", (amin, amax, hit), (1, F(3, 4), False))
    rows, amin, amax, hit = slab(*box, (0, 0, 2), (1, 4, 0), pitfall=True)
    check("raytracing slab pitfall", (amin, amax, hit), (1, 3, True))
    nodes = {"": (F(1, 2), F(1, 2), F(1, 4)), "r": (F(2, 5), F(1, 2), 0), "t": (F(3, 5), 0, 0)}
    total = ray_sum(nodes, F(1, 10))
    check("raytracing ray-tree sums", (total("t"), total("r"), total("")),
          (F(3, 5), F(9, 20), F(7, 8)))
    check("raytracing ray-tree decimal", float(total("")), 0.875)


# ---------------------------------------------------------------------------------------------
# Form of the texts
# ---------------------------------------------------------------------------------------------

CODE_MAX = 42          # characters per code line (43 wrap in the 380 px pane: tests/it/lessons.rs)
INLINE_CODE_MAX = 50   # characters of one inline code span
TABLE_MAX_PX = 380     # estimated width of a table
CHAR_PX, CELL_PX = 6.5, 12

GERMAN_FORBIDDEN = {
    # word: the glossary's word
    "Werkbank": "Workbench", "Fallstrick": "Falle", "Stolperfalle": "Falle",
    "Voreinstellung": "Beispiele", "Vorlage": "Beispiele", "Vorgabe": "Beispiele",
    "rthogonal": "orthographisch", "Spanne": "Span", "Gleichstand": "Grenzfall",
    "Augpunkt": "Beobachterpunkt", "Betrachter": "Beobachter", "Sichtvolumen": "Sichtbereich",
    "Glanzexponent": "Reflexionsexponent", "Schattierungsverfahren": "Schattierungsmodell",
    "trivial annehmen": "trivial akzeptieren (TA)", "trivial angenommen": "trivial akzeptiert",
    "doubles": "doppelte Genauigkeit", "Aufzeichnung": "Trace", "Verfolgung": "Trace",
}
# Accepted-input examples of the practice lesson: decimal commas on purpose.
DECIMAL_COMMA_ALLOWED = ["`0,4.25`", "`(0; 4,25)`", "`0,5`"]
SUBSCRIPT_ALLOWED = ["P₀", "P₁", "d₀"]



# ---------------------------------------------------------------------------------------------
# Image storage (lessons/storage) and blending (lessons/blending)
# ---------------------------------------------------------------------------------------------

def rle_encode(text):
    """Runs of 3 or more as count + symbol; digits and backslashes escaped with a backslash."""
    out, i = [], 0
    while i < len(text):
        j = i
        while j < len(text) and text[j] == text[i]:
            j += 1
        n, c = j - i, text[i]
        sym = "\\" + c if c.isdigit() or c == "\\" else c
        out.append(f"{n}{sym}" if n >= 3 else sym * n)
        i = j
    return "".join(out)


def huffman_codes(text):
    """The tie rule of the lesson: (weight, order), leaves by symbol, inner nodes as made."""
    import heapq
    freq = {c: text.count(c) for c in set(text)}
    heap = [(w, k, c) for k, (c, w) in enumerate(sorted(freq.items()))]
    heapq.heapify(heap)
    order, kids, merges = len(heap), {}, []
    while len(heap) > 1:
        a, b = heapq.heappop(heap), heapq.heappop(heap)
        name = a[2] + b[2]
        kids[name] = (a[2], b[2])
        merges.append((a[2], a[0], b[2], b[0], name, a[0] + b[0]))
        heapq.heappush(heap, (a[0] + b[0], order, name))
        order += 1
    codes = {}

    def walk(n, prefix):
        if n in kids:
            walk(kids[n][0], prefix + "0")
            walk(kids[n][1], prefix + "1")
        else:
            codes[n] = prefix or "0"

    walk(heap[0][2], "")
    return merges, codes, sum(freq[c] * len(codes[c]) for c in freq)


def rgb565(r, g, b):
    f = (r >> 3, g >> 2, b >> 3)
    back = ((f[0] << 3) | (f[0] >> 2), (f[1] << 2) | (f[1] >> 4), (f[2] << 3) | (f[2] >> 2))
    return f, (f[0] << 11) | (f[1] << 5) | f[2], back


def ijg(q, t):
    s = 5000 // q if q < 50 else 200 - 2 * q
    return min(255, max(1, (s * t + 50) // 100))


def check_storage():
    check("storage HAAAALLO", rle_encode("HAAAALLO"), "H4ALLO")
    check("storage digits", rle_encode("A5555B11C"), "A4\\5B\\1\\1C")
    check("storage row", (rle_encode("W" * 12 + "B" + "W" * 12 + "BBB"), 12 + 1 + 12 + 3),
          ("12WB12W3B", 28))
    merges, codes, bits = huffman_codes("ABRACADABRA")
    check("storage huffman merges", [m[4] for m in merges], ["CD", "BR", "CDBR", "ACDBR"])
    check("storage huffman codes", [codes[c] for c in "ACDBR"], ["0", "100", "101", "110", "111"])
    check("storage huffman bits, fixed, ascii", (bits, 3 * 11, 8 * 11), (23, 33, 88))
    v = [100, 102, 103, 103, 101, 98, 98, 99]
    check("storage differences", [v[0]] + [b - a for a, b in zip(v, v[1:])],
          [100, 2, 1, 0, -2, -3, 0, 1])
    f, word, back = rgb565(200, 100, 50)
    check("storage rgb565", (f, word, hex(word), back), ((25, 25, 6), 52006, "0xcb26", (206, 101, 49)))
    check("storage white by zeros", (31 << 3, 63 << 2), (248, 252))
    check("storage ijg", (ijg(10, 16), ijg(90, 16), ijg(50, 16), ijg(100, 99)), (80, 3, 16, 1))
    check("storage 1920x1080", round(1920 * 1080 * 3 / 1e6, 1), 6.2)


def check_blending():
    s, d = [q("1"), q("0.5"), q("0"), q("0.75")], [q("0"), q("0.25"), q("1"), q("1")]
    over = [min(1, s[3] * s[i] + (1 - s[3]) * d[i]) for i in range(4)]
    check("blending over", over, [q("0.75"), q("0.4375"), q("0.25"), q("0.8125")])
    a, b = [q("0.75"), q("0.5"), q("0.25"), q("1")], [q("0.5"), q("0.5"), q("0.5"), q("1")]
    check("blending additive sums", [a[i] + b[i] for i in range(4)],
          [q("1.25"), q("1"), q("0.75"), q("2")])
    check("blending additive", [min(1, a[i] + b[i]) for i in range(4)], [1, 1, q("0.75"), 1])
    red, blue = [1, 0, 0, q("0.5")], [0, 0, 1, 1]
    check("blending red over blue", [red[3] * red[i] + (1 - red[3]) * blue[i] for i in range(3)],
          [q("0.5"), 0, q("0.5")])
    n = 6
    check("blending counts", (3 * n, n + 2, 3 * n - (n + 2), (n + 2) * 32 + 3 * n * 4, 3 * n * 32),
          (18, 8, 10, 328, 576))


def test_labels():
    """Labels the UI tests look up exactly (a second node with the same text panics there)."""
    labels = set()
    for f in (ROOT / "tests" / "it").glob("*.rs"):
        text = f.read_text(encoding="utf-8")
        # Lookups by role (radio buttons, combo boxes, text fields) cannot meet lesson text.
        for m in re.finditer(r'(?:\bget_by_label|\bquery_by_label)\(\s*"([^"]+)"', text):
            labels.add(m.group(1))
        if f.name == "ui_phong.rs":  # its type_into looks fields up by label alone
            for m in re.finditer(r'type_into\(&mut h,\s*"([^"]+)"', text):
                labels.add(m.group(1))
    return labels


def table_width(rows):
    n = max(len(r) for r in rows)
    widths = [max((len(r[c]) if c < len(r) else 0) for r in rows) for c in range(n)]
    return n, sum(w * CHAR_PX + CELL_PX for w in widths)


def cells(line):
    parts = re.split(r"(?<!\\)\|", line.strip())[1:-1]
    return [p.strip().replace("`", "").replace("**", "").replace("\\|", "|") for p in parts]


def check_form():
    labels = test_labels()
    for f in sorted(LESSONS.glob("*/*.md")):
        rel = f.relative_to(ROOT)
        german = f.name == "de.md"
        lines = f.read_text(encoding="utf-8").split("\n")
        fenced, table = False, []
        for n, line in enumerate(lines + [""], 1):
            where = f"{rel}:{n}"
            if line.startswith("```"):
                fenced = not fenced
                continue
            # An indented line is code unless it is a list item ("- ", "* ", "1. ") or a table
            # row; "--flag" continuations and "|n| = ..." formulas are code.
            stripped = line.strip()
            list_or_table = re.match(r"(- |\* |\d+\. )", stripped) or (
                stripped.startswith("|") and stripped.endswith("|"))
            is_code = fenced or (line.startswith("    ") and not list_or_table
                                 and (n < 2 or lines[n - 2].strip() == "" or lines[n - 2].startswith("    ")))
            if is_code and len(line) > CODE_MAX:
                FAILURES.append(f"form: {where}: code line of {len(line)} characters (max {CODE_MAX})")
            if not fenced:
                for m in re.finditer(r"`([^`]+)`", line):
                    if len(m.group(1)) > INLINE_CODE_MAX:
                        FAILURES.append(f"form: {where}: inline code of {len(m.group(1))} characters")
            # Tables.
            if line.startswith("|"):
                if not re.match(r"^\|[-: |]+\|$", line):
                    table.append(cells(line))
            elif table:
                cols, px = table_width(table)
                if px > TABLE_MAX_PX:
                    FAILURES.append(f"form: {rel}:{n - 1}: table of {cols} columns, about {px:.0f} px")
                table = []
            # Labels the UI tests look up: not as a whole inline element of a lesson.
            for lab in labels:
                for pat in (f"*{lab}*", f"`{lab}`", f"| {lab} |", f"# {lab}", f"**{lab}**"):
                    if pat in line:
                        FAILURES.append(f"form: {where}: '{lab}' is a label the UI tests look up")
                if line.strip() == lab:
                    FAILURES.append(f"form: {where}: '{lab}' is a label the UI tests look up")
            # Unicode subscript digits.
            stripped = line
            for ok in SUBSCRIPT_ALLOWED:
                stripped = stripped.replace(ok, "")
            stripped = stripped.replace("d̂₀", "")
            if re.search(r"[₀-₉ᵢₖ]", stripped):
                FAILURES.append(f"form: {where}: Unicode subscript (write x_i, or P1 as the trace does)")
            if not german:
                continue
            prose = re.sub(r"`[^`]*`", "", line)  # test names and options may say anything
            for word, good in GERMAN_FORBIDDEN.items():
                if word in prose and not is_code:
                    FAILURES.append(f"form: {where}: '{word}' (glossary: {good})")
            # No decimal comma inside a tuple or a matrix (or anywhere in a table).
            probe = line
            for ok in DECIMAL_COMMA_ALLOWED:
                probe = probe.replace(ok, "")
            if is_code and "cg-workbench" in probe:
                continue
            for m in re.finditer(r"[(\[][^()\[\]]*\d,\d[^()\[\]]*[)\]]", probe):
                inner = m.group(0)[1:-1]
                listed = ", " in inner or ";" in inner
                # (2,1) reads as a decimal in German: integer tuples are written (2, 1).
                packed = re.fullmatch(r"\s*[−-]?\d+(,[−-]?\d+)+\s*", inner) and (
                    inner.count(",") >= 2 or not re.match(r"\s*[−-]?0,", inner))
                if listed or packed:
                    FAILURES.append(f"form: {where}: decimal comma in a tuple: {m.group(0)}")
            if line.startswith("|") and re.search(r"\d,\d", probe):
                FAILURES.append(f"form: {where}: decimal comma in a table")


def main():
    for fn in (check_bresenham, check_wtv, check_clip_lines, check_clip_polygons, check_scanline,
               check_phong, check_colour, check_pipeline, check_transformations, check_viewing,
               check_shading, check_vectors, check_optics, check_raytrace, check_storage,
               check_blending):
        fn()
    numbers_failed = len(FAILURES)
    check_form()
    for f in FAILURES:
        print(f)
    print(f"{numbers_failed} number check(s) and {len(FAILURES) - numbers_failed} form check(s) failed")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
