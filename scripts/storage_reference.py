#!/usr/bin/env python3
"""Independent reference for the image-storage and blending cores (cg-core,
core/src/storage/ and core/src/blend/).

Draws random inputs and computes them straight from the definitions, with code of its own;
writes them with the expected values to core/tests/data/storage_reference.json, which
core/tests/storage_reference.rs reads.

    rle:        runs by itertools.groupby; a run of 3 or more as count + symbol, a digit or a
                backslash escaped with a backslash (the format of lessons/storage); decoded
                by a regular expression
    huffman:    the tree with heapq, ties by (weight, order): leaves by symbol first, inner
                nodes in the order made; the lighter of the two on the left (0); the optimum
                total length as the sum of the merged weights
    diff:       numpy.diff after the first value
    quantize:   RGB565 by integer division, back by bit replication
    dct:        scipy.fft.dctn(block - 128, norm='ortho'), the luminance table scaled by the
                IJG formula, rounding half away from zero (a value within 1e-9 of a half is
                the half), the zig-zag order by sorting (r + c, r or -r), idctn back
    blend:      the OpenGL blend equation with fractions.Fraction, clamped to [0, 1]
    primitives: 3N, N + 2, N + 2 and N + 2 vertices with 3N indices

Run from the repository root:

    python3 scripts/storage_reference.py
"""

import heapq
import itertools
import json
import math
import pathlib
import re
from fractions import Fraction

import numpy as np
from scipy.fft import dctn, idctn

SEED = 20261217
OUT = pathlib.Path(__file__).resolve().parent.parent / "core/tests/data/storage_reference.json"
rng = np.random.default_rng(SEED)


def rle_encode(text):
    out = []
    for c, group in itertools.groupby(text):
        n = len(list(group))
        sym = "\\" + c if (c.isdigit() and c.isascii()) or c == "\\" else c
        out.append(f"{n}{sym}" if n >= 3 else sym * n)
    return "".join(out)


TOKEN = re.compile(r"([0-9]+)(\\.|.)|(\\.)|(.)", re.S)


def rle_decode(code):
    out = []
    for m in TOKEN.finditer(code):
        count, sym, esc, plain = m.groups()
        if count is not None:
            out.append(sym[-1] * int(count))
        elif esc is not None:
            out.append(esc[1])
        else:
            out.append(plain)
    return "".join(out)


def random_text(alphabet, lo, hi):
    n = int(rng.integers(lo, hi + 1))
    text = []
    while len(text) < n:
        c = alphabet[int(rng.integers(0, len(alphabet)))]
        run = int(rng.choice([1, 1, 2, 3, 4, 5, 7, 12]))
        text.extend([c] * run)
    return "".join(text[:n])


def rle_cases():
    cases = []
    for alphabet in ["AB", "HALO", "A1B2", "x5\\ 9", "0123456789", "aÄß€"]:
        for _ in range(8):
            text = random_text(alphabet, 1, 40)
            code = rle_encode(text)
            assert rle_decode(code) == text
            cases.append({"text": text, "encoded": code})
    return cases


def huffman(text):
    freq = {}
    for c in text:
        freq[c] = freq.get(c, 0) + 1
    symbols = sorted(freq)
    heap = []
    children = {}
    order = 0
    for s in symbols:
        heapq.heappush(heap, (freq[s], order, s))
        order += 1
    optimum = 0
    while len(heap) > 1:
        w1, o1, a = heapq.heappop(heap)
        w2, o2, b = heapq.heappop(heap)
        node = ("node", order)
        children[node] = (a, b)
        optimum += w1 + w2
        heapq.heappush(heap, (w1 + w2, order, node))
        order += 1
    root = heap[0][2]
    codes = {}

    def walk(n, prefix):
        if n in children:
            walk(children[n][0], prefix + "0")
            walk(children[n][1], prefix + "1")
        else:
            codes[n] = prefix or "0"

    walk(root, "")
    if len(freq) == 1:
        optimum = len(text)
    bits = sum(freq[c] * len(codes[c]) for c in freq)
    assert bits == optimum
    return codes, bits


def huffman_cases():
    cases = []
    for alphabet in ["AB", "ABC", "ABRACD", "abcdefgh", "aaaabbc", " .xyz"]:
        for _ in range(6):
            text = random_text(alphabet, 1, 60)
            codes, bits = huffman(text)
            cases.append({"text": text, "codes": codes, "bits": bits})
    for text in ["ABRACADABRA", "MISSISSIPPI", "AAAA", "ABCDABCD"]:
        codes, bits = huffman(text)
        cases.append({"text": text, "codes": codes, "bits": bits})
    return cases


LUMINANCE = np.array([
    [16, 11, 10, 16, 24, 40, 51, 61],
    [12, 12, 14, 19, 26, 58, 60, 55],
    [14, 13, 16, 24, 40, 57, 69, 56],
    [14, 17, 22, 29, 51, 87, 80, 62],
    [18, 22, 37, 56, 68, 109, 103, 77],
    [24, 35, 55, 64, 81, 104, 113, 92],
    [49, 64, 78, 87, 103, 121, 120, 101],
    [72, 92, 95, 98, 112, 100, 103, 99],
])

ZIGZAG = sorted(((r, c) for r in range(8) for c in range(8)),
                key=lambda p: (p[0] + p[1], p[0] if (p[0] + p[1]) % 2 else -p[0]))


def scaled(q):
    s = 5000 // q if q < 50 else 200 - 2 * q
    return np.clip((s * LUMINANCE + 50) // 100, 1, 255)


def round_half_away(x):
    t = 2 * x
    if abs(t - round(t)) < 1e-9:
        x = round(t) / 2
    return int(math.copysign(math.floor(abs(x) + 0.5), x))


def dct_case(block, q):
    f = np.array(block, dtype=float).reshape(8, 8)
    coef = dctn(f - 128, norm="ortho")
    table = scaled(q)
    quant = np.array([[round_half_away(coef[u, v] / table[u, v]) for v in range(8)]
                      for u in range(8)])
    back = idctn((quant * table).astype(float), norm="ortho") + 128
    rec = np.array([[min(255, max(0, round_half_away(back[y, x]))) for x in range(8)]
                    for y in range(8)])
    return {
        "block": [int(x) for x in block],
        "quality": q,
        "coefficients": coef.tolist(),
        "table": table.tolist(),
        "quantized": quant.tolist(),
        "zigzag": [int(quant[r, c]) for r, c in ZIGZAG],
        "reconstructed": rec.tolist(),
    }


def dct_cases():
    cases = []
    example = [52, 55, 61, 66, 70, 61, 64, 73, 63, 59, 55, 90, 109, 85, 69, 72, 62, 59, 68, 113,
               144, 104, 66, 73, 63, 58, 71, 122, 154, 106, 70, 69, 67, 61, 68, 104, 126, 88,
               68, 70, 79, 65, 60, 70, 77, 68, 58, 75, 85, 71, 64, 59, 55, 61, 65, 83, 87, 79,
               69, 68, 65, 76, 78, 94]
    for q in [50, 10, 90, 100, 1, 25, 75]:
        cases.append(dct_case(example, q))
    for _ in range(12):
        kind = int(rng.integers(0, 3))
        if kind == 0:
            block = rng.integers(0, 256, 64)
        elif kind == 1:
            base = int(rng.integers(30, 200))
            block = np.clip(base + rng.integers(-12, 13, 64), 0, 255)
        else:
            gx, gy = rng.integers(-8, 9, 2)
            block = [int(np.clip(128 + gx * (i % 8) + gy * (i // 8), 0, 255)) for i in range(64)]
        cases.append(dct_case(list(block), int(rng.integers(1, 101))))
    return cases


FACTORS = ["ZERO", "ONE", "SRC_COLOR", "ONE_MINUS_SRC_COLOR", "DST_COLOR",
           "ONE_MINUS_DST_COLOR", "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA", "DST_ALPHA",
           "ONE_MINUS_DST_ALPHA"]


def factor(name, s, d):
    """The RGBA quadruple of a factor (OpenGL's table)."""
    one = [Fraction(1)] * 4
    return {
        "ZERO": [Fraction(0)] * 4,
        "ONE": one,
        "SRC_COLOR": s,
        "ONE_MINUS_SRC_COLOR": [1 - x for x in s],
        "DST_COLOR": d,
        "ONE_MINUS_DST_COLOR": [1 - x for x in d],
        "SRC_ALPHA": [s[3]] * 4,
        "ONE_MINUS_SRC_ALPHA": [1 - s[3]] * 4,
        "DST_ALPHA": [d[3]] * 4,
        "ONE_MINUS_DST_ALPHA": [1 - d[3]] * 4,
    }[name]


def blend_cases():
    cases = []
    for sf in FACTORS:
        for df in FACTORS:
            den = int(rng.choice([2, 4, 5, 8, 10]))
            s = [Fraction(int(rng.integers(0, den + 1)), den) for _ in range(4)]
            d = [Fraction(int(rng.integers(0, den + 1)), den) for _ in range(4)]
            ks, kd = factor(sf, s, d), factor(df, s, d)
            out = [min(Fraction(1), max(Fraction(0), ks[i] * s[i] + kd[i] * d[i]))
                   for i in range(4)]
            cases.append({
                "src": [str(x) for x in s],
                "dst": [str(x) for x in d],
                "sfactor": sf,
                "dfactor": df,
                "color": [str(x) for x in out],
            })
    return cases


def other_cases():
    quant = []
    for _ in range(40):
        r, g, b = (int(x) for x in rng.integers(0, 256, 3))
        f = [r // 8, g // 4, b // 8]
        back = [(f[0] * 8) | (f[0] // 4), (f[1] * 4) | (f[1] // 16), (f[2] * 8) | (f[2] // 4)]
        quant.append({"rgb": [r, g, b], "fields": f, "packed": f[0] * 2048 + f[1] * 32 + f[2],
                      "restored": back})
    diffs = []
    for _ in range(20):
        n = int(rng.integers(1, 20))
        v = [int(x) for x in np.cumsum(rng.integers(-9, 10, n)) + int(rng.integers(0, 256))]
        diffs.append({"values": v, "encoded": [v[0]] + [int(x) for x in np.diff(v)]})
    prims = []
    for n in [1, 2, 3, 6, 10, 37, 1000]:
        prims.append({"triangles": n, "list": 3 * n, "strip": n + 2, "fan": n + 2,
                      "indexed": [n + 2, 3 * n]})
    return quant, diffs, prims


def main():
    quant, diffs, prims = other_cases()
    doc = {
        "seed": SEED,
        "rle": rle_cases(),
        "huffman": huffman_cases(),
        "dct": dct_cases(),
        "blend": blend_cases(),
        "quantize": quant,
        "diff": diffs,
        "primitives": prims,
    }
    OUT.write_text(json.dumps(doc, ensure_ascii=False, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
