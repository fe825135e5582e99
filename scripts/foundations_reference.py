#!/usr/bin/env python3
"""Independent reference for the foundations core (cg-core, core/src/foundations/).

Draws random inputs and computes with numpy straight from the formulas of SYLLABUS 1.1, 2, 3
and 4; writes them with the expected values to core/tests/data/foundations_reference.json,
which core/tests/foundations_reference.rs reads.

    vectors:   u.v, u x v, |u|, u/|u|, acos(u.v/(|u||v|)), |u x v|, (v.n^)n^, 2(v.n^)n^ - v,
               det(u, v, w)
    planes:    n = r1 x r2, n^ = n/|n|, d = p.n^ (Hesse x.n^ = d); n.x = D gives d = D/|n|
    basis:     B' id B = inv(B') B (columns the basis vectors), its inverse inv(B) B'
    snell:     n1 sin t1 = n2 sin t2; total internal reflection where n1/n2 sin t1 > 1;
               critical angle asin(n2/n1) for n1 > n2
    lens:      1/f = 1/g + 1/b, m = -b/g
    transform: M = F1 F2 ... Fn (the written order), P' = M P; R(a, t) by scipy-free
               Rodrigues: cos t I + (1 - cos t) a^a^T + sin t [a^]x; the inverse by
               numpy.linalg.inv (null where det M = 0)
    normals:   n' = inv(A)^T n with A the upper 3x3 of M

Inputs are integers and one-decimal numbers written as text (exact in the core). Run from the
repository root:

    python3 scripts/foundations_reference.py
"""

import json
import math
import pathlib

import numpy as np

SEED = 20261216
OUT = pathlib.Path(__file__).resolve().parent.parent / "core/tests/data/foundations_reference.json"
rng = np.random.default_rng(SEED)


def num(lo=-5, hi=5, tenths=False):
    """A number as text and as float: an integer, or a one-decimal number."""
    if tenths and rng.random() < 0.5:
        k = int(rng.integers(lo * 10, hi * 10 + 1))
        return f"{k / 10:g}", k / 10
    k = int(rng.integers(lo, hi + 1))
    return str(k), float(k)


def vec(n=3, lo=-5, hi=5, tenths=False, nonzero=True):
    while True:
        parts = [num(lo, hi, tenths) for _ in range(n)]
        v = np.array([p[1] for p in parts])
        if not nonzero or np.linalg.norm(v) > 0.5:
            return [p[0] for p in parts], v


def fl(a):
    return [float(x) for x in np.asarray(a).ravel()]


def rows(m):
    return [[float(x) for x in r] for r in np.asarray(m)]


def vectors():
    cases = []
    for _ in range(60):
        dim = 3 if rng.random() < 0.75 else 2
        (us, u), (vs, v) = vec(dim, tenths=True), vec(dim, tenths=True)
        u3 = np.append(u, 0.0) if dim == 2 else u
        v3 = np.append(v, 0.0) if dim == 2 else v
        c = np.cross(u3, v3)
        cos = float(u @ v / (np.linalg.norm(u) * np.linalg.norm(v)))
        (ns, n) = vec(dim, tenths=True)
        nh = n / np.linalg.norm(n)
        proj = (v @ nh) * nh
        cases.append(
            {
                "u": us,
                "v": vs,
                "n": ns,
                "dot": float(u @ v),
                "cross": fl(c),
                "norm": float(np.linalg.norm(u)),
                "normalize": fl(u / np.linalg.norm(u)),
                "angle": math.degrees(math.acos(max(-1.0, min(1.0, cos)))),
                "area": float(np.linalg.norm(c)),
                "project": fl(proj),
                "reflect": fl(2 * proj - v),
            }
        )
    independence = []
    for k in range(40):
        (us, u), (vs, v) = vec(3, -3, 3), vec(3, -3, 3)
        if k % 2 == 0:
            a, b = int(rng.integers(-3, 4)), int(rng.integers(-3, 4))
            w = a * u + b * v
            ws = [str(int(x)) for x in w]
        else:
            ws, w = vec(3, -3, 3, nonzero=False)
        det = float(np.linalg.det(np.column_stack([u, v, w])))
        independence.append(
            {"u": us, "v": vs, "w": ws, "det": det, "independent": abs(det) > 1e-9}
        )
    return cases, independence


def planes():
    cases = []
    while len(cases) < 40:
        (ps, p), (r1s, r1), (r2s, r2) = vec(tenths=True), vec(3, -3, 3), vec(3, -3, 3)
        n = np.cross(r1, r2)
        if np.linalg.norm(n) < 1e-9:
            continue
        nh = n / np.linalg.norm(n)
        cases.append(
            {
                "form": "parametric",
                "point": ps,
                "r1": r1s,
                "r2": r2s,
                "normal": fl(n),
                "unit_normal": fl(nh),
                "d": float(p @ nh),
            }
        )
    for _ in range(20):
        (ps, p), (ns, n) = vec(tenths=True), vec()
        nh = n / np.linalg.norm(n)
        cases.append(
            {
                "form": "point_normal",
                "point": ps,
                "normal_in": ns,
                "normal": fl(n),
                "unit_normal": fl(nh),
                "d": float(p @ nh),
            }
        )
    for _ in range(20):
        (ns, n), (ds, d) = vec(), num(-9, 9, True)
        nh = n / np.linalg.norm(n)
        cases.append(
            {
                "form": "normal_distance",
                "normal_in": ns,
                "d_in": ds,
                "normal": fl(n),
                "unit_normal": fl(nh),
                "d": d / float(np.linalg.norm(n)),
            }
        )
    return cases


def bases():
    cases = []
    while len(cases) < 40:
        dim = 2 if len(cases) % 2 == 0 else 3
        fr = [vec(dim, -3, 3) for _ in range(dim)]
        to = [vec(dim, -3, 3) for _ in range(dim)]
        b = np.column_stack([v for _, v in fr])
        b2 = np.column_stack([v for _, v in to])
        if abs(np.linalg.det(b)) < 0.5 or abs(np.linalg.det(b2)) < 0.5:
            continue
        m = np.linalg.solve(b2, b)
        cases.append(
            {
                "from": [s for s, _ in fr],
                "to": [s for s, _ in to],
                "matrix": rows(m),
                "inverse": rows(np.linalg.solve(b, b2)),
            }
        )
    return cases


def snells():
    cases = []
    for _ in range(60):
        n1 = round(float(rng.uniform(1.0, 2.0)), 3)
        n2 = round(float(rng.uniform(1.0, 2.0)), 3)
        angle = round(float(rng.uniform(0.0, 89.0)), 1)
        s2 = n1 / n2 * math.sin(math.radians(angle))
        tir = s2 > 1.0
        cases.append(
            {
                "n1": n1,
                "n2": n2,
                "angle_in": angle,
                "angle": None if tir else math.degrees(math.asin(s2)),
                "total_internal_reflection": tir,
                "critical_angle": math.degrees(math.asin(n2 / n1)) if n1 > n2 else None,
            }
        )
    return cases


def lenses():
    cases = []
    while len(cases) < 40:
        fs, f = num(-10, 10, True)
        gs, g = num(1, 20, True)
        if f == 0 or g <= 0 or abs(g - f) < 1e-9:
            continue
        b = 1.0 / (1.0 / f - 1.0 / g)
        cases.append({"focal": fs, "object": gs, "image": b, "magnification": -b / g})
    return cases


def rot(axis, deg):
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    t = math.radians(deg)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return math.cos(t) * np.eye(3) + (1 - math.cos(t)) * np.outer(a, a) + math.sin(t) * k


def homog(a, t=(0, 0, 0)):
    m = np.eye(4)
    m[:3, :3] = a
    m[:3, 3] = t
    return m


def factor(allow_zero_scale=True):
    kind = rng.integers(0, 6)
    if kind == 0:
        parts = [num(-4, 4, True) for _ in range(3)]
        return f"T({','.join(p[0] for p in parts)})", homog(np.eye(3), [p[1] for p in parts])
    if kind == 1:
        while True:
            parts = [num(-3, 3, True) for _ in range(3)]
            if allow_zero_scale or all(abs(p[1]) > 0.05 for p in parts):
                break
        return f"S({','.join(p[0] for p in parts)})", homog(np.diag([p[1] for p in parts]))
    deg = int(rng.choice([90, -90, 180, 30, 45, 60, 120, 135, int(rng.integers(-359, 360))]))
    if kind in (2, 3, 4):
        axis = [[1, 0, 0], [0, 1, 0], [0, 0, 1]][kind - 2]
        name = ["Rx", "Ry", "Rz"][kind - 2]
        return f"{name}({deg})", homog(rot(axis, deg))
    axis_s, axis = vec(3, -3, 3)
    return f"R({','.join(axis_s)},{deg})", homog(rot(axis, deg))


def transforms():
    cases = []
    for _ in range(60):
        k = int(rng.integers(1, 5))
        fs = [factor() for _ in range(k)]
        m = np.eye(4)
        for _, f in fs:
            m = m @ f
        ps, p = vec(3, tenths=True, nonzero=False)
        w = "0" if rng.random() < 0.2 else "1"
        ph = np.append(p, float(w))
        cases.append(
            {
                "ops": " ".join(s for s, _ in fs),
                "point": ps + [w],
                "matrix": rows(m),
                "result": fl(m @ ph),
                "inverse": rows(np.linalg.inv(m)) if abs(np.linalg.det(m)) > 1e-9 else None,
            }
        )
    return cases


def normals():
    cases = []
    while len(cases) < 40:
        k = int(rng.integers(1, 4))
        fs = [factor(allow_zero_scale=False) for _ in range(k)]
        m = np.eye(4)
        for _, f in fs:
            m = m @ f
        a = m[:3, :3]
        if abs(np.linalg.det(a)) < 1e-3:
            continue
        ns, n = vec(3)
        n2 = np.linalg.inv(a).T @ n
        cases.append(
            {
                "ops": " ".join(s for s, _ in fs),
                "normal_in": ns,
                "normal": fl(n2),
                "unit_normal": fl(n2 / np.linalg.norm(n2)),
                "wrong": fl(a @ n),
            }
        )
    return cases


def main():
    v, ind = vectors()
    doc = {
        "generator": "scripts/foundations_reference.py",
        "seed": SEED,
        "vectors": v,
        "independence": ind,
        "planes": planes(),
        "bases": bases(),
        "snell": snells(),
        "lens": lenses(),
        "transforms": transforms(),
        "normals": normals(),
    }
    OUT.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
