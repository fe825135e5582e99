//! Contract of `render`, `trace vertex` and `bench`.

#![allow(clippy::unwrap_used)] // tests may unwrap

use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cg-workbench"))
}

fn run(args: &[&str]) -> (i32, String, String) {
    let out = bin().args(args).output().expect("run cg-workbench");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn read_png(path: &std::path::Path) -> tiny_skia::Pixmap {
    tiny_skia::Pixmap::load_png(path).expect("a PNG")
}

#[test]
fn render_writes_the_pipelines_image() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("cube.png");
    let (code, _, err) = run(&[
        "render",
        "--scene",
        "cube",
        "--width",
        "64",
        "--height",
        "48",
        "--shading",
        "unlit",
        "--eye",
        "0,0,4",
        "--background",
        "0,0,1",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let png = read_png(&out);
    assert_eq!((png.width(), png.height()), (64, 48));
    // Unlit: the centre shows the front face in the default Kd (0.8, 0.6, 0.5); the corner is
    // the background.
    let c = png.pixel(32, 24).unwrap();
    assert_eq!(
        (c.red(), c.green(), c.blue(), c.alpha()),
        (204, 153, 128, 255)
    );
    let b = png.pixel(0, 0).unwrap();
    assert_eq!((b.red(), b.green(), b.blue()), (0, 0, 255));
}

#[test]
fn render_reads_obj_with_mtl_and_off() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("quad.obj"),
        "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nusemtl red\nf 1 2 3\nusemtl green\nf 1 3 4\n",
    )
    .unwrap();
    std::fs::write(
        dir.path().join("quad.mtl"),
        "newmtl red\nKd 1 0 0\nnewmtl green\nKd 0 1 0\n",
    )
    .unwrap();
    let out = dir.path().join("quad.png");
    let (code, _, err) = run(&[
        "render",
        "--mesh",
        dir.path().join("quad.obj").to_str().unwrap(),
        "--width",
        "40",
        "--height",
        "40",
        "--shading",
        "unlit",
        "--projection",
        "orthographic",
        "--eye",
        "0,0,2",
        "--fovy",
        "60",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let png = read_png(&out);
    let lower_right = png.pixel(30, 30).unwrap();
    assert_eq!(
        (lower_right.red(), lower_right.green(), lower_right.blue()),
        (255, 0, 0)
    );
    let upper_left = png.pixel(9, 9).unwrap();
    assert_eq!(
        (upper_left.red(), upper_left.green(), upper_left.blue()),
        (0, 255, 0)
    );
    std::fs::write(
        dir.path().join("tri.off"),
        "OFF\n3 1 0\n-1 -1 0\n1 -1 0\n0 1 0\n3 0 1 2\n",
    )
    .unwrap();
    let (code, _, err) = run(&[
        "render",
        "--mesh",
        dir.path().join("tri.off").to_str().unwrap(),
        "--width",
        "16",
        "--height",
        "16",
        "--no-cull",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn trace_vertex_json() {
    let (code, out, err) = run(&[
        "trace",
        "vertex",
        "--point",
        "0.5,0.5,0",
        "--eye",
        "0,0,3.6",
        "--target",
        "0,0,0",
        "--up",
        "0,1,0",
        "--fovy",
        "45",
        "--near",
        "0.1",
        "--far",
        "10",
        "--viewport",
        "100,100",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["algorithm"], "vertex");
    let r = &v["result"];
    let get = |k: &str| -> Vec<f64> { serde_json::from_value(r[k].clone()).unwrap() };
    assert_eq!(get("world"), vec![0.5, 0.5, 0.0]);
    assert_eq!(get("view"), vec![0.5, 0.5, -3.6]);
    // T_P with n = 0.1: h = 2n·tan(22.5°), b = h; x_clip = 2x/b, w = z_view·(−1/n) = 36.
    let h = 0.2 * (22.5f64).to_radians().tan();
    let clip = get("clip");
    assert!(
        (clip[0] - 1.0 / h).abs() < 1e-9 && (clip[3] - 36.0).abs() < 1e-9,
        "{clip:?}"
    );
    let ndc = get("ndc");
    cg_core::assert_close!(ndc[0], 1.0 / h / 36.0, 1e-12);
    // z_ndc = (n+f)/(n(n−f))·z/w + 2f/(n−f)/w.
    let (n, f) = (0.1, 10.0);
    let z_clip = (n + f) / (n * (n - f)) * -3.6 + 2.0 * f / (n - f);
    cg_core::assert_close!(ndc[2], z_clip / 36.0, 1e-12);
    let raster = get("raster");
    cg_core::assert_close!(raster[0], (ndc[0] + 1.0) * 50.0, 1e-9);
    cg_core::assert_close!(raster[1], (1.0 - ndc[1]) * 50.0, 1e-9);
    cg_core::assert_close!(raster[2], f64::midpoint(ndc[2], 1.0), 1e-12);
    assert_eq!(r["inside"], true);
}

#[test]
fn bad_input_is_one_line_and_status_2() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.png");
    let o = out.to_str().unwrap();
    let garbage = dir.path().join("bad.obj");
    std::fs::write(&garbage, "v 0 0 0\nf 1 2 3\n").unwrap();
    let cases: Vec<Vec<&str>> = vec![
        vec![
            "render", "--scene", "cube", "--width", "0", "--height", "10", "-o", o,
        ],
        vec![
            "render", "--scene", "cube", "--width", "10", "--height", "10", "--eye", "1,2,3",
            "--target", "1,2,3", "-o", o,
        ],
        vec![
            "render", "--scene", "cube", "--width", "10", "--height", "10", "--near", "0", "-o", o,
        ],
        vec![
            "render", "--scene", "cube", "--width", "10", "--height", "10", "--near", "5", "--far",
            "5", "-o", o,
        ],
        vec![
            "render", "--scene", "nope", "--width", "10", "--height", "10", "-o", o,
        ],
        vec![
            "render",
            "--mesh",
            "/does/not/exist.obj",
            "--width",
            "10",
            "--height",
            "10",
            "-o",
            o,
        ],
        vec![
            "render",
            "--mesh",
            garbage.to_str().unwrap(),
            "--width",
            "10",
            "--height",
            "10",
            "-o",
            o,
        ],
        vec!["render", "--width", "10", "--height", "10", "-o", o],
        vec![
            "render", "--scene", "cube", "--width", "10", "--height", "10", "--eye", "1,2", "-o", o,
        ],
        vec!["trace", "vertex", "--point", "1,1,1", "--viewport", "0,10"],
        vec!["trace", "vertex", "--point", "1,1,nan"],
        vec![
            "trace", "vertex", "--point", "1,1,1", "--up", "0,0,1", "--eye", "0,0,5",
        ],
        vec!["bench", "--width", "0"],
        vec!["bench", "--frames", "0"],
        vec!["bench", "--mesh", "/does/not/exist.off"],
    ];
    for args in cases {
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("error"), "{args:?}: {err}");
    }
}

#[test]
fn bench_json_keys() {
    let (code, out, err) = run(&[
        "bench",
        "--width",
        "64",
        "--height",
        "48",
        "--frames",
        "3",
        "--threads",
        "1",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for k in [
        "p50_ms",
        "min_ms",
        "frames",
        "triangles",
        "covered_pixels",
        "threads",
    ] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    assert_eq!(v["frames"], 3);
    assert_eq!(v["threads"], 1);
    assert_eq!(v["triangles"], 75_264);
    // At distance 3.6 the unit sphere covers a disc of radius ≈ 24·(1/√(3.6²−1))/tan(0.4) px.
    let covered = v["covered_pixels"].as_u64().unwrap();
    let r = 24.0 / (0.4f64).tan() / (3.6f64 * 3.6 - 1.0).sqrt();
    let disc = std::f64::consts::PI * r * r;
    cg_core::assert_close!(covered as f64, disc, 0.05 * disc, "{covered} vs {disc}");
    assert!(v["p50_ms"].as_f64().unwrap() >= v["min_ms"].as_f64().unwrap());
    let kernel = v["lighting_kernel"].as_str().unwrap();
    assert!(kernel == "avx2" || kernel == "baseline", "{kernel}");
    #[cfg(target_arch = "x86_64")]
    assert_eq!(
        kernel == "avx2",
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("avx")
    );
}

#[test]
fn render_draws_the_utah_teapot() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("teapot.png");
    let (code, _, err) = run(&[
        "render",
        "--scene",
        "teapot",
        "--width",
        "80",
        "--height",
        "60",
        "--shading",
        "unlit",
        "--background",
        "0,0,1",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let png = read_png(&out);
    // Unlit: the body at the centre in the default Kd (0.8, 0.6, 0.5); the corner is the
    // background.
    let c = png.pixel(40, 30).unwrap();
    assert_eq!((c.red(), c.green(), c.blue()), (204, 153, 128));
    let b = png.pixel(0, 0).unwrap();
    assert_eq!((b.red(), b.green(), b.blue()), (0, 0, 255));
    let covered = (0..60)
        .flat_map(|y| (0..80).map(move |x| (x, y)))
        .filter(|&(x, y)| png.pixel(x, y).is_some_and(|p| p.blue() != 255))
        .count();
    // The teapot, 2 wide and 0.98 high after fitting, seen from distance 3.6 with fovy 45°:
    // the visible height is 2·3.6·tan(22.5°) = 2.98, so its box is about 40 × 20 = 800 pixels,
    // of which the teapot fills a good half.
    assert!((300..800).contains(&covered), "{covered}");
}

/// The cube `[−1, 1]³` moved by `(dx, dy, dz)`, as OFF (faces counter-clockwise from outside).
fn cube_off(d: [f64; 3]) -> String {
    use std::fmt::Write as _;
    let mut s = String::from("OFF\n8 6 0\n");
    for i in 0..8 {
        let c = |bit: usize, k: usize| {
            if i >> bit & 1 == 1 {
                1.0 + d[k]
            } else {
                -1.0 + d[k]
            }
        };
        writeln!(s, "{} {} {}", c(0, 0), c(1, 1), c(2, 2)).unwrap();
    }
    for f in [
        "0 2 3 1", "4 5 7 6", "0 1 5 4", "2 6 7 3", "0 4 6 2", "1 3 7 5",
    ] {
        writeln!(s, "4 {f}").unwrap();
    }
    s
}

/// Renders `mesh` at 64 × 64 with `extra` flags; the pixels as RGB.
fn render_mesh(mesh: &std::path::Path, extra: &[&str]) -> Vec<[u8; 3]> {
    let out = mesh.with_extension(format!("{}.png", extra.len()));
    let mut args = vec![
        "render",
        "--mesh",
        mesh.to_str().unwrap(),
        "--width",
        "64",
        "--height",
        "64",
        "--no-cull",
        "-o",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let (code, _, err) = run(&args);
    assert_eq!(code, 0, "{args:?}: {err}");
    let png = read_png(&out);
    png.pixels()
        .iter()
        .map(|p| [p.red(), p.green(), p.blue()])
        .collect()
}

#[test]
fn mesh_camera_in_its_own_coordinates_unless_fitted() {
    let dir = tempfile::tempdir().unwrap();
    let far = dir.path().join("far.off");
    std::fs::write(&far, cube_off([1000.0, 2000.0, -3000.0])).unwrap();
    let origin = dir.path().join("origin.off");
    std::fs::write(&origin, cube_off([0.0; 3])).unwrap();
    // The default background 0.2, 0.2, 0.25.
    let bg = [51, 51, 64];
    let px = |img: &[[u8; 3]], x: usize, y: usize| img[y * 64 + x];
    // Eye 9 in front of the cube's front face z = −2999 looking along −z: the face's half
    // side 1 at distance 9 with a 45° field of view spans |ndc| ≤ 1 / (9 tan 22.5°) = 0.268,
    // about 8.6 pixels around the centre.
    let own = render_mesh(
        &far,
        &["--eye", "1000,2000,-2990", "--target", "1000,2000,-3000"],
    );
    assert_ne!(px(&own, 32, 32), bg);
    assert_ne!(px(&own, 32, 26), bg);
    assert_ne!(px(&own, 38, 32), bg);
    assert_eq!(px(&own, 32, 20), bg);
    assert_eq!(px(&own, 44, 32), bg);
    assert_eq!(px(&own, 2, 2), bg);
    // The same camera in fitted coordinates sees nothing: the fitted cube is at the origin.
    let fitted = render_mesh(
        &far,
        &[
            "--eye",
            "1000,2000,-2990",
            "--target",
            "1000,2000,-3000",
            "--fit",
        ],
    );
    assert!(fitted.iter().all(|&p| p == bg));
    // Without camera flags the mesh is fitted: the far cube looks like the cube at the
    // origin seen by the default camera, pixel for pixel.
    // (Shading may differ by one level: the renderer works partly in model coordinates,
    // where 3.6 − 3000 rounds.)
    let default = render_mesh(&far, &[]);
    let reference = render_mesh(&origin, &["--no-fit", "--eye", "0,0,3.6"]);
    let covered = |img: &[[u8; 3]]| img.iter().map(|&p| p != bg).collect::<Vec<_>>();
    assert!(
        covered(&default) == covered(&reference),
        "the same pixels are covered"
    );
    let worst = default
        .iter()
        .zip(&reference)
        .flat_map(|(a, b)| (0..3).map(move |k| a[k].abs_diff(b[k])))
        .max();
    assert!(worst <= Some(1), "{worst:?}");
    assert_ne!(px(&default, 32, 32), bg);
    // --no-fit keeps the far cube where it is, out of the default camera's view.
    let unfitted = render_mesh(&far, &["--no-fit"]);
    assert!(unfitted.iter().all(|&p| p == bg), "nothing is seen");
}

#[test]
fn fit_flags_are_explained_and_checked() {
    let (code, out, _) = run(&["render", "--help"]);
    assert_eq!(code, 0);
    assert!(out.contains("--fit") && out.contains("--no-fit"), "{out}");
    assert!(out.contains("own coordinates"), "{out}");
    let (code, _, err) = run(&[
        "render", "--scene", "cube", "--width", "8", "--height", "8", "--fit", "-o", "x.png",
    ]);
    assert_eq!(code, 2, "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
}
