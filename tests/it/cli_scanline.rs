//! The command-line contract of `cg-workbench trace scanline`.

use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cg-workbench"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn json(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["trace", "scanline", "--format", "json"];
    all.extend_from_slice(args);
    let out = run(&all);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

fn fails_with_one_line(args: &[&str], needle: &str) {
    let mut all = vec!["trace", "scanline"];
    all.extend_from_slice(args);
    let out = run(&all);
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    assert!(out.stdout.is_empty());
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains(needle), "{err}");
}

#[test]
fn exam_polygon_json_contract() {
    let j = json(&["--polygon", "2,1 8,1 11,5 6,3 3,7"]);
    assert_eq!(j["algorithm"], "scanline");
    for key in ["algorithm", "input", "steps", "result"] {
        assert!(j.get(key).is_some(), "{key}");
    }
    let r = &j["result"];
    let pixels: Vec<[i64; 2]> = serde_json::from_value(r["pixels"].clone()).unwrap();
    assert_eq!(pixels.len(), 27);
    assert_eq!(pixels[0], [2, 1]);
    assert_eq!(pixels[26], [3, 6]);
    let mut sorted = pixels.clone();
    sorted.sort_by_key(|p| (p[1], p[0]));
    assert_eq!(pixels, sorted, "sorted by y, then x");
    // The ET: edge 1 is horizontal and dropped.
    let et = r["edge_table"].as_array().unwrap();
    let ids: Vec<i64> = et.iter().map(|e| e["id"].as_i64().unwrap()).collect();
    assert_eq!(ids, [5, 2, 4, 3]);
    assert_eq!(
        et[2],
        serde_json::json!({"id": 4, "x": 6, "k": 0, "ymin": 3, "ymax": 7, "dx": -1, "rx": 1, "dy": 4})
    );
    assert_eq!(r["dropped_edges"][0]["id"], 1);
    // One step per scanline, y = 1 … 7.
    let steps = j["steps"].as_array().unwrap();
    let ys: Vec<i64> = steps.iter().map(|s| s["y"].as_i64().unwrap()).collect();
    assert_eq!(ys, (1..=7).collect::<Vec<_>>());
    let s4 = &steps[3];
    let aet: Vec<(i64, i64, i64, f64, i64)> = s4["aet"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| {
            (
                a["id"].as_i64().unwrap(),
                a["x"].as_i64().unwrap(),
                a["k"].as_i64().unwrap(),
                a["sx"].as_f64().unwrap(),
                a["px"].as_i64().unwrap(),
            )
        })
        .collect();
    assert_eq!(
        aet,
        [
            (5, 2, 3, 2.5, 3),
            (4, 5, 1, 5.25, 5),
            (3, 8, 1, 8.5, 9),
            (2, 10, 1, 10.25, 10)
        ]
    );
    assert_eq!(s4["spans"], serde_json::json!([[3, 5], [9, 10]]));
    // The spans of all steps are exactly the pixels.
    let from_spans: Vec<[i64; 2]> = steps
        .iter()
        .flat_map(|s| {
            let y = s["y"].as_i64().unwrap();
            s["spans"]
                .as_array()
                .unwrap()
                .iter()
                .flat_map(move |sp| {
                    let (a, b) = (sp[0].as_i64().unwrap(), sp[1].as_i64().unwrap());
                    (a..=b).map(move |x| [x, y])
                })
                .collect::<Vec<_>>()
        })
        .collect();
    assert_eq!(from_spans, pixels);
}

#[test]
fn rules_and_teaching_mode() {
    let quad = "6,1 16,6 11,11 1,6";
    let row6 = |j: &serde_json::Value| j["steps"][5]["spans"].clone();
    let half = json(&["--polygon", quad]);
    assert_eq!(half["steps"][5]["y"], 6);
    assert_eq!(row6(&half), serde_json::json!([[1, 15]]));
    let closed = json(&["--polygon", quad, "--rule", "closed"]);
    assert_eq!(row6(&closed), serde_json::json!([[1, 16]]));
    assert_eq!(closed["result"]["rule"], "closed");
    let wrong = json(&[
        "--polygon",
        quad,
        "--rule",
        "closed",
        "--remove-after-drawing",
    ]);
    assert_eq!(row6(&wrong), serde_json::json!([[1, 1], [16, 16]]));
    assert_eq!(
        wrong["result"]["wrong_scanlines"],
        serde_json::json!([{"y": 6, "missing": [[2, 15]], "extra": []}])
    );
    // Negative coordinates and the other formats.
    let neg = json(&["--polygon", "-3,-2 4,-2 0,3"]);
    assert_eq!(neg["result"]["pixels"][0], serde_json::json!([-3, -2]));
    for format in ["text", "md", "csv", "tex"] {
        let out = run(&["trace", "scanline", "--polygon", quad, "--format", format]);
        assert!(out.status.success(), "{format}");
        assert!(String::from_utf8_lossy(&out.stdout).contains("16"));
    }
    let de = run(&["trace", "scanline", "--polygon", quad, "--lang", "de"]);
    assert!(String::from_utf8_lossy(&de.stdout).contains("Kantentabelle"));
}

#[test]
fn gouraud_colours() {
    let j = json(&["--polygon", "0,0 8,0 4,8", "--colours", "0,0,0 0,0,0 1,1,1"]);
    assert_eq!(
        j["steps"][2]["aet"][0]["colour"],
        serde_json::json!([0.25, 0.25, 0.25])
    );
}

#[test]
fn bad_input_is_one_line_and_exit_2() {
    fails_with_one_line(&["--polygon", "1,1 5,5"], "at least 3 vertices");
    fails_with_one_line(
        &["--polygon", "1,1 5.5,5 3,7"],
        "vertex 2: coordinate '5.5' is not an integer",
    );
    fails_with_one_line(&["--polygon", "1,1 5;5 3"], "not of the form X,Y");
    fails_with_one_line(&["--polygon", "1,1 a,5 3,7"], "vertex 2");
    fails_with_one_line(&["--polygon", ""], "at least 3 vertices");
    fails_with_one_line(&["--polygon", "0,0 1,0 0,5000000"], "outside the range");
    fails_with_one_line(&["--polygon", "0,0 4,0 0,4", "--rule", "open"], "open");
    fails_with_one_line(
        &["--polygon", "0,0 4,0 0,4", "--colours", "1,0,0 0,1,0"],
        "2 colours given for 3 vertices",
    );
    fails_with_one_line(&[], "--polygon");
}
