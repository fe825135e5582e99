#!/usr/bin/env python3
"""Reference data for core/tests/texture_reference.rs (issue #15).

Written from OpenGL's sampling rules (the 4.6 core profile, section 8.14), not from the Rust
code:

- u = s·W (s first taken to s − floor(s) under REPEAT); NEAREST: i = wrap(floor(u));
  LINEAR: i0 = wrap(floor(u − 1/2)), i1 = wrap(floor(u − 1/2) + 1), alpha = frac(u − 1/2);
  wrap: REPEAT mod W, CLAMP_TO_EDGE clamp into [0, W − 1]. Rows j count from the bottom.
- The mip chain: each level floor(W/2) × floor(H/2) (at least 1), texels the mean of 2×2
  blocks (numpy reshape and mean).
- Cube maps: the OpenGL table (major axis, sc, tc, ma) with s = (sc/|ma| + 1)/2, written as
  the spec prints it, with fractions.Fraction for exact values.
- Perspective-correct interpolation: interpolate S/z and 1/z linearly on the screen
  (fractions), which must equal (1 − α) S1 + α S2 with α from the closed form.

Run: python3 scripts/texture_reference.py > core/tests/data/texture_reference.json
"""
import json
import math
import random
from fractions import Fraction as F

import numpy as np

rng = random.Random(15)


def wrap(i, n, mode):
    return i % n if mode == "repeat" else min(max(i, 0), n - 1)


def sample(img, s, t, filt, ws, wt):
    """img: array H×W×4 with row 0 the bottom row."""
    h, w = img.shape[0], img.shape[1]
    if ws == "repeat":
        s = s - math.floor(s)
    if wt == "repeat":
        t = t - math.floor(t)
    u, v = s * w, t * h
    if filt == "nearest":
        i = wrap(math.floor(u), w, ws)
        j = wrap(math.floor(v), h, wt)
        return img[j, i].astype(float).tolist(), [[i, j]], [1.0]
    i0, j0 = math.floor(u - 0.5), math.floor(v - 0.5)
    a, b = (u - 0.5) - i0, (v - 0.5) - j0
    ii = [wrap(i0, w, ws), wrap(i0 + 1, w, ws)]
    jj = [wrap(j0, h, wt), wrap(j0 + 1, h, wt)]
    taps = [(ii[0], jj[0]), (ii[1], jj[0]), (ii[0], jj[1]), (ii[1], jj[1])]
    weights = [(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b]
    c = np.zeros(4)
    for (i, j), wgt in zip(taps, weights):
        c += wgt * img[j, i].astype(float)
    return c.tolist(), [list(t) for t in taps], weights


def mip_chain(img):
    levels = [img.astype(float)]
    while levels[-1].shape[0] > 1 or levels[-1].shape[1] > 1:
        a = levels[-1]
        h, w = a.shape[0], a.shape[1]
        nh, nw = max(h // 2, 1), max(w // 2, 1)
        # Take the 2×2 blocks (or 2×1 / 1×2 where a side is 1), dropping an odd last row/column.
        bh = 2 if h > 1 else 1
        bw = 2 if w > 1 else 1
        a = a[: nh * bh, : nw * bw]
        levels.append(a.reshape(nh, bh, nw, bw, 4).mean(axis=(1, 3)))
    return levels


# The OpenGL cube-map table: major axis -> (face, sc, tc) as (sign, axis) pairs.
GL_TABLE = {
    "+x": ((-1, 2), (-1, 1)),
    "-x": ((+1, 2), (-1, 1)),
    "+y": ((+1, 0), (+1, 2)),
    "-y": ((+1, 0), (-1, 2)),
    "+z": ((+1, 0), (-1, 1)),
    "-z": ((-1, 0), (-1, 1)),
}


def cube(d):
    a = [abs(x) for x in d]
    if a[0] >= a[1] and a[0] >= a[2]:
        axis = 0
    elif a[1] >= a[2]:
        axis = 1
    else:
        axis = 2
    face = ("-" if d[axis] < 0 else "+") + "xyz"[axis]
    (ss, sa), (ts, ta) = GL_TABLE[face]
    ma = abs(d[axis])
    s = (F(ss) * d[sa] / ma + 1) / 2
    t = (F(ts) * d[ta] / ma + 1) / 2
    return face, s, t


def main():
    out = {"samples": [], "mip": [], "cube": [], "perspective": []}
    for _ in range(120):
        w, h = rng.randint(1, 6), rng.randint(1, 6)
        img = np.array(
            [[[rng.randint(0, 255) for _ in range(4)] for _ in range(w)] for _ in range(h)],
            dtype=np.uint8,
        )
        s = rng.choice([rng.uniform(-2.0, 3.0), rng.uniform(0.0, 1.0), rng.randint(-2, 2) / 2])
        t = rng.choice([rng.uniform(-2.0, 3.0), rng.uniform(0.0, 1.0), rng.randint(-2, 2) / 2])
        filt = rng.choice(["nearest", "bilinear"])
        ws = rng.choice(["repeat", "clamp"])
        wt = rng.choice(["repeat", "clamp"])
        c, taps, weights = sample(img, s, t, filt, ws, wt)
        out["samples"].append(
            {
                "width": w,
                "height": h,
                "texels": img.reshape(-1, 4).tolist(),
                "s": s,
                "t": t,
                "filter": filt,
                "wrap_s": ws,
                "wrap_t": wt,
                "color": c,
                "taps": taps,
                "weights": weights,
            }
        )
    for _ in range(20):
        w, h = rng.choice([1, 2, 3, 4, 5, 8, 13]), rng.choice([1, 2, 4, 6, 7, 16])
        img = np.array(
            [[[rng.randint(0, 255) for _ in range(4)] for _ in range(w)] for _ in range(h)],
            dtype=np.uint8,
        )
        levels = mip_chain(img)
        out["mip"].append(
            {
                "width": w,
                "height": h,
                "texels": img.reshape(-1, 4).tolist(),
                "levels": [
                    {"width": l.shape[1], "height": l.shape[0], "texels": l.reshape(-1, 4).tolist()}
                    for l in levels
                ],
            }
        )
    for _ in range(60):
        d = [rng.randint(-6, 6) for _ in range(3)]
        if d == [0, 0, 0]:
            continue
        face, s, t = cube(d)
        out["cube"].append(
            {"direction": d, "face": face, "s": f"{s.numerator}/{s.denominator}", "t": f"{t.numerator}/{t.denominator}"}
        )
    for _ in range(40):
        z1, z2 = F(rng.randint(1, 12), rng.randint(1, 3)), F(rng.randint(1, 12), rng.randint(1, 3))
        s1, s2 = F(rng.randint(-5, 5)), F(rng.randint(-5, 5), rng.randint(1, 4))
        beta = F(rng.randint(0, 8), 8)
        # On the screen S/z and 1/z are affine in beta.
        q = (1 - beta) / z1 + beta / z2
        sq = (1 - beta) * s1 / z1 + beta * s2 / z2
        s = sq / q
        alpha = beta * z1 / ((1 - beta) * z2 + beta * z1)
        assert (1 - alpha) * s1 + alpha * s2 == s
        out["perspective"].append(
            {
                "z1": str(z1),
                "z2": str(z2),
                "s1": str(s1),
                "s2": str(s2),
                "beta": str(beta),
                "alpha": str(alpha),
                "s": str(s),
                "s_affine": str((1 - beta) * s1 + beta * s2),
            }
        )
    json.dump(out, fp=__import__("sys").stdout, indent=None, separators=(",", ":"))


if __name__ == "__main__":
    main()
