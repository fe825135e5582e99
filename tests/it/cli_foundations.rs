//! Contract of the foundations commands: `trace vector`, `plane`, `basis`, `snell`, `lens`,
//! `transform`, `normal-transform` and `scene-graph` — exit status, one-line errors in the
//! chosen language, JSON result fields and values.

use crate::common::{trace_cli as run, trace_refused as refused, trace_result as result};
use serde_json::Value;

fn nums(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not a list: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap_or(f64::NAN))
        .collect()
}

fn close(v: &Value, want: &[f64]) {
    let got = nums(v);
    assert_eq!(got.len(), want.len(), "{v}");
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() < 1e-9, "{v} vs {want:?}");
    }
}

fn rows(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().expect("rows").iter().map(nums).collect()
}

#[test]
fn vector_operations() {
    let r = |args: &[&str]| result(&[&["vector"], args].concat());
    assert_eq!(
        r(&["--op", "dot", "--u", "1,2,3", "--v", "4,-5,6"])["value"],
        12.0
    );
    close(
        &r(&["--op", "cross", "--u", "1,0,0", "--v", "0,1,0"])["value"],
        &[0.0, 0.0, 1.0],
    );
    // 2D: the cross product of (x, y, 0), only its z component.
    close(
        &r(&["--op", "cross", "--u", "3,0", "--v", "0,2"])["value"],
        &[0.0, 0.0, 6.0],
    );
    assert_eq!(
        r(&["--op", "angle", "--u", "1,0,0", "--v", "1,1,0"])["value"],
        45.0
    );
    assert_eq!(
        r(&["--op", "area", "--u", "1,2,0", "--v", "3,4,0"])["value"],
        2.0
    );
    assert_eq!(r(&["--op", "norm", "--u", "1,2,2"])["value"], 3.0);
    let n = r(&["--op", "normalize", "--u", "0,3,4"]);
    close(&n["value"], &[0.0, 0.6, 0.8]);
    assert_eq!(n["exact"][1], "3/5");
    close(
        &r(&["--op", "project", "--v", "3,4,0", "--n", "1,1,0"])["value"],
        &[3.5, 3.5, 0.0],
    );
    close(
        &r(&["--op", "reflect", "--v", "1,1,0", "--n", "0,2,0"])["value"],
        &[-1.0, 1.0, 0.0],
    );
    let dep = r(&[
        "--op",
        "independent",
        "--u",
        "1,0,1",
        "--v",
        "0,1,1",
        "--w",
        "1,1,2",
    ]);
    assert_eq!(dep["value"], false);
    assert_eq!(dep["determinant"], 0.0);
    close(&dep["combination"], &[1.0, 1.0, -1.0]);
    let ind = r(&[
        "--op",
        "independent",
        "--u",
        "1,0,0",
        "--v",
        "0,1,0",
        "--w",
        "0,0,2",
    ]);
    assert_eq!(ind["value"], true);
    assert_eq!(ind["determinant"], 2.0);
    assert!(ind["combination"].is_null());
    // Fractions are numbers of the one grammar.
    assert_eq!(
        r(&["--op", "dot", "--u", "1/2,0.5", "--v", "2,2"])["value"],
        2.0
    );
}

#[test]
fn plane_forms() {
    let p = result(&[
        "plane", "--point", "1,2,3", "--r1", "1,0,2", "--r2", "0,1,2",
    ]);
    close(&p["normal"], &[-2.0, -2.0, 1.0]);
    close(&p["unit_normal"], &[-2.0 / 3.0, -2.0 / 3.0, 1.0 / 3.0]);
    assert_eq!(p["d"], -1.0);
    close(&p["parametric"]["point"], &[1.0, 2.0, 3.0]);
    close(&p["parametric"]["r1"], &[1.0, 0.0, 2.0]);
    let q = result(&["plane", "--point", "0,0,3", "--normal", "0,0,2"]);
    close(&q["unit_normal"], &[0.0, 0.0, 1.0]);
    assert_eq!(q["d"], 3.0);
    let h = result(&["plane", "--normal", "0,0,2", "--d", "6"]);
    assert_eq!(h["d"], 3.0);
    close(&h["parametric"]["point"], &[0.0, 0.0, 3.0]);
    // The directions lie in the plane.
    for key in ["r1", "r2"] {
        let r = nums(&h["parametric"][key]);
        assert!(r[2].abs() < 1e-12, "{h}");
        assert!(r[0].abs() + r[1].abs() > 0.5, "{h}");
    }
}

#[test]
fn basis_matrix_and_the_pitfall() {
    let b = result(&["basis", "--from", "1,1;1,-1", "--to", "1,0;1,1"]);
    assert_eq!(rows(&b["matrix"]), vec![vec![0.0, 2.0], vec![1.0, -1.0]]);
    assert_eq!(rows(&b["inverse"]), vec![vec![0.5, 1.0], vec![0.5, 0.0]]);
    // The pitfall is in the trace: the inverse swaps the indices and is not the transpose.
    let (code, out, _) = run(&[
        "basis", "--from", "1,1;1,-1", "--to", "1,0;1,1", "--format", "json",
    ]);
    assert_eq!(code, 0);
    let t: Value = serde_json::from_str(&out).unwrap();
    let keys: Vec<&str> = t["steps"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|s| s["message"]["key"].as_str())
        .collect();
    assert!(keys.contains(&"basis.msg.pitfall"), "{keys:?}");
    let (_, de, _) = run(&[
        "basis", "--from", "1,1;1,-1", "--to", "1,0;1,1", "--lang", "de",
    ]);
    assert!(de.contains("Basiswechsel"), "{de}");
    // 3D.
    let b3 = result(&[
        "basis",
        "--from",
        "1,0,0;0,1,0;0,0,1",
        "--to",
        "1,1,0;0,1,1;1,0,1",
    ]);
    let m = rows(&b3["matrix"]);
    assert_eq!(m[0], vec![0.5, 0.5, -0.5]);
}

#[test]
fn snell_and_lens() {
    let s = result(&["snell", "--n1", "1", "--n2", "2", "--angle", "90"]);
    assert_eq!(s["angle"], 30.0);
    assert_eq!(s["total_internal_reflection"], false);
    assert!(s["critical_angle"].is_null());
    let t = result(&["snell", "--n1", "1.5", "--n2", "1", "--angle", "60"]);
    assert!(t["angle"].is_null());
    assert_eq!(t["total_internal_reflection"], true);
    let c = t["critical_angle"].as_f64().unwrap();
    assert!((c - (1.0f64 / 1.5).asin().to_degrees()).abs() < 1e-9);
    let u = result(&["snell", "--n1", "1.5", "--n2", "1", "--angle", "30"]);
    assert!((u["angle"].as_f64().unwrap() - 0.75f64.asin().to_degrees()).abs() < 1e-9);
    let l = result(&["lens", "--focal", "2", "--object", "3"]);
    assert_eq!(l["image"], 6.0);
    assert_eq!(l["magnification"], -2.0);
    let v = result(&["lens", "--focal", "4", "--object", "2"]);
    assert_eq!(v["image"], -4.0);
    assert_eq!(v["magnification"], 2.0);
    let f = result(&["lens", "--focal", "2", "--object", "2"]);
    assert!(f["image"].is_null() && f["magnification"].is_null());
}

#[test]
fn transform_products() {
    let t = result(&[
        "transform",
        "--ops",
        "T(2,0,0) Rz(90) S(2,2,2)",
        "--point",
        "1,0,0,1",
    ]);
    assert_eq!(
        rows(&t["matrix"]),
        vec![
            vec![0.0, -2.0, 0.0, 2.0],
            vec![2.0, 0.0, 0.0, 0.0],
            vec![0.0, 0.0, 2.0, 0.0],
            vec![0.0, 0.0, 0.0, 1.0]
        ]
    );
    assert_eq!(nums(&t["point"]), vec![2.0, 2.0, 0.0, 1.0]);
    // Exactly 0 and 1, not 6e-17.
    assert_eq!(t["matrix_exact"][0][0], "0");
    // W defaults to 1; W = 0 is a vector, which the translation does not move.
    assert_eq!(
        nums(
            &result(&[
                "transform",
                "--ops",
                "T(2,0,0) Rz(90) S(2,2,2)",
                "--point",
                "1,0,0"
            ])["point"]
        ),
        vec![2.0, 2.0, 0.0, 1.0]
    );
    assert_eq!(
        nums(
            &result(&[
                "transform",
                "--ops",
                "T(2,0,0) Rz(90) S(2,2,2)",
                "--point",
                "1,0,0,0"
            ])["point"]
        ),
        vec![0.0, 2.0, 0.0, 0.0]
    );
    // R about an axis through the origin: about (0,0,1) it is Rz.
    let r = result(&["transform", "--ops", "R(0,0,5,90)", "--point", "1,0,0"]);
    assert_eq!(nums(&r["point"]), vec![0.0, 1.0, 0.0, 1.0]);
    let cyc = result(&["transform", "--ops", "R(1,1,1,120)", "--point", "1,0,0"]);
    close(&cyc["point"], &[0.0, 1.0, 0.0, 1.0]);
    // Both readings are named in the steps.
    let (_, text, _) = run(&[
        "transform",
        "--ops",
        "T(2,0,0) Rz(90) S(2,2,2)",
        "--point",
        "1,0,0",
        "--format",
        "md",
    ]);
    assert!(
        text.contains("world coordinates") && text.contains("model"),
        "{text}"
    );
    let (_, de, _) = run(&[
        "transform",
        "--ops",
        "T(2,0,0) Rz(90) S(2,2,2)",
        "--point",
        "1,0,0",
        "--format",
        "md",
        "--lang",
        "de",
    ]);
    assert!(
        de.contains("Weltkoordinaten") && de.contains("Modellkoordinaten"),
        "{de}"
    );
}

#[test]
fn normal_transform_with_the_pitfall() {
    let n = result(&["normal-transform", "--ops", "S(2,1,1)", "--normal", "1,1,0"]);
    close(&n["normal"], &[0.5, 1.0, 0.0]);
    let len = (0.25f64 + 1.0).sqrt();
    close(&n["unit_normal"], &[0.5 / len, 1.0 / len, 0.0]);
    close(&n["wrong"], &[2.0, 1.0, 0.0]);
    let (_, md, _) = run(&[
        "normal-transform",
        "--ops",
        "S(2,1,1)",
        "--normal",
        "1,1,0",
        "--format",
        "md",
        "--lang",
        "de",
    ]);
    assert!(md.contains("Falle"), "{md}");
    // The translation does not act on normals.
    let t = result(&[
        "normal-transform",
        "--ops",
        "T(5,6,7) Rz(90)",
        "--normal",
        "1,0,0",
    ]);
    close(&t["normal"], &[0.0, 1.0, 0.0]);
}

#[test]
fn scene_graph_walks() {
    let t = result(&["scene-graph", "--scene", "table"]);
    let draws = t["draws"].as_array().unwrap();
    assert_eq!(draws.len(), 5);
    // The shared leg node: four paths, one per placement.
    let legs: Vec<&Value> = draws
        .iter()
        .filter(|d| d["path"].as_array().unwrap().iter().any(|n| n == "leg"))
        .collect();
    assert_eq!(legs.len(), 4);
    assert_eq!(t["shared"].as_array().unwrap().len(), 2, "{t}");
    // Leg 1: T(0,0,−5)·T(0.9,0,0.4)·T(0,0.5,0)·S(0.1,1,0.1).
    let ctm = rows(&legs[0]["ctm"]);
    let want = [0.9, 0.5, -4.6];
    for i in 0..3 {
        assert!((ctm[i][3] - want[i]).abs() < 1e-12, "{ctm:?}");
    }
    assert!((ctm[0][0] - 0.1).abs() < 1e-12);
    let arm = result(&["scene-graph", "--scene", "arm"]);
    assert_eq!(arm["draws"].as_array().unwrap().len(), 3);
    let bike = result(&["scene-graph", "--scene", "bicycle"]);
    let wheels = bike["draws"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|d| d["node"] == "disc")
        .count();
    assert_eq!(wheels, 2);
    // Push, multiply, draw and pop, with the stack in every step.
    let (_, out, _) = run(&["scene-graph", "--scene", "arm", "--format", "json"]);
    let j: Value = serde_json::from_str(&out).unwrap();
    let ops: Vec<&str> = j["table"]["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["cells"][0].as_str().unwrap())
        .collect();
    assert_eq!(
        ops.iter().filter(|o| **o == "push").count(),
        ops.iter().filter(|o| **o == "pop").count()
    );
    assert!(ops.contains(&"draw") && ops.contains(&"CTM·M"));
    assert!(
        j["steps"][0]["stack"]
            .as_array()
            .is_some_and(|s| s.len() == 2)
    );
}

#[test]
fn scene_graph_of_ones_own_and_the_stack_at_an_operation() {
    // scene → arm = T(2,0,0) → joint = Rz(90) → box; operation 5 draws the box with the stack
    // I, T(2,0,0), T(2,0,0)·Rz(90) (worked by hand).
    let graph = r#"{"root": 0, "nodes": [
        {"name": "scene", "kind": "group", "children": [1]},
        {"name": "arm", "kind": "transform", "ops": "T(2,0,0)", "children": [2]},
        {"name": "joint", "kind": "transform", "ops": "Rz(90)", "children": [3]},
        {"name": "box", "kind": "primitive", "shape": "cube"}]}"#;
    let r = result(&["scene-graph", "--graph", graph, "--at", "5"]);
    let stack = r["stack_at"].as_array().unwrap();
    assert_eq!(stack.len(), 3);
    assert_eq!(rows(&stack[1])[0], vec![1.0, 0.0, 0.0, 2.0]);
    let top = rows(&stack[2]);
    assert_eq!(top[0], vec![0.0, -1.0, 0.0, 2.0]);
    assert_eq!(top[1], vec![1.0, 0.0, 0.0, 0.0]);
    assert_eq!(
        r["draws"][0]["path"],
        serde_json::json!(["scene", "arm", "joint", "box"])
    );
    // Without --at there is no stack table.
    assert!(result(&["scene-graph", "--graph", graph])["stack_at"].is_null());
    refused(
        &["scene-graph", "--graph", graph, "--at", "8"],
        "operations 1 to 7, not 8",
    );
    refused(
        &["scene-graph", "--graph", graph, "--at", "0", "--lang", "de"],
        "Operationen 1 bis 7, nicht 0",
    );
    refused(
        &["scene-graph", "--graph", "{\"root\": 0"],
        "cannot read the graph",
    );
    refused(
        &["scene-graph", "--graph", r#"{"root": 3, "nodes": []}"#],
        "node 3 does not exist",
    );
    refused(
        &[
            "scene-graph",
            "--graph",
            r#"{"root": 0, "nodes": [{"name": "a", "kind": "transform", "ops": "Q(1)", "children": []}]}"#,
        ],
        "unknown transformation 'Q'",
    );
}

#[test]
fn degenerate_input_is_one_line_exit_2_in_either_language() {
    refused(
        &["vector", "--op", "normalize", "--u", "0,0,0"],
        "zero vector",
    );
    refused(
        &[
            "vector",
            "--op",
            "normalize",
            "--u",
            "0,0,0",
            "--lang",
            "de",
        ],
        "Nullvektor",
    );
    refused(
        &["vector", "--op", "angle", "--u", "0,0,0", "--v", "1,0,0"],
        "zero vector",
    );
    refused(
        &[
            "vector", "--op", "project", "--v", "1,2,3", "--n", "0,0,0", "--lang", "de",
        ],
        "Nullvektor",
    );
    refused(
        &["vector", "--op", "dot", "--u", "1,2,3"],
        "needs the vector v",
    );
    refused(
        &["vector", "--op", "dot", "--u", "1,2,3", "--v", "1,2"],
        "different dimensions",
    );
    refused(
        &["vector", "--op", "dot", "--u", "1,x,3", "--v", "1,2,3"],
        "not a number",
    );
    refused(&["vector", "--op", "spin", "--u", "1,2,3"], "spin");
    refused(
        &[
            "plane", "--point", "0,0,0", "--r1", "1,2,3", "--r2", "2,4,6",
        ],
        "parallel",
    );
    refused(
        &[
            "plane", "--point", "0,0,0", "--r1", "1,2,3", "--r2", "2,4,6", "--lang", "de",
        ],
        "parallel",
    );
    refused(&["plane", "--point", "0,0,0"], "--r1");
    refused(
        &["basis", "--from", "1,2;2,4", "--to", "1,0;0,1"],
        "linearly dependent",
    );
    refused(
        &[
            "basis", "--from", "1,2;2,4", "--to", "1,0;0,1", "--lang", "de",
        ],
        "linear abhängig",
    );
    refused(
        &["snell", "--n1", "0", "--n2", "1", "--angle", "30"],
        "positive",
    );
    refused(
        &[
            "snell", "--n1", "-1", "--n2", "1", "--angle", "30", "--lang", "de",
        ],
        "positiv",
    );
    refused(
        &["snell", "--n1", "1", "--n2", "1", "--angle", "100"],
        "90°",
    );
    refused(&["lens", "--focal", "0", "--object", "3"], "must not be 0");
    refused(
        &["lens", "--focal", "0", "--object", "3", "--lang", "de"],
        "Brennweite",
    );
    refused(
        &["transform", "--ops", "Q(1)", "--point", "1,2,3"],
        "unknown transformation 'Q'",
    );
    refused(
        &[
            "transform",
            "--ops",
            "Q(1)",
            "--point",
            "1,2,3",
            "--lang",
            "de",
        ],
        "unbekannte Transformation",
    );
    refused(
        &["transform", "--ops", "T(1,2", "--point", "1,2,3"],
        "cannot read",
    );
    refused(
        &["transform", "--ops", "T(1,2)", "--point", "1,2,3"],
        "takes 3 numbers",
    );
    refused(
        &["transform", "--ops", "", "--point", "1,2,3"],
        "no transformation",
    );
    refused(
        &["transform", "--ops", "Rz(90)", "--point", "1,2"],
        "components",
    );
    refused(
        &["normal-transform", "--ops", "S(0,1,1)", "--normal", "1,0,0"],
        "singular",
    );
    refused(
        &["scene-graph", "--scene", "house"],
        "the scenes are table, arm, bicycle",
    );
    refused(
        &["scene-graph", "--scene", "house", "--lang", "de"],
        "die Szenen sind table, arm, bicycle",
    );
}
