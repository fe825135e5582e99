//! Contract of the ray-tracing commands: `trace point-in-polygon`, `slab`, `intersect`,
//! `octree`, `ray-tree`, `render --method raytrace` and `bench --method raytrace`.

#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use crate::common::{run_cli as run, trace_refused as refused, trace_result as result};
use serde_json::Value;

#[test]
fn point_in_polygon_contract() {
    let r = result(&[
        "point-in-polygon",
        "--polygon",
        "0,0,0 4,-2,0 3,0,0 4,2,0",
        "--point",
        "1,0,0",
    ]);
    assert_eq!(r["inside"], true);
    assert_eq!(r["crossings"], 1);
    assert_eq!(r["dropped_axis"], "z");
    let r = result(&[
        "point-in-polygon",
        "--polygon",
        "0,0,0 0,4,0 0,0,4",
        "--point",
        "0,3,3",
    ]);
    assert_eq!(
        (r["inside"].clone(), r["dropped_axis"].clone()),
        (Value::Bool(false), Value::from("x"))
    );
    refused(
        &[
            "point-in-polygon",
            "--polygon",
            "0,0,0 1,1,1",
            "--point",
            "0,0,0",
        ],
        "at least 3",
    );
    refused(
        &[
            "point-in-polygon",
            "--polygon",
            "0,0,0 1,1,1 2,2,2",
            "--point",
            "0,0,0",
            "--lang",
            "de",
        ],
        "Flächeninhalt 0",
    );
}

#[test]
fn slab_contract() {
    let r = result(&[
        "slab",
        "--box",
        "1,1,1,3,3,3",
        "--origin",
        "0,0,2",
        "--direction",
        "1,2,0",
    ]);
    assert_eq!(r["hit"], true);
    assert_eq!(r["alpha_min"], 1.0);
    assert_eq!(r["alpha_max"], 1.5);
    let r = result(&[
        "slab",
        "--box",
        "1,1,1,3,3,3",
        "--origin",
        "0,0,2",
        "--direction",
        "1,4,0",
    ]);
    assert_eq!(r["hit"], false);
    let r = result(&[
        "slab",
        "--box",
        "1,1,1,3,3,3",
        "--origin",
        "0,0,2",
        "--direction",
        "1,4,0",
        "--pitfall",
    ]);
    assert_eq!(
        (r["hit"].clone(), r["correct_hit"].clone()),
        (Value::Bool(true), Value::Bool(false))
    );
    refused(
        &[
            "slab",
            "--box",
            "3,1,1,1,3,3",
            "--origin",
            "0,0,0",
            "--direction",
            "1,0,0",
        ],
        "box is empty",
    );
    refused(
        &[
            "slab",
            "--box",
            "1,1,1,3,3,3",
            "--origin",
            "0,0,0",
            "--direction",
            "0,0,0",
            "--lang",
            "de",
        ],
        "Nullvektor",
    );
}

#[test]
fn intersect_contract() {
    let r = result(&[
        "intersect",
        "--origin",
        "0,0,0",
        "--direction",
        "0,0,-1",
        "--sphere",
        "0,0,-5,3",
    ]);
    assert_eq!(r["alphas"], serde_json::json!([2.0, 8.0]));
    assert_eq!(r["hit"], 2.0);
    assert_eq!(r["point"], serde_json::json!([0.0, 0.0, -2.0]));
    let r = result(&[
        "intersect",
        "--origin",
        "0,0,-5",
        "--direction",
        "0,0,-1",
        "--sphere",
        "0,0,-5,3",
    ]);
    assert_eq!(r["alphas"], serde_json::json!([-3.0, 3.0]));
    assert_eq!(r["hit"], 3.0);
    let r = result(&[
        "intersect",
        "--origin",
        "0,1,0",
        "--direction",
        "1,-1,0",
        "--plane",
        "0,0,0,0,1,0",
    ]);
    assert_eq!(r["hit"], 1.0);
    let r = result(&[
        "intersect",
        "--origin",
        "1,1,5",
        "--direction",
        "0,0,-1",
        "--triangle",
        "0,0,0 4,0,0 0,4,0",
    ]);
    assert_eq!(r["hit"], 5.0);
    let r = result(&[
        "intersect",
        "--origin",
        "5,5,5",
        "--direction",
        "0,0,-1",
        "--triangle",
        "0,0,0 4,0,0 0,4,0",
    ]);
    assert_eq!(r["hit"], Value::Null);
    refused(
        &[
            "intersect",
            "--origin",
            "0,0,0",
            "--direction",
            "0,0,0",
            "--sphere",
            "0,0,-5,3",
        ],
        "zero vector",
    );
}

#[test]
fn octree_contract() {
    let r = result(&[
        "octree",
        "--scene",
        "icosphere",
        "--origin",
        "0,0,5",
        "--direction",
        "0,0,-1",
    ]);
    assert_eq!(r["hit"], r["hit_brute_force"]);
    assert!(r["tests"].as_u64().unwrap() < r["tests_brute_force"].as_u64().unwrap());
    assert!(r["cells_visited"].as_u64().unwrap() >= 1);
    refused(
        &[
            "octree",
            "--scene",
            "icosphere",
            "--origin",
            "0,0,5",
            "--direction",
            "0,0,0",
        ],
        "zero vector",
    );
}

#[test]
fn ray_tree_contract() {
    let r = result(&[
        "ray-tree",
        "--node",
        "=1/2,1/2,1/4",
        "--node",
        "r=2/5,1/2,0",
        "--node",
        "t=3/5,0,0",
        "--background",
        "1/10",
    ]);
    assert_eq!(r["intensity_exact"], "7/8");
    refused(&["ray-tree", "--node", "rr=1,0,0"], "parent");
}

#[test]
fn render_and_bench_raytrace() {
    let dir = tempfile_dir();
    let png = dir.join("rt.png");
    let p = png.to_str().unwrap();
    for extra in [
        &["--shading", "unlit"][..],
        &["--shadows", "--samples", "2", "--seed", "3"][..],
    ] {
        let mut a = vec![
            "render",
            "--scene",
            "icosphere",
            "--width",
            "40",
            "--height",
            "30",
            "--method",
            "raytrace",
            "-o",
            p,
        ];
        a.extend(extra);
        let (code, _, err) = run(&a);
        assert_eq!(code, 0, "{err}");
    }
    let (code, _, err) = run(&[
        "render", "--scene", "spheres", "--width", "40", "--height", "30", "--method", "raytrace",
        "--depth", "3", "-o", p,
    ]);
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = run(&[
        "render",
        "--scene",
        "cube",
        "--width",
        "8",
        "--height",
        "8",
        "--method",
        "raytrace",
        "--samples",
        "0",
        "-o",
        p,
    ]);
    assert_eq!((code, err.trim_end().lines().count()), (2, 1), "{err}");
    let (code, out, err) = run(&[
        "bench",
        "--method",
        "raytrace",
        "--shadows",
        "--width",
        "64",
        "--height",
        "48",
        "--frames",
        "2",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let j: Value = serde_json::from_str(&out).unwrap();
    for k in [
        "p50_ms",
        "min_ms",
        "rays_per_frame",
        "hits",
        "mrays_per_s",
        "threads",
        "accel",
    ] {
        assert!(!j[k].is_null(), "{k} missing: {out}");
    }
    assert_eq!(
        j["rays_per_frame"].as_u64().unwrap(),
        64 * 48 + j["hits"].as_u64().unwrap()
    );
}

fn tempfile_dir() -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("cg-rt-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}
