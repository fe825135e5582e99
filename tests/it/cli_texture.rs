//! Contract of the textures commands: `trace texture`, `mipmap`, `cube-map`, `texgen`,
//! `perspective`, and the texture flags of `render` and `bench`.

#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use crate::common::{run_cli as run, trace_refused as refused, trace_result as result};

fn close(v: &serde_json::Value, want: f64) -> bool {
    (v.as_f64().unwrap() - want).abs() < 1e-9
}

/// A 2 × 2 PNG: top row red, green; bottom row blue, white (as displayed).
fn png_2x2(dir: &std::path::Path) -> std::path::PathBuf {
    let path = dir.join("quad.png");
    let file = std::fs::File::create(&path).unwrap();
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), 2, 2);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    let mut w = enc.write_header().unwrap();
    w.write_image_data(&[
        255, 0, 0, 255, 0, 255, 0, 255, // top row
        0, 0, 255, 255, 255, 255, 255, 255, // bottom row
    ])
    .unwrap();
    drop(w);
    path
}

#[test]
fn texture_contract() {
    // The 4 × 4 board at (0.3, 0.45): α = 0.7, β = 0.3, white weight 0.58.
    let r = result(&["texture", "--checker", "4", "--st", "0.3,0.45"]);
    let c = r["color"].as_array().unwrap();
    assert!(close(&c[0], 0.58 * 255.0) && close(&c[3], 255.0), "{r}");
    assert_eq!(r["weights"].as_array().unwrap().len(), 4);
    assert!(close(&r["weights"][1], 0.49));
    assert_eq!(r["texels"][0]["i"], 0);
    assert_eq!(r["texels"][0]["j"], 1);
    // Nearest with clamp at s = 1.5: the last column, texel (3, 1): 3 + 1 even, white.
    let r = result(&[
        "texture",
        "--checker",
        "4",
        "--st",
        "1.5,0.3",
        "--filter",
        "nearest",
        "--wrap-s",
        "clamp",
    ]);
    assert_eq!(r["texels"][0]["i"], 3);
    assert!(close(&r["color"][0], 255.0));
    // --wrap clamp for both, --wrap-t repeat overriding t: t = 1.25 → 0.25 → row 1.
    let r = result(&[
        "texture",
        "--checker",
        "4",
        "--st",
        "-0.5,1.25",
        "--filter",
        "nearest",
        "--wrap",
        "clamp",
        "--wrap-t",
        "repeat",
    ]);
    assert_eq!(
        (r["texels"][0]["i"].clone(), r["texels"][0]["j"].clone()),
        (0.into(), 1.into())
    );
    // A file: rows from the bottom, so texel (0, 0) is the bottom-left pixel, blue.
    let dir = tempfile::tempdir().unwrap();
    let png = png_2x2(dir.path());
    let p = png.to_str().unwrap();
    let r = result(&[
        "texture",
        "--texture",
        p,
        "--st",
        "0.25,0.25",
        "--filter",
        "nearest",
    ]);
    assert_eq!(r["color"], serde_json::json!([0.0, 0.0, 255.0, 255.0]));
    let r = result(&[
        "texture",
        "--texture",
        p,
        "--st",
        "0.25,0.75",
        "--filter",
        "nearest",
    ]);
    assert_eq!(r["color"], serde_json::json!([255.0, 0.0, 0.0, 255.0]));
    // The centre: the mean of all four.
    let r = result(&["texture", "--texture", p, "--st", "0.5,0.5"]);
    assert!(close(&r["color"][0], 127.5) && close(&r["color"][1], 127.5));
    // Bad input: one line, exit 2.
    let junk = dir.path().join("junk.png");
    std::fs::write(&junk, b"not an image").unwrap();
    refused(
        &[
            "texture",
            "--texture",
            junk.to_str().unwrap(),
            "--st",
            "0,0",
        ],
        "cannot be read",
    );
    refused(
        &["texture", "--checker", "0", "--st", "0,0"],
        "checkerboard",
    );
    refused(&["texture", "--checker", "4", "--st", "0"], "S,T");
    refused(&["texture", "--st", "0,0"], "");
    refused(
        &[
            "texture",
            "--texture",
            dir.path().to_str().unwrap(),
            "--st",
            "0,0",
        ],
        "not a regular file",
    );
}

#[test]
fn mipmap_contract() {
    let r = result(&["mipmap", "--texture-size", "256,256", "--footprint", "40"]);
    assert!(close(&r["lambda"], 6.4f64.log2()));
    assert_eq!(
        (r["level_lo"].clone(), r["level_hi"].clone()),
        (2.into(), 3.into())
    );
    assert!(close(&r["weight"], 6.4f64.log2() - 2.0));
    // Magnification uses level 0.
    let r = result(&["mipmap", "--texture-size", "64,64", "--footprint", "128"]);
    assert_eq!(
        (r["level_lo"].clone(), r["level_hi"].clone()),
        (0.into(), 0.into())
    );
    assert!(close(&r["weight"], 0.0));
    refused(
        &["mipmap", "--texture-size", "0,64", "--footprint", "1"],
        "no texels",
    );
    refused(
        &["mipmap", "--texture-size", "8,8", "--footprint", "-1"],
        "positive",
    );
}

#[test]
fn cube_map_contract() {
    let r = result(&["cube-map", "--direction", "1,2,-4"]);
    assert_eq!(r["face"], "-z");
    assert!(close(&r["s"], 0.375) && close(&r["t"], 0.25));
    let r = result(&["cube-map", "--direction", "-3,1,1/2"]);
    assert_eq!(r["face"], "-x");
    // s′ = z = ½, t′ = −y = −1, |m| = 3: s = 7/12, t = 1/3.
    assert!(close(&r["s"], 7.0 / 12.0) && close(&r["t"], 1.0 / 3.0));
    // The printed table turns +x by 180°.
    let r = result(&["cube-map", "--direction", "4,1,-2", "--table", "printed"]);
    assert_eq!(r["face"], "+x");
    assert!(close(&r["s"], 0.25) && close(&r["t"], 0.625));
    assert!(close(&r["opengl"]["s"], 0.75) && close(&r["opengl"]["t"], 0.375));
    refused(&["cube-map", "--direction", "0,0,0"], "zero vector");
    refused(&["cube-map", "--direction", "1,2"], "3");
    let (code, out, err) = run(&["trace", "cube-map", "--direction", "0,0,0", "--lang", "de"]);
    assert_eq!((code, out.as_str()), (2, ""));
    assert!(
        err.starts_with("Fehler: ") && err.contains("Nullvektor"),
        "{err}"
    );
}

#[test]
fn texgen_and_perspective_contract() {
    let r = result(&[
        "texgen",
        "--plane-s",
        "1/4,0,0,1/2",
        "--plane-t",
        "0,0,1,0",
        "--point",
        "2,1,3",
    ]);
    assert_eq!(r["st"], serde_json::json!([1.0, 3.0]));
    let r = result(&[
        "perspective",
        "--z1",
        "1",
        "--z2",
        "4",
        "--s1",
        "0",
        "--s2",
        "1",
        "--beta",
        "1/2",
    ]);
    assert!(close(&r["alpha"], 0.2) && close(&r["s"], 0.2) && close(&r["s_affine"], 0.5));
    let r = result(&[
        "perspective",
        "--z1",
        "1",
        "--z2",
        "4",
        "--s1",
        "0",
        "--s2",
        "1",
        "--beta",
        "1/2",
        "--formula",
        "printed",
    ]);
    assert!(close(&r["alpha"], 1.0 / 3.0), "{r}");
    refused(
        &[
            "perspective",
            "--z1",
            "0",
            "--z2",
            "4",
            "--s1",
            "0",
            "--s2",
            "1",
            "--beta",
            "1/2",
        ],
        "positive",
    );
    refused(
        &[
            "perspective",
            "--z1",
            "1",
            "--z2",
            "4",
            "--s1",
            "0",
            "--s2",
            "1",
            "--beta",
            "3/2",
        ],
        "[0, 1]",
    );
}
