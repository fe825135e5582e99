#!/usr/bin/env python3
"""The peer benchmark: `cg-workbench bench` against Mesa's llvmpipe on the same scene.

For each mesh (the built-in UV sphere and scanned meshes) and eye distance, the bench scene is
written once by `core/examples/peer_scene.rs` (the mesh and the exact matrices of every timed
frame) and rendered by `scripts/mesa_bench.c` through EGL surfaceless and OpenGL ES 3 with the
bench's per-fragment Phong, the same clear and the same read-back of the RGBA8 colour buffer.
The two renderers run alternately, several rounds, so both see the same load on the machine;
each run prints p50 and p90 of its frame times, the ratio llvmpipe p50 / ours p50, and the
covered pixels of the last frame of both (which must match: the same triangles on the same
pixels).

The scanned meshes come from Debian's package libcgal-demo (CGAL's demo data, in
/usr/share/doc/libcgal-dev/data.tar.gz): bunny00.off (the Stanford bunny, 75 408 triangles)
and armadillo.off (the Stanford armadillo, decimated, 52 000 triangles). They are unpacked
into target/peer_bench/.

Needs gcc, Debian's libegl-dev, libgles-dev and libegl-mesa0, and libcgal-demo:

    apt-get install gcc libegl-dev libgles-dev libegl-mesa0 libcgal-demo
    python3 scripts/peer_bench.py                  # 3 rounds, 2 threads, both distances
    python3 scripts/peer_bench.py --rounds 5 --meshes bunny --distances 2.0

It builds `cg-workbench` and the example in release mode first (`--no-build` skips that).
"""

import argparse
import json
import os
import subprocess
import sys
import tarfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CGAL_DATA = "/usr/share/doc/libcgal-dev/data.tar.gz"
SCANNED = {
    "bunny": "data/meshes/bunny00.off",
    "armadillo": "data/meshes/armadillo.off",
}


def target_dir():
    return os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))


def run(cmd, env=None):
    r = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"peer_bench: {' '.join(cmd)} failed:\n{r.stderr}")
    return r.stdout


def mesh_file(name, work):
    """The path of a scanned mesh, unpacked from CGAL's demo data once."""
    member = SCANNED[name]
    path = os.path.join(work, os.path.basename(member))
    if not os.path.exists(path):
        if not os.path.exists(CGAL_DATA):
            sys.exit(f"peer_bench: {CGAL_DATA} is missing: apt-get install libcgal-demo")
        with tarfile.open(CGAL_DATA) as tar:
            f = tar.extractfile(member)
            if f is None:
                sys.exit(f"peer_bench: {member} is not in {CGAL_DATA}")
            with open(path, "wb") as out:
                out.write(f.read())
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rounds", type=int, default=3, help="alternating runs of each case")
    ap.add_argument("--frames", type=int, default=60, help="timed frames per run")
    ap.add_argument("--threads", type=int, default=2, help="our workers and LP_NUM_THREADS")
    ap.add_argument("--distances", type=float, nargs="+", default=[3.6, 2.0])
    ap.add_argument(
        "--meshes", nargs="+", default=["sphere", "bunny", "armadillo"],
        choices=["sphere", *SCANNED],
    )
    ap.add_argument("--no-build", action="store_true", help="use the binaries as they are")
    ap.add_argument("--json", help="also write every run to this file")
    a = ap.parse_args()

    tgt = target_dir()
    work = os.path.join(tgt, "peer_bench")
    os.makedirs(work, exist_ok=True)
    bench_bin = os.path.join(tgt, "release", "cg-workbench")
    scene_bin = os.path.join(tgt, "release", "examples", "peer_scene")
    mesa_bin = os.path.join(work, "mesa_bench")
    if not a.no_build:
        run(["cargo", "build", "--release", "--locked", "--bin", "cg-workbench"])
        run(["cargo", "build", "--release", "--locked", "-p", "cg-core", "--example", "peer_scene"])
    run(["gcc", "-O2", "-o", mesa_bin, os.path.join(ROOT, "scripts", "mesa_bench.c"),
         "-lEGL", "-lGLESv2"])

    cases = []
    for m in a.meshes:
        path = None if m == "sphere" else mesh_file(m, work)
        for d in a.distances:
            scene = os.path.join(work, f"{m}_{d}.scene")
            run([scene_bin, scene, str(d), str(a.frames), path or "sphere"])
            cases.append((m, d, path, scene))

    env = dict(os.environ, LP_NUM_THREADS=str(a.threads))
    results = []
    print(f"{'mesh':<10} {'dist':>4} {'round':>5} | {'ours p50':>8} {'p90':>6} {'p90/p50':>7} | "
          f"{'llvmpipe p50':>12} {'p90':>6} | {'ratio':>5} | coverage ours / llvmpipe")
    for r in range(a.rounds):
        for m, d, path, scene in cases:
            def ours():
                cmd = [bench_bin, "bench", "--distance", str(d), "--threads", str(a.threads),
                       "--frames", str(a.frames), "--format", "json"]
                if path:
                    cmd += ["--mesh", path]
                return json.loads(run(cmd))

            def mesa():
                return json.loads(run([mesa_bin, scene], env=env))

            # Alternate which one runs first, so neither always follows the other.
            if r % 2 == 0:
                o = ours()
                g = mesa()
            else:
                g = mesa()
                o = ours()
            ratio = g["p50_ms"] / o["p50_ms"]
            same = "equal" if o["covered_pixels"] == g["covered_pixels"] else "DIFFER"
            print(f"{m:<10} {d:>4} {r + 1:>5} | {o['p50_ms']:>8.2f} {o['p90_ms']:>6.2f} "
                  f"{o['p90_ms'] / o['p50_ms']:>7.2f} | {g['p50_ms']:>12.2f} {g['p90_ms']:>6.2f} | "
                  f"{ratio:>5.2f} | {o['covered_pixels']} / {g['covered_pixels']} {same}",
                  flush=True)
            results.append({"mesh": m, "distance": d, "round": r + 1, "ours": o, "llvmpipe": g,
                            "ratio": ratio})
    print("\nmedian over the rounds (ratio = llvmpipe p50 / ours p50):")
    for m, d, _, _ in cases:
        rs = [x for x in results if x["mesh"] == m and x["distance"] == d]
        med = lambda xs: sorted(xs)[len(xs) // 2]
        print(f"{m:<10} {d:>4}: ours p50 {med([x['ours']['p50_ms'] for x in rs]):.2f} ms "
              f"p90 {med([x['ours']['p90_ms'] for x in rs]):.2f} ms, llvmpipe p50 "
              f"{med([x['llvmpipe']['p50_ms'] for x in rs]):.2f} ms p90 "
              f"{med([x['llvmpipe']['p90_ms'] for x in rs]):.2f} ms, ratio "
              f"{med([x['ratio'] for x in rs]):.2f} (runs {min(x['ratio'] for x in rs):.2f}–"
              f"{max(x['ratio'] for x in rs):.2f})")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(results, f, indent=1)


if __name__ == "__main__":
    main()
