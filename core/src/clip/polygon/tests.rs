#![allow(clippy::unwrap_used)]
use super::*;

fn p(x: &str, y: &str) -> Point {
    [q(x), q(y)]
}

fn run(subject: Vec<Point>, clip: ClipRegion) -> PolygonClip {
    clip_polygon(&PolygonClipInput {
        subject,
        clip,
        on_edge: crate::clip::EdgeVertex::default(),
    })
    .unwrap()
}

fn ndc() -> ClipRegion {
    ClipRegion::Window(Window::NDC.rect())
}

/// Worked by hand: triangle A = (−0.5, −0.5), B = (2, 0), C = (0, 2) against NDC.
/// L: all inside, [A, B, C]. R (wec = 1 − x): A 1.5, B −1, C 1.
///   (C, A) in→in: A. (A, B) in→out: α = 1.5/2.5 = 3/5, I = (1, −0.2). (B, C) out→in:
///   α = −1/(−1 − 1) = 1/2, I = (1, 1), then C. Output [A, (1, −0.2), (1, 1), C].
/// B (wec = y + 1): all inside. T (wec = 1 − y): A 1.5, (1, −0.2) 1.2, (1, 1) 0, C −1.
///   (C, A) out→in: α = −1/(−1 − 1.5) = 2/5, I = (−0.2, 1), A. ((1, −0.2) in→in). ((1, 1))
///   in→in. ((1, 1), C) in→out with S on the edge: nothing new.
/// Result [(−0.2, 1), A, (1, −0.2), (1, 1)], area (0.6 + 0.6 + 1.2 + 1.2)/2 = 1.8.
#[test]
fn hand_worked_window() {
    let c = clip_polygon(&PolygonClipInput::default()).unwrap();
    assert_eq!(c.stages.len(), 4);
    let r = &c.stages[1];
    assert_eq!(
        r.pairs.iter().map(|p| p.case).collect::<Vec<_>>(),
        vec![ShCase::InIn, ShCase::InOut, ShCase::OutIn]
    );
    assert_eq!(r.pairs[1].alpha, Some(q("3/5")));
    assert_eq!(
        r.output,
        vec![p("-0.5", "-0.5"), p("1", "-0.2"), p("1", "1"), p("0", "2")]
    );
    let t = &c.stages[3];
    assert_eq!(t.pairs[0].case, ShCase::OutIn);
    assert_eq!(t.pairs[0].alpha, Some(q("2/5")));
    assert_eq!(t.pairs[3].case, ShCase::InOut);
    assert!(t.pairs[3].vertex_on_edge);
    assert!(t.pairs[3].emitted.is_empty());
    assert_eq!(
        c.polygon,
        vec![
            p("-0.2", "1"),
            p("-0.5", "-0.5"),
            p("1", "-0.2"),
            p("1", "1")
        ]
    );
    assert_eq!(c.area, q("1.8"));
    assert_eq!(c.frames.len(), c.trace.steps.len());
    assert_eq!(c.trace.result["area"], 1.8);
    // One row per pair: 3 vertices at L, R, then 4 at B and T.
    assert_eq!(c.trace.table.rows.len(), 3 + 3 + 4 + 4);
}

#[test]
fn inside_outside_and_covering() {
    let tri = vec![p("-0.5", "-0.5"), p("0.5", "-0.5"), p("0", "0.5")];
    assert_eq!(run(tri.clone(), ndc()).polygon, tri);
    let out = run(vec![p("2", "2"), p("3", "2"), p("3", "3")], ndc());
    assert!(out.polygon.is_empty());
    // Emptied at R: the remaining edges are skipped.
    assert_eq!(out.stages.len(), 2);
    assert_eq!(out.trace.result["polygon"], serde_json::json!([]));
    let big = run(
        vec![p("-2", "-2"), p("2", "-2"), p("2", "2"), p("-2", "2")],
        ndc(),
    );
    assert_eq!(big.area, q("4"));
    assert_eq!(big.polygon.len(), 4);
}

#[test]
fn vertices_on_edges_are_not_doubled() {
    let c = run(
        vec![p("-1", "-1"), p("1", "0"), p("0", "1"), p("-1", "0.5")],
        ndc(),
    );
    assert_eq!(
        c.polygon,
        vec![p("-1", "-1"), p("1", "0"), p("0", "1"), p("-1", "0.5")]
    );
    for st in &c.stages {
        assert_eq!(st.output.len(), 4);
    }
}

#[test]
fn repeated_vertices_are_removed_at_the_end() {
    let c = run(
        vec![
            p("0", "0"),
            p("2", "0"),
            p("2", "0"),
            p("0", "2"),
            p("0", "0"),
        ],
        ndc(),
    );
    assert_eq!(
        c.polygon,
        vec![p("0", "0"), p("1", "0"), p("1", "1"), p("0", "1")]
    );
    assert_eq!(c.area, q("1"));
}

#[test]
fn touching_along_an_edge_leaves_nothing() {
    let c = run(vec![p("1", "-0.5"), p("2", "-0.5"), p("1", "0.5")], ndc());
    assert!(c.polygon.is_empty());
    assert_eq!(c.area, Rational::ZERO);
    assert!(!c.stages.last().unwrap().output.is_empty());
}

/// The U-shape: SH gives one polygon whose two arms are joined along the top edge by a
/// doubled piece of edge; the area is that of the two arms and the base.
#[test]
fn concave_subject_keeps_the_area() {
    let (_, input) = polygon_presets()
        .into_iter()
        .find(|(k, _)| *k == "clip.preset.poly.concave")
        .unwrap();
    let c = clip_polygon(&input).unwrap();
    // The base lies above T: what is left are the two arms [−1, −0.5] × [0, 1] and
    // [0.5, 1] × [0, 1], 0.5 each, joined by the stretch (−0.5, 1)–(0.5, 1) of T, which the
    // one list runs over twice.
    assert_eq!(c.area, q("1"));
    let expected = [
        ("1", "1"),
        ("-1", "1"),
        ("-1", "0"),
        ("-0.5", "0"),
        ("-0.5", "1"),
        ("0.5", "1"),
        ("0.5", "0"),
        ("1", "0"),
    ];
    assert_eq!(c.polygon.len(), 8);
    for (x, y) in expected {
        assert!(
            c.polygon.contains(&p(x, y)),
            "({x}, {y}) in {:?}",
            c.polygon
        );
    }
}

/// Clipping against the window and against the same window as a convex polygon, in both
/// vertex orders, gives the same polygon.
#[test]
fn convex_window_equals_window() {
    let subject = PolygonClipInput::default().subject;
    let sq = vec![p("-1", "-1"), p("1", "-1"), p("1", "1"), p("-1", "1")];
    let mut sq_cw = sq.clone();
    sq_cw.reverse();
    let w = run(subject.clone(), ndc());
    let a = run(subject.clone(), ClipRegion::Convex(sq));
    let b = run(subject, ClipRegion::Convex(sq_cw));
    assert_eq!(a.orientation, Some(Orientation::CounterClockwise));
    assert_eq!(b.orientation, Some(Orientation::Clockwise));
    assert_eq!(a.area, w.area);
    assert_eq!(b.area, w.area);
    assert_eq!(a.edges[0].normal, [q("0"), q("-2")]);
    assert_eq!(b.edges[0].normal, [q("0"), q("2")]);
    assert_eq!(a.edges[0].formula, "2y + 2");
}

/// Worked by hand: square [0, 4]² against the triangle (1, −1), (5, 3), (−1, 3)
/// (counter-clockwise, 2A = 24). Q1Q2: wec = −4x + 4y + 8 gives [(0,0), (2,0), (4,2),
/// (4,4), (0,4)]; Q2Q3: wec = −6y + 18 gives [(0,3), (0,0), (2,0), (4,2), (4,3)]; Q3Q1:
/// wec = 4x + 2y − 2 gives [(0,3), (0,1), (0.5,0), (2,0), (4,2), (4,3)]. Area
/// 12 − 2 − 0.25 = 9.75.
#[test]
fn hand_worked_convex() {
    let c = run(
        vec![p("0", "0"), p("4", "0"), p("4", "4"), p("0", "4")],
        ClipRegion::Convex(vec![p("1", "-1"), p("5", "3"), p("-1", "3")]),
    );
    assert_eq!(c.orientation, Some(Orientation::CounterClockwise));
    // Edge Q1Q2: d = (4, 4), n = (4, −4), wec = −4x + 4y + 8.
    assert_eq!(c.edges[0].formula, "−4x + 4y + 8");
    assert_eq!(
        c.polygon,
        vec![
            p("0", "3"),
            p("0", "1"),
            p("0.5", "0"),
            p("2", "0"),
            p("4", "2"),
            p("4", "3")
        ]
    );
    assert_eq!(c.area, q("9.75"));
    assert_eq!(c.edges[1].formula, "−6y + 18");
    assert_eq!(c.edges[2].formula, "4x + 2y − 2");
}

/// The vertex-order pitfall: the counter-clockwise normal (Δy, −Δx) used on a clockwise
/// clip polygon points inward at every edge, and the square vanishes.
#[test]
fn inward_normals_lose_everything() {
    let square = vec![p("0", "0"), p("4", "0"), p("4", "4"), p("0", "4")];
    let cw = vec![p("-1", "3"), p("5", "3"), p("1", "-1")];
    let right = run(square.clone(), ClipRegion::Convex(cw.clone()));
    assert_eq!(right.orientation, Some(Orientation::Clockwise));
    assert_eq!(right.area, q("9.75"));
    let wrong: Vec<(Linear<2>, Option<(usize, Rational)>)> = (0..3)
        .map(|i| {
            let (a, b) = (cw[i].clone(), cw[(i + 1) % 3].clone());
            let normal = [
                b[1].checked_sub(&a[1]).unwrap(),
                a[0].checked_sub(&b[0]).unwrap(),
            ];
            let e = ClipEdge {
                label: String::new(),
                edge: None,
                segment: [a, b],
                normal,
                formula: String::new(),
            };
            (e.linear().unwrap(), None)
        })
        .collect();
    let stages = sutherland_hodgman(&square, &wrong, EdgeVertex::Once).unwrap();
    let last = dedup_ring(&stages.last().unwrap().output);
    let area = if last.len() < 3 {
        Rational::ZERO
    } else {
        twice_signed_area(&last).unwrap()
    };
    assert_eq!(area, Rational::ZERO);
}

#[test]
fn bad_clip_polygons_are_refused() {
    let subject = PolygonClipInput::default().subject;
    let err = |clip: Vec<Point>| {
        clip_polygon(&PolygonClipInput {
            subject: subject.clone(),
            clip: ClipRegion::Convex(clip),
            on_edge: EdgeVertex::Once,
        })
        .unwrap_err()
        .to_string()
    };
    assert_eq!(
        err(vec![
            p("0", "0"),
            p("2", "0"),
            p("1", "0.5"),
            p("2", "2"),
            p("0", "2")
        ]),
        "the clip polygon is not convex: Q4 lies outside the line through its edge Q2Q3; Sutherland–Hodgman needs a convex clip polygon"
    );
    assert_eq!(
        err(vec![p("0", "0"), p("1", "1"), p("2", "2")]),
        "the clip polygon is degenerate: its vertices lie on one line (area 0)"
    );
    assert_eq!(
        err(vec![p("0", "0"), p("1", "0"), p("1", "0"), p("0", "1")]),
        "the clip polygon is degenerate: Q2 and Q3 are the same point (1, 0); give each vertex once"
    );
    assert_eq!(
        err(vec![p("0", "0"), p("1", "0")]),
        "the clip polygon needs at least three vertices, got 2"
    );
    // A pentagram: every turn goes the same way, but it is not convex.
    let star = vec![
        p("0", "10"),
        p("6", "-8"),
        p("-9", "3"),
        p("9", "3"),
        p("-6", "-8"),
    ];
    assert!(err(star).contains("not convex"));
    let e = clip_polygon(&PolygonClipInput {
        subject: vec![p("0", "0"), p("1", "0")],
        clip: ndc(),
        on_edge: EdgeVertex::Once,
    })
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "the polygon needs at least three vertices, got 2"
    );
}

/// Sutherland–Hodgman against NDC in doubles, with the edge's coordinate set exactly after
/// each intersection (the lesson's snapping pitfall).
fn sh_f64(poly: &[[f64; 2]]) -> Vec<[f64; 2]> {
    /// An edge: its window edge coordinate, the axis it bounds and the value on it.
    type NdcEdge = (fn([f64; 2]) -> f64, usize, f64);
    let edges: [NdcEdge; 4] = [
        (|p| p[0] + 1.0, 0, -1.0),
        (|p| 1.0 - p[0], 0, 1.0),
        (|p| p[1] + 1.0, 1, -1.0),
        (|p| 1.0 - p[1], 1, 1.0),
    ];
    let mut list = poly.to_vec();
    for (wec, axis, value) in edges {
        let n = list.len();
        let mut out = Vec::new();
        for i in 0..n {
            let (s, e) = (list[(i + n - 1) % n], list[i]);
            let (ws, we) = (wec(s), wec(e));
            let cut = || {
                let a = ws / (ws - we);
                let mut p = [s[0] + a * (e[0] - s[0]), s[1] + a * (e[1] - s[1])];
                p[axis] = value;
                p
            };
            match (ws >= 0.0, we >= 0.0) {
                (true, true) => out.push(e),
                (false, true) => {
                    if we != 0.0 {
                        out.push(cut());
                    }
                    out.push(e);
                }
                (true, false) => {
                    if ws != 0.0 {
                        out.push(cut());
                    }
                }
                (false, false) => {}
            }
        }
        list = out;
    }
    list
}

/// The numbers of the lesson's pitfall "snapping after α-clipping".
#[test]
#[allow(clippy::float_cmp)]
fn snapping_pitfall_in_doubles() {
    // (−0.9, −0.5) → (1.2, −0.5) against R: I lands outside R without the assignment.
    let (ws, we) = (1.0 - -0.9_f64, 1.0 - 1.2_f64);
    let a = ws / (ws - we);
    assert_eq!(a, 0.904_761_904_761_904_9);
    assert_eq!(-0.9 + a * (1.2 - -0.9), 1.000_000_000_000_000_4);
    // The triangle through the corner (1, 1): 4 vertices exactly, 5 in doubles.
    let exact = run(
        vec![p("-1", "-0.7"), p("3", "2.7"), p("-0.5", "-0.8")],
        ndc(),
    );
    assert_eq!(
        exact.polygon,
        vec![
            p("-1", "-0.7"),
            p("1", "1"),
            p("1", "0.7"),
            p("-0.5", "-0.8")
        ]
    );
    assert_eq!(exact.stages[1].output[1], p("1", "1"));
    // At T the corner has wec 0: inside, nothing new.
    let t = &exact.stages[3].pairs[1];
    assert_eq!(
        (t.e.clone(), t.wec_e.clone(), t.case),
        (p("1", "1"), Rational::ZERO, ShCase::InIn)
    );
    let doubles = sh_f64(&[[-1.0, -0.7], [3.0, 2.7], [-0.5, -0.8]]);
    assert_eq!(doubles.len(), 5);
    assert_eq!(doubles[1], [0.999_999_999_999_999_8, 1.0]);
    assert_eq!(doubles[2], [1.0, 1.0]);
}

#[test]
fn formulas() {
    assert_eq!(
        linear_formula(&[q("-1"), q("0")], &["x", "y"], q("1")),
        "−x + 1"
    );
    assert_eq!(
        linear_formula(&[q("0.5"), q("-2")], &["x", "y"], q("-3")),
        "0.5x − 2y − 3"
    );
    assert_eq!(linear_formula(&[q("0"), q("0")], &["x", "y"], q("0")), "0");
}

#[test]
fn presets_run() {
    let mut areas = std::collections::HashMap::new();
    for (key, input) in polygon_presets() {
        let c = clip_polygon(&input).unwrap();
        assert_eq!(c.frames.len(), c.trace.steps.len(), "{key}");
        assert!(
            crate::i18n::template(key, crate::Lang::De).is_some(),
            "{key}"
        );
        areas.insert(key, c.area);
    }
    // The hexagon in both orders gives the same result.
    assert_eq!(
        areas["clip.preset.poly.convex_ccw"],
        areas["clip.preset.poly.convex_cw"]
    );
    assert!(areas["clip.preset.poly.convex_ccw"] > Rational::ZERO);
    assert_eq!(areas["clip.preset.poly.covers"], q("4"));
    assert_eq!(areas["clip.preset.poly.outside"], Rational::ZERO);
}

/// The lesson's worked example by the course's rule: at T the pair I2 → C is in → out with
/// I2 on the edge, and the course writes I = I2 once more (five entries instead of four);
/// the polygon and its area 1.8 stay. The points are worked by hand: I1 = (1, −0.2) on AB,
/// I2 = (1, 1) on BC, I3 = (−0.2, 1) on CA.
#[test]
fn the_course_rule_writes_a_vertex_on_the_edge_twice() {
    let once = clip_polygon(&PolygonClipInput::default()).unwrap();
    let twice = clip_polygon(&PolygonClipInput {
        on_edge: EdgeVertex::Twice,
        ..PolygonClipInput::default()
    })
    .unwrap();
    let (a, i1, i2, i3) = (
        p("-0.5", "-0.5"),
        p("1", "-0.2"),
        p("1", "1"),
        p("-0.2", "1"),
    );
    assert_eq!(
        once.stages[3].output,
        vec![i3.clone(), a.clone(), i1.clone(), i2.clone()]
    );
    assert_eq!(twice.stages[3].output, vec![i3, a, i1, i2.clone(), i2]);
    // The stages before T have no vertex on an edge: the same lists.
    for s in 0..3 {
        assert_eq!(once.stages[s].output, twice.stages[s].output);
    }
    assert_eq!(once.polygon, twice.polygon);
    assert_eq!(twice.area, q("1.8"));
    assert_eq!(once.area, twice.area);
    // The step says why, in the course's words.
    assert!(
        twice
            .trace
            .steps
            .iter()
            .any(|s| s.message.key == "clip.sh.msg.in_out_on_edge_twice")
    );
    // The default leaves the setting out of the trace's input.
    assert!(once.trace.input.get("on_edge").is_none());
    assert_eq!(twice.trace.input["on_edge"], "twice");
}
