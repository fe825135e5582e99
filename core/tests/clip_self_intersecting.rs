//! Clipping self-intersecting polygons against shapely (GEOS): reference vectors from
//! `scripts/clip_self_intersecting_reference.py`. The area reported is the even-odd covered
//! area, which is shapely's `make_valid(polygon).intersection(clip).area`.
#![allow(clippy::unwrap_used)]

use cg_core::clip::{ClipRegion, Point, PolygonClipInput, clip_polygon, self_intersection};
use cg_core::{Lang, Rational};
use serde_json::Value;

fn r(v: &Value) -> Rational {
    Rational::parse(v.as_str().unwrap()).unwrap()
}

fn points(v: &Value) -> Vec<Point> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|p| [r(&p[0]), r(&p[1])])
        .collect()
}

#[test]
fn areas_match_shapely_make_valid() {
    let text = include_str!("data/clip_self_intersecting.json");
    let d: Value = serde_json::from_str(text).unwrap();
    let cases = d["cases"].as_array().unwrap();
    assert!(cases.len() >= 400);
    let mut crossing = 0;
    for (i, c) in cases.iter().enumerate() {
        let subject = points(&c["subject"]);
        let clip = if let Some(w) = c.get("window") {
            let w = w.as_array().unwrap();
            ClipRegion::Window([r(&w[0]), r(&w[1]), r(&w[2]), r(&w[3])])
        } else {
            ClipRegion::Convex(points(&c["clip_polygon"]))
        };
        let expected_crossing = c["self_intersecting"].as_bool().unwrap();
        assert_eq!(
            self_intersection(&subject).unwrap().is_some(),
            expected_crossing,
            "case {i}: {c}"
        );
        crossing += usize::from(expected_crossing);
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
            1e-9,
            "case {i}: area {} vs shapely {area}: {c}",
            out.area
        );
        assert_eq!(out.polygon.is_empty(), area < 1e-12, "case {i}: {c}");
        let said = out
            .trace
            .summary
            .iter()
            .any(|m| m.key == "clip.poly.sum.self_intersecting");
        assert_eq!(said, expected_crossing, "case {i}");
    }
    assert!(crossing >= 300, "{crossing}");
}

#[test]
fn bow_tie_inside_the_window_comes_back_whole() {
    let p = |x: &str, y: &str| [Rational::parse(x).unwrap(), Rational::parse(y).unwrap()];
    let subject = vec![
        p("-0.5", "-0.5"),
        p("0.5", "0.5"),
        p("0.5", "-0.5"),
        p("-0.5", "0.5"),
    ];
    let out = clip_polygon(&PolygonClipInput {
        subject: subject.clone(),
        clip: ClipRegion::Window(cg_core::clip::Window::NDC.rect()),
        on_edge: cg_core::clip::EdgeVertex::default(),
    })
    .unwrap();
    assert_eq!(out.polygon, subject);
    // Two triangles of base 1 and height 1/2.
    assert_eq!(out.area, Rational::parse("0.5").unwrap());
    let de: Vec<String> = out
        .trace
        .summary
        .iter()
        .map(|m| m.render(Lang::De))
        .collect();
    assert!(
        de.iter()
            .any(|l| l.contains("schneidet sich selbst") && l.contains("P1P2")),
        "{de:?}"
    );
}
