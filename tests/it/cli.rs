//! Command-line contract of `cg-workbench trace bresenham|wtv` and `trace --load`.

use crate::common::run_cli as run;

fn json(args: &[&str]) -> serde_json::Value {
    let mut all = args.to_vec();
    all.extend(["--format", "json"]);
    let (code, out, err) = run(&all);
    assert_eq!(code, 0, "stderr: {err}");
    serde_json::from_str(&out).expect("valid JSON")
}

fn assert_one_line_error(args: &[&str], needle: &str) {
    let (code, out, err) = run(args);
    assert_eq!(code, 2, "exit status for {args:?}; stderr: {err}");
    assert!(out.is_empty(), "nothing on stdout: {out}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    assert!(err.contains(needle), "'{needle}' in: {err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn bresenham_json_contract() {
    let v = json(&["trace", "bresenham", "--from", "0,0", "--to", "8,3"]);
    for key in ["algorithm", "input", "steps", "result"] {
        assert!(v.get(key).is_some(), "top-level key {key}");
    }
    assert_eq!(v["algorithm"], "bresenham");
    assert!(v["steps"].is_array());
    assert_eq!(
        v["result"]["pixels"],
        serde_json::json!([
            [0, 0],
            [1, 0],
            [2, 1],
            [3, 1],
            [4, 2],
            [5, 2],
            [6, 2],
            [7, 3],
            [8, 3]
        ])
    );
    let e = json(&[
        "trace",
        "bresenham",
        "--from",
        "0,0",
        "--to",
        "8,3",
        "--ties",
        "e",
    ]);
    assert_eq!(e["result"]["pixels"][4], serde_json::json!([4, 1]));
}

#[test]
fn bresenham_pixels_run_from_start_to_end() {
    let v = json(&["trace", "bresenham", "--from", "3,9", "--to", "1,0"]);
    let px = v["result"]["pixels"].as_array().expect("array");
    assert_eq!(px.first(), Some(&serde_json::json!([3, 9])));
    assert_eq!(px.last(), Some(&serde_json::json!([1, 0])));
    assert_eq!(px.len(), 10);
    let back = json(&["trace", "bresenham", "--from", "1,0", "--to", "3,9"]);
    let mut rev: Vec<_> = back["result"]["pixels"].as_array().expect("array").clone();
    rev.reverse();
    assert_eq!(&rev, px, "a reversed line gives the same pixels");
}

#[test]
fn bresenham_bad_input() {
    assert_one_line_error(
        &["trace", "bresenham", "--from", "0,0", "--to", "8,3.5"],
        "not an integer",
    );
    assert_one_line_error(
        &["trace", "bresenham", "--from", "0", "--to", "8,3"],
        "expected 2",
    );
    assert_one_line_error(
        &["trace", "bresenham", "--from", "a,b", "--to", "8,3"],
        "not an integer",
    );
    assert_one_line_error(&["trace", "bresenham", "--from", "0,0"], "--to");
    assert_one_line_error(
        &["trace", "bresenham", "--from", "0,0", "--to", "9999999,0"],
        "outside",
    );
    assert_one_line_error(
        &[
            "trace",
            "bresenham",
            "--from",
            "0,0",
            "--to",
            "1,1",
            "--ties",
            "x",
        ],
        "--ties",
    );
}

#[test]
fn wtv_json_contract() {
    let v = json(&[
        "trace",
        "wtv",
        "--window",
        "-1,-1,3,2",
        "--viewport",
        "0,0,400,300",
        "--point",
        "2,1.5",
        "--point",
        "0,0",
    ]);
    assert_eq!(v["algorithm"], "wtv");
    assert_eq!(
        v["result"]["points"],
        serde_json::json!([[300.0, 250.0], [100.0, 100.0]])
    );
    assert_eq!(
        v["result"]["matrix"][0],
        serde_json::json!([100.0, 0.0, 100.0])
    );
    let down = json(&[
        "trace",
        "wtv",
        "--window",
        "0,0,4,3",
        "--viewport",
        "0,0,800,600",
        "--point",
        "0,3",
        "--y-axis",
        "down",
    ]);
    assert_eq!(down["result"]["points"], serde_json::json!([[0.0, 0.0]]));
    let lb = json(&[
        "trace",
        "wtv",
        "--window",
        "0,0,3,3",
        "--viewport",
        "0,0,1,2",
        "--point",
        "1,1",
        "--letterbox",
    ]);
    assert_eq!(
        lb["result"]["points_exact"],
        serde_json::json!([["1/3", "5/6"]])
    );
}

#[test]
fn wtv_bad_input() {
    assert_one_line_error(
        &[
            "trace",
            "wtv",
            "--window",
            "0,0,0,1",
            "--viewport",
            "0,0,1,1",
            "--point",
            "0,0",
        ],
        "x_max",
    );
    assert_one_line_error(
        &[
            "trace",
            "wtv",
            "--window",
            "0,0,1,1",
            "--viewport",
            "0,0,1,1",
            "--point",
            "NaN,0",
        ],
        "'NaN' is not a finite number",
    );
    assert_one_line_error(
        &["trace", "wtv", "--window", "0,0,1", "--viewport", "0,0,1,1"],
        "expected 4",
    );
    assert_one_line_error(
        &[
            "trace",
            "wtv",
            "--window",
            "0,0,1,1",
            "--viewport",
            "0,5,1,1",
        ],
        "viewport",
    );
}

#[test]
fn every_format_and_language() {
    let base = ["trace", "bresenham", "--from", "0,0", "--to", "4,2"];
    let text = |fmt: &str, lang: &str| {
        let mut a = base.to_vec();
        a.extend(["--format", fmt, "--lang", lang]);
        let (code, out, err) = run(&a);
        assert_eq!(code, 0, "{err}");
        out
    };
    assert!(text("text", "en").contains("Trace table"));
    assert!(text("text", "de").contains("Tabelle"));
    assert!(text("md", "de").contains("| i | x | y | M | d | Wahl | Schritt | d neu |"));
    assert!(text("csv", "en").starts_with("i,x,y,m,d,decision,move,d_next\n0,0,0,"));
    let tex = text("tex", "en");
    assert!(
        tex.contains("\\toprule") && tex.contains("\\bottomrule"),
        "{tex}"
    );
}

#[test]
fn load_prints_again_in_any_format() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("t.json");
    let p = path.to_str().expect("utf8 path");
    let (code, _, err) = run(&[
        "trace",
        "bresenham",
        "--from",
        "0,0",
        "--to",
        "8,3",
        "--format",
        "json",
        "-o",
        p,
    ]);
    assert_eq!(code, 0, "{err}");
    let (code, md, err) = run(&["trace", "--load", p, "--format", "md"]);
    assert_eq!(code, 0, "{err}");
    let (_, direct, _) = run(&[
        "trace",
        "bresenham",
        "--from",
        "0,0",
        "--to",
        "8,3",
        "--format",
        "md",
    ]);
    assert_eq!(md, direct);
    let (code, again, _) = run(&["trace", "--load", p, "--format", "json"]);
    assert_eq!(code, 0);
    assert_eq!(
        again.trim_end(),
        std::fs::read_to_string(&path).expect("file").trim_end()
    );
    std::fs::write(&path, "{\"schema_version\": 1}").expect("write");
    assert_one_line_error(&["trace", "--load", p], "not a trace file");
    assert_one_line_error(&["trace", "--load", "/nonexistent/x.json"], "cannot read");
}

#[test]
fn painter_option_is_checked_and_documented() {
    let (code, out, err) = run(&["--painter", "vulkan"]);
    assert_eq!(code, 2, "{out}{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(
        err.contains("--painter") && err.contains("glow, wgpu"),
        "{err}"
    );
    let (code, help, _) = run(&["--help"]);
    assert_eq!(code, 0);
    assert!(help.contains("--painter <PAINTER>"), "{help}");
}
