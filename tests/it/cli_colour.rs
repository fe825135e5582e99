//! The command-line contract of `cg-workbench trace color`.

use crate::common::run_cli as run;

fn json(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["trace", "color"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--format", "json"]);
    let (code, out, err) = run(&all);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).expect("JSON")
}

fn value(j: &serde_json::Value) -> Vec<f64> {
    j["result"]["value"]
        .as_array()
        .expect("result.value")
        .iter()
        .map(|v| v.as_f64().expect("number"))
        .collect()
}

#[track_caller]
fn assert_close(got: &[f64], want: &[f64], eps: f64) {
    assert_eq!(got.len(), want.len(), "{got:?} vs {want:?}");
    for (g, w) in got.iter().zip(want) {
        cg_core::assert_close!(*g, *w, eps, "{got:?} vs {want:?}");
    }
}

#[test]
fn json_has_the_contract_keys_and_the_model_order() {
    let j = json(&["--from", "rgb", "--to", "hls", "--value", "0.8,0.2,0.4"]);
    for key in ["algorithm", "input", "steps", "result"] {
        assert!(j.get(key).is_some(), "missing {key}");
    }
    assert_eq!(j["algorithm"], "colour");
    // hls = [H°, L, S]
    assert_close(&value(&j), &[340.0, 0.5, 0.6], 1e-9);
    assert_eq!(
        j["result"]["components"],
        serde_json::json!(["H", "L", "S"])
    );
    assert_eq!(j["result"]["path"], serde_json::json!(["rgb", "hls"]));
    assert!(j["steps"].as_array().expect("steps").len() >= 8);
    // Machine-readable per-step keys.
    let l = j["steps"]
        .as_array()
        .expect("steps")
        .iter()
        .find(|s| s["quantity"] == "L")
        .expect("L step");
    assert_eq!(l["value"], 0.5);

    // hsv = [H°, S, V], hsi = [H°, S, I], cmyk = [C, M, Y, K].
    assert_close(
        &value(&json(&[
            "--from",
            "rgb",
            "--to",
            "hsv",
            "--value",
            "0.2,0.6,0.4",
        ])),
        &[150.0, 2.0 / 3.0, 0.6],
        1e-9,
    );
    let hsi = value(&json(&[
        "--from",
        "rgb",
        "--to",
        "hsi",
        "--value",
        "0.8,0.4,0.2",
    ]));
    assert_close(&hsi, &[19.106_605_350_869_1, 4.0 / 7.0, 1.4 / 3.0], 1e-9);
    assert_close(
        &value(&json(&[
            "--from",
            "rgb",
            "--to",
            "cmyk",
            "--value",
            "0.8,0.4,0.2",
        ])),
        &[0.0, 0.4, 0.6, 0.2],
        1e-12,
    );
    assert_close(
        &value(&json(&[
            "--from",
            "rgb",
            "--to",
            "cmyk",
            "--value",
            "0.8,0.4,0.2",
            "--cmyk",
            "normalised",
        ])),
        &[0.0, 0.5, 0.75, 0.2],
        1e-12,
    );
    assert_close(
        &value(&json(&[
            "--from",
            "cmyk",
            "--to",
            "rgb",
            "--value",
            "0,0.4,0.6,0.2",
        ])),
        &[0.8, 0.4, 0.2],
        1e-12,
    );
}

#[test]
fn chains_and_matrices() {
    let j = json(&["--from", "hls", "--to", "xyz", "--value", "30,0.5,0.6"]);
    assert_eq!(
        j["result"]["path"],
        serde_json::json!(["hls", "rgb", "xyz"])
    );
    // By hand: RGB (0.8, 0.5, 0.2); X = 0.49·0.8 + 0.31·0.5 + 0.2·0.2 = 0.587.
    assert_close(&value(&j)[..1], &[0.587], 1e-12);
    assert_eq!(j["result"]["matrix"]["name"], "cie-rgb");
    // White E in CIE RGB is R = G = B = 1.
    assert_close(
        &value(&json(&["--from", "xyz", "--to", "rgb", "--value", "1,1,1"])),
        &[1.0, 1.0, 1.0],
        1e-12,
    );
    // sRGB white is D65.
    let d65 = value(&json(&[
        "--from", "rgb", "--to", "xyz", "--value", "1,1,1", "--matrix", "srgb",
    ]));
    assert_close(
        &d65,
        &[0.3127 / 0.329, 1.0, (1.0 - 0.3127 - 0.329) / 0.329],
        1e-12,
    );
    // The pitfall matrix: E does not give (1, 1, 1).
    let p = json(&[
        "--from",
        "xyz",
        "--to",
        "rgb",
        "--value",
        "1,1,1",
        "--matrix",
        "2.3646,-0.875,-0.4681,-0.5028,1.3922,0.0867,0.0052,-0.0144,1.0092",
    ]);
    assert_close(&value(&p), &[1.0215, 0.9761, 1.0], 1e-12);
    let flags = p["result"]["flags"].as_array().expect("flags");
    assert!(
        flags.contains(&serde_json::json!("white_not_rgb_ones")),
        "{flags:?}"
    );
    // A matrix given as RGB → XYZ.
    let back = value(&json(&[
        "--from",
        "rgb",
        "--to",
        "xyz",
        "--value",
        "1,1,1",
        "--matrix",
        "0.49,0.31,0.2,0.17697,0.8124,0.01063,0,0.01,0.99",
        "--matrix-maps",
        "rgb-to-xyz",
    ]));
    assert_close(&back, &[1.0, 1.0, 1.0], 1e-12);
}

#[test]
fn out_of_gamut_is_flagged_refused_or_clipped() {
    let j = json(&[
        "--from",
        "xyy",
        "--to",
        "rgb",
        "--value",
        "0.0082,0.5384,0.323",
    ]);
    let v = value(&j);
    assert!(v[0] < -0.4, "{v:?}");
    assert_eq!(j["result"]["rgb_out_of_range"], true);
    let (code, _, err) = run(&[
        "trace",
        "color",
        "--from",
        "xyy",
        "--to",
        "hls",
        "--value",
        "0.0082,0.5384,0.323",
    ]);
    assert_eq!(code, 2);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("outside [0, 1]") && err.contains("HLS"),
        "{err}"
    );
    let c = json(&[
        "--from",
        "xyy",
        "--to",
        "hls",
        "--value",
        "0.0082,0.5384,0.323",
        "--clip",
    ]);
    assert_eq!(c["result"]["clipped"], true);
    // Grey: the hue is undefined, computed with 0.
    let g = json(&["--from", "rgb", "--to", "hsv", "--value", "0.5,0.5,0.5"]);
    assert_eq!(g["result"]["hue_undefined"], true);
    assert_close(&value(&g), &[0.0, 0.0, 0.5], 0.0);
}

#[test]
fn bad_input_is_one_line_and_exit_2() {
    let cases: &[(&[&str], &str)] = &[
        (&["--from", "lab", "--to", "rgb", "--value", "1,2,3"], "lab"),
        (
            &["--from", "rgb", "--to", "hls", "--value", "0.1,0.2"],
            "takes 3 values",
        ),
        (
            &["--from", "cmyk", "--to", "rgb", "--value", "0.1,0.2,0.3"],
            "takes 4 values",
        ),
        (
            &["--from", "rgb", "--to", "hls", "--value", "NaN,0.2,0.3"],
            "not a finite number",
        ),
        (
            &["--from", "rgb", "--to", "hls", "--value", "0.1,x,0.3"],
            "not a number",
        ),
        (
            &["--from", "rgb", "--to", "hls", "--value", "1.5,0.2,0.3"],
            "outside [0, 1]",
        ),
        (
            &["--from", "hls", "--to", "rgb", "--value", "360,0.5,0.5"],
            "outside [0°, 360°)",
        ),
        (
            &["--from", "xyz", "--to", "rgb", "--value", "-0.1,0.5,0.5"],
            "outside [0, ∞)",
        ),
        (
            &[
                "--from",
                "xyz",
                "--to",
                "rgb",
                "--value",
                "1,1,1",
                "--matrix",
                "1,2,3,2,4,6,0,1,1",
            ],
            "singular",
        ),
        (
            &[
                "--from", "xyz", "--to", "rgb", "--value", "1,1,1", "--matrix", "1,2,3",
            ],
            "nine",
        ),
        (
            &[
                "--from", "xyz", "--to", "rgb", "--value", "1,1,1", "--matrix", "adobe",
            ],
            "--matrix",
        ),
    ];
    for (args, needle) in cases {
        let mut all = vec!["trace", "color"];
        all.extend_from_slice(args);
        let (code, out, err) = run(&all);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}: {out}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("error"), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err} lacks {needle}");
    }
}

#[test]
fn text_output_in_both_languages() {
    let (code, out, _) = run(&[
        "trace",
        "color",
        "--from",
        "rgb",
        "--to",
        "hls",
        "--value",
        "0.8,0.2,0.4",
    ]);
    assert_eq!(code, 0);
    assert!(out.contains("(0.8 + 0.2)/2"), "{out}");
    assert!(out.contains("Hand computation"));
    let (code, out, _) = run(&[
        "trace",
        "colour",
        "--from",
        "rgb",
        "--to",
        "hls",
        "--value",
        "0.8,0.2,0.4",
        "--lang",
        "de",
    ]);
    assert_eq!(code, 0);
    assert!(
        out.contains("Rechnung von Hand") && out.contains("Farbmodell"),
        "{out}"
    );
}
