//! The clipping core against shapely (GEOS): reference vectors from `scripts/clip_reference.py`.
#![allow(clippy::unwrap_used)]

use cg_core::Rational;
use cg_core::clip::{
    BitOrder, ClipRegion, LineClipInput, LineMethod, Point, PolygonClipInput, clip_line,
    clip_polygon,
};
use serde_json::Value;

fn data() -> Value {
    let text = include_str!("data/clip_reference.json");
    serde_json::from_str(text).unwrap()
}

fn r(v: &Value) -> Rational {
    Rational::parse(v.as_str().unwrap()).unwrap()
}

fn point(v: &Value) -> Point {
    [r(&v[0]), r(&v[1])]
}

fn f(v: &Value) -> [f64; 2] {
    [v[0].as_f64().unwrap(), v[1].as_f64().unwrap()]
}

fn near(a: [f64; 2], b: [f64; 2]) -> bool {
    cg_core::approx::all_close(&a, &b, 1e-9)
}

#[test]
fn line_clipping_matches_shapely() {
    let d = data();
    let cases = d["lines"].as_array().unwrap();
    assert!(cases.len() >= 1500);
    let (mut visible, mut points) = (0, 0);
    for (i, c) in cases.iter().enumerate() {
        let w = c["window"].as_array().unwrap();
        let input = LineClipInput {
            window: [r(&w[0]), r(&w[1]), r(&w[2]), r(&w[3])],
            from: point(&c["from"]),
            to: point(&c["to"]),
            method: LineMethod::Outcode,
            bits: BitOrder::Lrbt,
        };
        let oc = clip_line(&input).unwrap();
        let lb = clip_line(&LineClipInput {
            method: LineMethod::LiangBarsky,
            ..input
        })
        .unwrap();
        // Both algorithms agree exactly.
        assert_eq!(oc.visible, lb.visible, "case {i}: {c}");
        let expected = c["visible"].as_bool().unwrap();
        assert_eq!(oc.visible.is_some(), expected, "case {i}: {c}");
        if let Some([a, b]) = oc.visible {
            visible += 1;
            let (a, b) = (
                [a[0].to_f64(), a[1].to_f64()],
                [b[0].to_f64(), b[1].to_f64()],
            );
            let (e0, e1) = (f(&c["points"][0]), f(&c["points"][1]));
            assert!(
                (near(a, e0) && near(b, e1)) || (near(a, e1) && near(b, e0)),
                "case {i}: ours {a:?} {b:?}, shapely {e0:?} {e1:?}: {c}"
            );
            if near(e0, e1) {
                points += 1;
            }
        }
    }
    // The set holds both kinds and the single-point (corner) cases.
    assert!(visible > 500 && cases.len() - visible > 500, "{visible}");
    assert!(points > 20, "{points}");
}

/// Removes repeated and collinear vertices, orients counter-clockwise and starts at the
/// lexicographically smallest vertex.
fn canonical(ring: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut v: Vec<[f64; 2]> = ring.to_vec();
    loop {
        let n = v.len();
        if n < 3 {
            return v;
        }
        let mut removed = false;
        for i in 0..n {
            let (a, b, c) = (v[(i + n - 1) % n], v[i], v[(i + 1) % n]);
            let cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
            if near(a, b) || cross.abs() < 1e-12 {
                v.remove(i);
                removed = true;
                break;
            }
        }
        if !removed {
            break;
        }
    }
    let area: f64 = (0..v.len())
        .map(|i| {
            let (a, b) = (v[i], v[(i + 1) % v.len()]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum();
    if area < 0.0 {
        v.reverse();
    }
    let start = (0..v.len())
        .min_by(|&i, &j| v[i].partial_cmp(&v[j]).unwrap())
        .unwrap();
    v.rotate_left(start);
    v
}

#[test]
fn polygon_clipping_matches_shapely() {
    let d = data();
    let cases = d["polygons"].as_array().unwrap();
    assert!(cases.len() >= 500);
    let (mut rings, mut split, mut empty) = (0, 0, 0);
    for (i, c) in cases.iter().enumerate() {
        let subject: Vec<Point> = c["subject"].as_array().unwrap().iter().map(point).collect();
        let clip = if let Some(w) = c.get("window") {
            ClipRegion::Window([r(&w[0]), r(&w[1]), r(&w[2]), r(&w[3])])
        } else {
            ClipRegion::Convex(c["convex"].as_array().unwrap().iter().map(point).collect())
        };
        let out = clip_polygon(&PolygonClipInput {
            subject,
            clip,
            on_edge: cg_core::clip::EdgeVertex::default(),
        })
        .unwrap();
        let area = c["area"].as_f64().unwrap();
        cg_core::assert_close!(
            out.area.to_f64(),
            area,
            1e-9 * area.max(1.0),
            "case {i}: area {} vs shapely {area}: {c}",
            out.area
        );
        if area == 0.0 {
            empty += 1;
            assert!(out.polygon.is_empty(), "case {i}: {c}");
        }
        if c["pieces"].as_u64().unwrap() > 1 {
            split += 1;
        }
        if let Some(ring) = c["ring"].as_array() {
            rings += 1;
            let expected: Vec<[f64; 2]> = ring.iter().map(f).collect();
            let ours: Vec<[f64; 2]> = out
                .polygon
                .iter()
                .map(|p| [p[0].to_f64(), p[1].to_f64()])
                .collect();
            let (a, b) = (canonical(&ours), canonical(&expected));
            assert_eq!(a.len(), b.len(), "case {i}: {a:?} vs {b:?}");
            for (p, q) in a.iter().zip(&b) {
                assert!(near(*p, *q), "case {i}: {a:?} vs {b:?}");
            }
        }
    }
    assert!(rings > 150, "{rings}");
    assert!(split > 10, "{split}");
    assert!(empty > 50, "{empty}");
}
