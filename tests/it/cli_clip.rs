//! Command-line contract of `trace clip-line`, `trace clip-polygon` and `trace clip-homogeneous`.
#![allow(clippy::unwrap_used)]

use crate::common::run_cli as run;
use serde_json::{Value, json};

fn json_of(args: &[&str]) -> Value {
    let mut all = vec!["trace"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--format", "json"]);
    let (code, out, err) = run(&all);
    assert_eq!(code, 0, "stderr: {err}");
    serde_json::from_str(&out).unwrap()
}

/// Exit status 2 and exactly one line on stderr containing `needle`.
fn fails(args: &[&str], needle: &str) {
    let mut all = vec!["trace"];
    all.extend_from_slice(args);
    let (code, out, err) = run(&all);
    assert_eq!(code, 2, "stdout: {out} stderr: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    assert!(err.contains(needle), "{err:?} should contain {needle:?}");
    assert!(out.is_empty());
}

fn close(v: &Value, expected: &[f64]) {
    let got: Vec<f64> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(got.len(), expected.len(), "{v}");
    for (g, e) in got.iter().zip(expected) {
        cg_core::assert_close!(*g, *e, 1e-12, "{v} vs {expected:?}");
    }
}

#[test]
fn clip_line_outcode_json() {
    let j = json_of(&[
        "clip-line",
        "--window",
        "-1,-1,1,1",
        "--from",
        "-2,-0.5",
        "--to",
        "2,1.5",
    ]);
    for key in ["algorithm", "input", "steps", "result"] {
        assert!(j.get(key).is_some(), "missing {key}");
    }
    assert_eq!(j["algorithm"], "clip-line");
    let r = &j["result"];
    assert_eq!(r["visible"], true);
    close(&r["from"], &[-1.0, 0.0]);
    close(&r["to"], &[1.0, 1.0]);
    let steps = j["steps"].as_array().unwrap();
    assert_eq!(steps[0]["oc1"], "1000");
    assert_eq!(steps[0]["oc2"], "0101");
    // The L test, its α and the new P1.
    assert_eq!(steps[1]["edge"], "L");
    assert_eq!(steps[1]["and"], "0000");
    assert_eq!(steps[1]["or"], "1101");
    assert_eq!(steps[1]["decision"], "clip_p1");
    assert_eq!(steps[2]["alpha"], 0.25);
    assert_eq!(steps[3]["new_oc"], "0000");
    close(&steps[3]["new_point"], &[-1.0, 0.0]);
    // R: α = 2/3, exact.
    assert_eq!(steps[5]["alpha_exact"], "2/3");
    assert_eq!(steps.last().unwrap()["status"], "accepted");
}

#[test]
fn clip_line_bits_and_default_window() {
    let j = json_of(&[
        "clip-line",
        "--from",
        "-2,-0.5",
        "--to",
        "2,1.5",
        "--bits",
        "tbrl",
    ]);
    assert_eq!(j["steps"][0]["oc1"], "0001");
    assert_eq!(j["steps"][0]["oc2"], "1010");
    assert_eq!(j["result"]["bits"], "tbrl");
    close(&j["input"]["window"], &[-1.0, -1.0, 1.0, 1.0]);
}

#[test]
fn clip_line_liang_barsky_json() {
    let j = json_of(&[
        "clip-line",
        "--window",
        "0,0,1,1",
        "--from",
        "-1,0.5",
        "--to",
        "2,0",
        "--method",
        "liang-barsky",
    ]);
    let r = &j["result"];
    assert_eq!(r["visible"], true);
    assert_eq!(r["from_exact"], json!(["0", "1/3"]));
    assert_eq!(r["to_exact"], json!(["1", "1/6"]));
    cg_core::assert_close!(r["alpha_in"].as_f64().unwrap(), 1.0 / 3.0, 1e-15);
    let steps = j["steps"].as_array().unwrap();
    let rows: Vec<&Value> = steps.iter().filter(|s| s.get("p").is_some()).collect();
    assert_eq!(rows.len(), 4);
    assert_eq!(rows[0]["edge"], "L");
    assert_eq!(rows[0]["p"], -3.0);
    assert_eq!(rows[0]["q"], -1.0);
    assert_eq!(rows[0]["kind"], "entering");
    assert_eq!(steps[0]["oc1"], "1000");
}

#[test]
fn clip_line_nothing_visible() {
    for method in ["outcode", "liang-barsky"] {
        let j = json_of(&[
            "clip-line",
            "--from",
            "-2,1.5",
            "--to",
            "2,1.5",
            "--method",
            method,
        ]);
        assert_eq!(j["result"]["visible"], false);
        assert_eq!(j["result"]["from"], Value::Null);
        assert_eq!(j["result"]["to"], Value::Null);
    }
    // Through a corner: one point, given twice.
    let j = json_of(&["clip-line", "--from", "-2,0", "--to", "0,-2"]);
    close(&j["result"]["from"], &[-1.0, -1.0]);
    close(&j["result"]["to"], &[-1.0, -1.0]);
}

#[test]
fn clip_line_bad_input() {
    fails(
        &[
            "clip-line",
            "--window",
            "1,0,1,2",
            "--from",
            "0,0",
            "--to",
            "1,1",
        ],
        "x_max (1) must be greater than x_min (1)",
    );
    fails(
        &["clip-line", "--from", "abc,0", "--to", "1,1"],
        "'abc' is not a number",
    );
    fails(
        &["clip-line", "--from", "0,0,0", "--to", "1,1"],
        "expected 2 comma-separated numbers",
    );
    fails(
        &["clip-line", "--from", "0,0", "--to", "1,1", "--bits", "xyz"],
        "xyz",
    );
}

#[test]
fn clip_line_text_and_german() {
    let (code, out, _) = run(&[
        "trace",
        "clip-line",
        "--from",
        "-2,-0.5",
        "--to",
        "2,1.5",
        "--lang",
        "de",
    ]);
    assert_eq!(code, 0);
    assert!(out.contains("Fensterkantenkoordinaten"));
    assert!(out.contains("Sichtbarer Teil: von (-1, 0) bis (1, 1)."));
}

#[test]
fn clip_polygon_window_json() {
    let j = json_of(&[
        "clip-polygon",
        "--window",
        "-1,-1,1,1",
        "--polygon",
        "-0.5,-0.5 2,0 0,2",
    ]);
    let poly = j["result"]["polygon"].as_array().unwrap();
    let expected = [[-0.2, 1.0], [-0.5, -0.5], [1.0, -0.2], [1.0, 1.0]];
    assert_eq!(poly.len(), 4);
    for (p, e) in poly.iter().zip(&expected) {
        close(p, e);
    }
    assert_eq!(j["result"]["area_exact"], "9/5");
    let steps = j["steps"].as_array().unwrap();
    let cases: Vec<&str> = steps
        .iter()
        .filter(|s| s["edge"] == "R" && s.get("case").is_some())
        .map(|s| s["case"].as_str().unwrap())
        .collect();
    assert_eq!(cases, ["in_in", "in_out", "out_in"]);
    let r_out = steps
        .iter()
        .find(|s| s["edge"] == "R" && s.get("output").is_some())
        .unwrap();
    assert_eq!(r_out["output"].as_array().unwrap().len(), 4);
}

#[test]
fn clip_polygon_empty_and_convex() {
    let j = json_of(&["clip-polygon", "--polygon", "2,2 3,2 3,3"]);
    assert_eq!(j["result"]["polygon"], json!([]));
    let j = json_of(&[
        "clip-polygon",
        "--polygon",
        "0,0 4,0 4,4 0,4",
        "--clip-polygon",
        "-1,3 5,3 1,-1",
    ]);
    assert_eq!(j["result"]["orientation"], "clockwise");
    assert_eq!(j["result"]["area"], 9.75);
    assert_eq!(j["result"]["polygon"].as_array().unwrap().len(), 6);
}

#[test]
fn clip_polygon_bad_input() {
    fails(
        &["clip-polygon", "--polygon", "0,0 1,0"],
        "the polygon needs at least three vertices, got 2",
    );
    fails(
        &[
            "clip-polygon",
            "--polygon",
            "0,0 1,0 0,1",
            "--clip-polygon",
            "0,0 2,0 1,0.5 2,2 0,2",
        ],
        "not convex",
    );
    fails(
        &[
            "clip-polygon",
            "--polygon",
            "0,0 1,0 0,1",
            "--clip-polygon",
            "0,0 1,1 2,2",
        ],
        "area 0",
    );
    fails(
        &[
            "clip-polygon",
            "--polygon",
            "0,0 1,0 0,1",
            "--window",
            "0,0,1,1",
            "--clip-polygon",
            "0,0 1,0 0,1",
        ],
        "cannot be used with",
    );
    fails(
        &["clip-polygon", "--polygon", "0,0 1,x 0,1"],
        "vertex 2: 'x' is not a number",
    );
    fails(
        &[
            "clip-polygon",
            "--polygon",
            "0,0 1,0 0,1",
            "--window",
            "0,2,1,1",
        ],
        "y_max (1) must be greater than y_min (2)",
    );
}

#[test]
fn clip_homogeneous_triangle_json() {
    let j = json_of(&["clip-homogeneous", "--triangle", "0,0,0,1 3,0,1,2 0,3,1,2"]);
    let r = &j["result"];
    assert_eq!(r["primitive"], "triangle");
    assert_eq!(r["visible"], true);
    let clip = r["clip"].as_array().unwrap();
    let ndc = r["ndc"].as_array().unwrap();
    assert_eq!(clip.len(), 5);
    close(&clip[0], &[0.0, 1.5, 0.5, 1.5]);
    close(&ndc[0], &[0.0, 1.0, 1.0 / 3.0]);
    close(&ndc[3], &[1.0, 0.5, 0.5]);
    assert_eq!(r["ndc_exact"][0], json!(["0", "1", "1/3"]));
    let steps = j["steps"].as_array().unwrap();
    assert_eq!(steps[1]["oc"], "010000");
    assert_eq!(steps[2]["oc"], "000100");
    assert_eq!(steps[1]["wec"].as_array().unwrap().len(), 6);
}

#[test]
fn clip_homogeneous_segment_and_point() {
    let j = json_of(&["clip-homogeneous", "--segment", "0.5,0,0,1 0.5,0,0,-1"]);
    let r = &j["result"];
    assert_eq!(r["visible"], true);
    close(&r["clip"][1], &[0.5, 0.0, 0.0, 0.5]);
    close(&r["ndc"][1], &[1.0, 0.0, 0.0]);
    assert_eq!(r["alpha_out"], 0.25);
    let j = json_of(&[
        "clip-homogeneous",
        "--point",
        "0.5,-0.5,0.5,-1",
        "--bits",
        "tbrl",
    ]);
    assert_eq!(j["result"]["inside"], false);
    assert_eq!(j["result"]["clip"], json!([]));
    assert_eq!(j["steps"][0]["oc"], "111111");
}

#[test]
fn clip_homogeneous_bad_input() {
    fails(
        &["clip-homogeneous", "--triangle", "0,0,0,1 1,0,0,1"],
        "--triangle needs exactly 3 vertices",
    );
    fails(
        &["clip-homogeneous", "--segment", "0,0,1 1,0,0,1"],
        "vertex 1: expected 4 comma-separated numbers, got 3",
    );
    fails(
        &["clip-homogeneous", "--point", "0,0,0,0"],
        "no point in homogeneous coordinates",
    );
    fails(&["clip-homogeneous"], "--triangle");
}

/// Typed with full double precision (17 significant digits), a 9-vertex polygon clips against
/// such a window: exact, never refused, long fractions shown rounded with ≈ and exact in the
/// JSON.
#[test]
fn clip_polygon_seventeen_digits() {
    let polygon = "-0.73412095361208791,0.12873451920034817 \
                   0.51098234765012394,-0.92817364501928374 \
                   1.2839471029384756,0.33910283746501928 \
                   0.61029384756102938,0.87162534987162534 \
                   1.1928374650192837,1.4019283746501928 \
                   -0.19283746501928374,1.2309182736450192 \
                   -1.3019283746501928,0.76192837465019283 \
                   -0.58192837465019283,0.40192837465019283 \
                   -1.1029384756102938,-0.61928374650192837";
    let window = "-0.81726354019283746,-0.51928374650192837,0.91827364501928374,1.0192837465019283";
    let args = ["clip-polygon", "--polygon", polygon, "--window", window];
    let j = json_of(&args);
    assert!(!j["result"]["polygon"].as_array().unwrap().is_empty());
    let exact = j["result"]["area_exact"].as_str().unwrap();
    assert!(
        exact.len() > 40,
        "the exact area is a long fraction: {exact}"
    );
    let text = j.to_string();
    assert!(
        text.contains("\"den\":\""),
        "long fractions are exact in the JSON"
    );
    let mut all = vec!["trace"];
    all.extend_from_slice(&args);
    let (code, out, err) = run(&all);
    assert_eq!(code, 0, "stderr: {err}");
    assert!(out.contains('≈'), "long fractions are shown rounded: {out}");
    assert!(!out.contains("too large"), "{out}");
}
