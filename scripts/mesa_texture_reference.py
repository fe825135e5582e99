#!/usr/bin/env python3
"""Textured floors rendered by real OpenGL (Mesa's llvmpipe, EGL surfaceless, OpenGL ES 3).

The reference for `core/tests/render_texture.rs::matches_mesa_*`: a floor receding from the
eye with a 16×16 texture of distinct texels, repeated, drawn with the texture function
"replace" (the colour is the texel) and nearest or linear filtering. The matrices are computed
here with numpy from the textbook formulas (look-at and gluPerspective), independently of the
workbench; the workbench's test builds the same scene from the JSON written here.

Needs gcc, Debian's libegl-dev and libgles-dev (headers) and libegl-mesa0 (the driver),
numpy and Pillow. Run from the repository root:

    python3 scripts/mesa_texture_reference.py

It writes core/tests/data/mesa_floor.json and core/tests/images/mesa_floor_{nearest,linear}.png.
"""

import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from PIL import Image

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
W, H = 320, 240
CLEAR = [0.2, 0.2, 0.25, 1.0]
EYE = np.array([0.0, 0.6, 2.0])
TARGET = np.array([0.0, -0.4, -2.0])
UP = np.array([0.0, 1.0, 0.0])
FOVY, NEAR, FAR = 0.8, 0.1, 20.0
TEX = 16

# The floor y = −0.4 from z = 1 to z = −8, (s, t) from (0, 0) to (3, 6): the texture repeats.
POSITIONS = [
    [-1.5, -0.4, 1.0],
    [1.5, -0.4, 1.0],
    [1.5, -0.4, -8.0],
    [-1.5, -0.4, -8.0],
]
UVS = [[0.0, 0.0], [3.0, 0.0], [3.0, 6.0], [0.0, 6.0]]
TRIANGLES = [[0, 1, 2], [0, 2, 3]]  # counter-clockwise seen from above


def texel(i, j):
    """Texel (i, j), column i from the left, row j from the bottom: every texel distinct."""
    return [8 + 16 * i, 8 + 16 * j, 255 if (i + j) % 2 == 0 else 64, 255]


def look_at(eye, target, up):
    f = target - eye
    f = f / np.linalg.norm(f)
    s = np.cross(f, up)
    s = s / np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.identity(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def perspective(fovy, aspect, n, f):
    c = 1.0 / np.tan(fovy / 2.0)
    return np.array(
        [
            [c / aspect, 0, 0, 0],
            [0, c, 0, 0],
            [0, 0, (f + n) / (n - f), 2 * f * n / (n - f)],
            [0, 0, -1, 0],
        ]
    )


def render(exe, filter_linear):
    clip_from_world = perspective(FOVY, W / H, NEAR, FAR) @ look_at(EYE, TARGET, UP)
    lines = [f"{W} {H}", " ".join(map(str, CLEAR)), f"{TEX} {TEX}"]
    for j in range(TEX):
        for i in range(TEX):
            lines.append(" ".join(map(str, texel(i, j))))
    lines.append(f"{1 if filter_linear else 0} 0 0")
    lines.append(str(3 * len(TRIANGLES)))
    for tri in TRIANGLES:
        for v in tri:
            p = clip_from_world @ np.array(POSITIONS[v] + [1.0])
            lines.append(" ".join(f"{x:.17g}" for x in list(p) + UVS[v]))
    with tempfile.TemporaryDirectory() as tmp:
        src, dst = os.path.join(tmp, "in.txt"), os.path.join(tmp, "out.rgba")
        with open(src, "w") as fh:
            fh.write("\n".join(lines) + "\n")
        env = dict(os.environ, EGL_PLATFORM="surfaceless", LIBGL_ALWAYS_SOFTWARE="1")
        subprocess.run([exe, src, dst], check=True, env=env)
        raw = np.fromfile(dst, dtype=np.uint8).reshape(H, W, 4)
    return raw[::-1]  # glReadPixels gives the bottom row first; images start at the top


def main():
    with tempfile.TemporaryDirectory() as tmp:
        exe = os.path.join(tmp, "mesa_render")
        subprocess.run(
            ["gcc", "-O2", "-o", exe, os.path.join(ROOT, "scripts/mesa_render.c"), "-lEGL", "-lGLESv2"],
            check=True,
        )
        for name, linear in [("nearest", False), ("linear", True)]:
            img = render(exe, linear)
            path = os.path.join(ROOT, f"core/tests/images/mesa_floor_{name}.png")
            Image.fromarray(img, "RGBA").save(path)
            print(f"wrote {path}", file=sys.stderr)
    data = {
        "about": "scripts/mesa_texture_reference.py: the scene of mesa_floor_{nearest,linear}.png",
        "width": W,
        "height": H,
        "clear": CLEAR[:3],
        "eye": EYE.tolist(),
        "target": TARGET.tolist(),
        "up": UP.tolist(),
        "fovy": FOVY,
        "near": NEAR,
        "far": FAR,
        "positions": POSITIONS,
        "uvs": UVS,
        "triangles": TRIANGLES,
        "texture_size": TEX,
        "texels_bottom_row_first": [texel(i, j) for j in range(TEX) for i in range(TEX)],
    }
    with open(os.path.join(ROOT, "core/tests/data/mesa_floor.json"), "w") as fh:
        json.dump(data, fh, indent=1)
        fh.write("\n")


if __name__ == "__main__":
    main()
