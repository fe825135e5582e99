use super::*;
use crate::trace::Trace;

fn run(vertices: &[[i64; 2]], rule: Rule, removal: Removal) -> ScanlineFill {
    scanline(&ScanlineInput {
        vertices: vertices.to_vec(),
        rule,
        removal,
        colours: None,
    })
    .unwrap()
}

fn et_rows(f: &ScanlineFill) -> Vec<[i64; 8]> {
    f.edge_table
        .iter()
        .map(|e| [e.id as i64, e.x, e.k, e.y_min, e.y_max, e.dx, e.rx, e.dy])
        .collect()
}

/// `(id, x, k, p_x)` of the sorted AET of scanline y.
fn aet(f: &ScanlineFill, y: i64) -> Vec<(usize, i64, i64, Option<i64>)> {
    f.row(y)
        .unwrap()
        .aet
        .iter()
        .map(|a| (a.id, a.x, a.k, a.px))
        .collect()
}

/// The exam polygon worked by hand (the lesson's table).
#[test]
fn exam_polygon_by_hand() {
    let f = run(&EXAM_POLYGON, Rule::HalfOpen, Removal::BeforeDrawing);
    // ID, x, k, y_min, y_max, dx, rx, Δy; edge 4 has Δx = −3: ⌊−3/4⌋ = −1, rx = 1.
    assert_eq!(
        et_rows(&f),
        vec![
            [5, 2, 0, 1, 7, 0, 1, 6],
            [2, 8, 0, 1, 5, 0, 3, 4],
            [4, 6, 0, 3, 7, -1, 1, 4],
            [3, 6, 0, 3, 5, 2, 1, 2],
        ]
    );
    assert_eq!(f.dropped.len(), 1);
    assert_eq!(f.dropped[0].id, 1);
    let ys: Vec<i64> = f.rows.iter().map(|r| r.y).collect();
    assert_eq!(ys, (1..=7).collect::<Vec<_>>());
    assert_eq!(aet(&f, 1), vec![(5, 2, 0, Some(2)), (2, 8, 0, Some(7))]);
    assert_eq!(aet(&f, 2), vec![(5, 2, 1, Some(3)), (2, 8, 3, Some(8))]);
    // y = 3: edges 4 and 3 start at x = 6; the tie goes by slope (−3/4 before 5/2).
    let r3 = f.row(3).unwrap();
    assert_eq!(r3.taken_in, vec![4, 3]);
    let before: Vec<usize> = r3.aet_unsorted.iter().map(|a| a.id).collect();
    assert_eq!(before, vec![5, 2, 4, 3]);
    assert_eq!(
        aet(&f, 3),
        vec![
            (5, 2, 2, Some(3)),
            (4, 6, 0, Some(5)),
            (3, 6, 0, Some(6)),
            (2, 9, 2, Some(9))
        ]
    );
    assert_eq!(r3.aet[3].sx_text(), "9 + 2/4");
    assert_eq!(r3.aet[3].sx, Rational::new(19, 2).unwrap());
    assert_eq!(
        aet(&f, 4),
        vec![
            (5, 2, 3, Some(3)),
            (4, 5, 1, Some(5)),
            (3, 8, 1, Some(9)),
            (2, 10, 1, Some(10))
        ]
    );
    // Both cases of the update at the end of y = 4.
    let u4: Vec<(usize, bool, i64, i64)> = f
        .row(4)
        .unwrap()
        .updates
        .iter()
        .map(|u| (u.id, u.carry, u.x, u.k))
        .collect();
    assert_eq!(
        u4,
        vec![
            (5, false, 2, 4),
            (4, false, 4, 2),
            (3, true, 11, 0),
            (2, true, 11, 0)
        ]
    );
    let r5 = f.row(5).unwrap();
    assert_eq!(r5.removed, vec![3, 2]);
    assert_eq!(aet(&f, 5), vec![(5, 2, 4, Some(3)), (4, 4, 2, Some(4))]);
    assert_eq!(aet(&f, 6), vec![(5, 2, 5, Some(3)), (4, 3, 3, Some(3))]);
    let r7 = f.row(7).unwrap();
    assert_eq!(r7.removed, vec![5, 4]);
    assert!(r7.aet.is_empty() && r7.spans.is_empty());
    let spans: Vec<Vec<[i64; 2]>> = f.rows.iter().map(|r| r.spans.clone()).collect();
    assert_eq!(
        spans,
        vec![
            vec![[2, 7]],
            vec![[3, 8]],
            vec![[3, 5], [6, 9]],
            vec![[3, 5], [9, 10]],
            vec![[3, 4]],
            vec![[3, 3]],
            vec![],
        ]
    );
    assert_eq!(f.pixel_count, 27);
    assert_eq!(f.trace.steps.len(), 7);
    assert_eq!(f.trace.table.rows.len(), 7);
}

#[test]
fn floor_division_keeps_rx_non_negative() {
    let (et, _) = edge_table(&[[0, 0], [-7, 3], [5, 9]], None);
    // Edge 1: Δx = −7, Δy = 3: ⌊−7/3⌋ = −3, rx = −7 + 9 = 2 (not −2 with dx = −2, rx = −1).
    let e1 = et.iter().find(|e| e.id == 1).unwrap();
    assert_eq!((e1.dx, e1.rx, e1.dy), (-3, 2, 3));
    // Edge 2 runs from (−7, 3) up to (5, 9): Δx = 12, Δy = 6, dx = 2, rx = 0.
    let e2 = et.iter().find(|e| e.id == 2).unwrap();
    assert_eq!((e2.x, e2.dx, e2.rx, e2.dy), (-7, 2, 0, 6));
    // Edge 3 runs from (5, 9) down to (0, 0): stored from its lower end, Δx = 5, Δy = 9.
    let e3 = et.iter().find(|e| e.id == 3).unwrap();
    assert_eq!((e3.x, e3.y_min, e3.y_max, e3.dx, e3.rx), (0, 0, 9, 0, 5));
    // (0, 0) → (−4, 3): Δx = −4, Δy = 3, ⌊−4/3⌋ = −2, rx = −4 + 6 = 2.
    let (et, _) = edge_table(&[[0, 0], [-4, 3], [2, 5]], None);
    let e1 = et.iter().find(|e| e.id == 1).unwrap();
    assert_eq!((e1.dx, e1.rx, e1.dy), (-2, 2, 3));
}

/// Why floor division: with truncating `/` and `%` (as in C or Rust), edge 4 of the exam
/// polygon (Δx = −3, Δy = 4) gets dx = 0, rx = −3; the two cases never carry, k runs
/// 0, −3, −6, −9 and `⌈s_x⌉ = x + (k > 0)` stays 6, so rows 5 and 6 end at x = 5.
#[test]
fn truncating_division_pitfall() {
    let f = run(&EXAM_POLYGON, Rule::HalfOpen, Removal::BeforeDrawing);
    let (delta_x, dy) = (-3i64, 4i64);
    let (dx_t, rx_t) = (delta_x / dy, delta_x % dy);
    assert_eq!((dx_t, rx_t), (0, -3));
    let (mut x, mut k) = (6i64, 0i64);
    let mut wrong_right_ends = Vec::new();
    for _y in 3..=6 {
        wrong_right_ends.push(x + i64::from(k > 0) - 1);
        if k + rx_t < dy {
            x += dx_t;
            k += rx_t;
        } else {
            x += dx_t + 1;
            k += rx_t - dy;
        }
    }
    assert_eq!(wrong_right_ends, vec![5, 5, 5, 5]);
    // The floor-division ET gives the right ends 5, 5, 4, 3 of the first spans.
    let right: Vec<i64> = (3..=6).map(|y| f.row(y).unwrap().spans[0][1]).collect();
    assert_eq!(right, vec![5, 5, 4, 3]);
}

/// The pitfall quad (6,1), (16,6), (11,11), (1,6).
#[test]
fn pitfall_quad() {
    let good = run(&PITFALL_QUAD, Rule::HalfOpen, Removal::BeforeDrawing);
    assert_eq!(good.row(6).unwrap().spans, vec![[1, 15]]);
    assert_eq!(good.row(6).unwrap().removed, vec![4, 1]);
    assert!(good.differences.is_empty());
    let bad = run(&PITFALL_QUAD, Rule::HalfOpen, Removal::AfterDrawing);
    let r6 = bad.row(6).unwrap();
    // Four intersections 1, 1, 16, 16: both pairs are empty.
    assert_eq!(
        r6.aet.iter().map(|a| a.id).collect::<Vec<_>>(),
        vec![4, 3, 2, 1]
    );
    assert!(r6.spans.is_empty());
    assert_eq!(
        bad.differences,
        vec![RowDifference {
            y: 6,
            missing: vec![[1, 15]],
            extra: vec![]
        }]
    );
    assert_eq!(good.pixel_count - bad.pixel_count, 15);
    // With the closed rule the wrong order fills only x = 1 and 16 in row 6.
    let closed = run(&PITFALL_QUAD, Rule::Closed, Removal::BeforeDrawing);
    assert_eq!(closed.row(6).unwrap().spans, vec![[1, 16]]);
    let closed_bad = run(&PITFALL_QUAD, Rule::Closed, Removal::AfterDrawing);
    assert_eq!(closed_bad.row(6).unwrap().spans, vec![[1, 1], [16, 16]]);
    assert_eq!(closed_bad.differences.len(), 1);
    assert_eq!(closed_bad.differences[0].missing, vec![[2, 15]]);
    assert_eq!(bad.trace.result["wrong_scanlines"][0]["y"], 6);
}

#[test]
fn odd_intersections_in_the_wrong_order() {
    // At y = 4 edge 1 ends and edge 2 starts at (8, 4): three intersections.
    let f = run(
        &[[2, 0], [8, 4], [4, 8]],
        Rule::HalfOpen,
        Removal::AfterDrawing,
    );
    let r = f.row(4).unwrap();
    assert_eq!(r.aet.len(), 3);
    assert_eq!(r.unpaired, Some(1));
}

#[test]
fn closed_rule_adds_the_boundary() {
    let v = [[2, 1], [12, 1], [12, 4], [7, 4], [5, 8], [2, 8]];
    let open = run(&v, Rule::HalfOpen, Removal::BeforeDrawing);
    let closed = run(&v, Rule::Closed, Removal::BeforeDrawing);
    // Row 4: the horizontal edge 3 from x = 7 to 12 belongs only to the closed set.
    assert_eq!(open.row(4).unwrap().spans, vec![[2, 6]]);
    assert_eq!(closed.row(4).unwrap().spans, vec![[2, 12]]);
    // The top row y = 8 is empty in the half-open rule, the top edge in the closed one.
    assert!(open.row(8).unwrap().spans.is_empty());
    assert_eq!(closed.row(8).unwrap().spans, vec![[2, 5]]);
    // A triangle's top vertex is a pixel of its own.
    let t = run(
        &[[0, 0], [6, 0], [3, 3]],
        Rule::Closed,
        Removal::BeforeDrawing,
    );
    assert_eq!(t.row(3).unwrap().spans, vec![[3, 3]]);
    assert_eq!(t.row(3).unwrap().pieces[0].kind, PieceKind::TopVertex);
}

/// The lesson's numbers: the closed rule adds three pixels to the exam polygon, and the
/// two Gouraud squares differ at the centre.
#[test]
fn lesson_claims() {
    let open = run(&EXAM_POLYGON, Rule::HalfOpen, Removal::BeforeDrawing);
    let closed = run(&EXAM_POLYGON, Rule::Closed, Removal::BeforeDrawing);
    let a: std::collections::BTreeSet<[i64; 2]> = open.pixels().collect();
    let b: std::collections::BTreeSet<[i64; 2]> = closed.pixels().collect();
    assert!(a.is_subset(&b));
    let added: Vec<[i64; 2]> = b.difference(&a).copied().collect();
    assert_eq!(added, vec![[3, 7], [8, 1], [11, 5]]);
    assert_eq!(closed.pixel_count, 30);
    let all = presets();
    let get = |key: &str| {
        let input = &all.iter().find(|(k, _)| *k == key).unwrap().1;
        scanline(input).unwrap()
    };
    let square = get("scanline.preset.gouraud_quad");
    let diamond = get("scanline.preset.gouraud_diamond");
    assert_eq!(square.colour_at(7, 7), Some([0.5; 3]));
    assert_eq!(diamond.colour_at(7, 7), Some([1.0; 3]));
}

/// A large polygon: the trace holds spans, and the pixel list is left out past the limit.
#[test]
fn big_polygon_trace_stays_bounded() {
    let f = run(
        &[[0, 0], [1200, 0], [1200, 1000], [0, 1000]],
        Rule::HalfOpen,
        Removal::BeforeDrawing,
    );
    assert_eq!(f.pixel_count, 1_200_000);
    assert_eq!(f.trace.steps.len(), 1001);
    assert_eq!(f.trace.result["pixels_listed"], false);
    assert!(f.trace.result.get("pixels").is_none());
    assert!(f.trace.to_json().len() < 8_000_000);
    assert_eq!(f.rows[500].spans, vec![[0, 1199]]);
}

#[test]
fn flat_polygon() {
    let v = [[1, 2], [5, 2], [3, 2]];
    assert!(
        run(&v, Rule::HalfOpen, Removal::BeforeDrawing)
            .rows
            .is_empty()
    );
    let c = run(&v, Rule::Closed, Removal::BeforeDrawing);
    assert_eq!(c.rows.len(), 1);
    assert_eq!(c.rows[0].spans, vec![[1, 5]]);
}

#[test]
fn gouraud_along_edges_and_spans() {
    let mut input = ScanlineInput::polygon(vec![[0, 0], [8, 0], [8, 4], [0, 4]]);
    input.colours = Some(vec![[0.0; 3], [1.0; 3], [1.0; 3], [0.0; 3]]);
    let f = scanline(&input).unwrap();
    // Left edge black, right edge white: grey rises by 1/8 per pixel.
    assert_eq!(f.colour_at(0, 2), Some([0.0; 3]));
    assert_eq!(f.colour_at(4, 2), Some([0.5; 3]));
    assert_eq!(f.colour_at(8, 2), None);
    // Along an edge: a triangle with a black bottom and a white top vertex.
    let mut tri = ScanlineInput::polygon(vec![[0, 0], [8, 0], [4, 8]]);
    tri.colours = Some(vec![[0.0; 3], [0.0; 3], [1.0; 3]]);
    let f = scanline(&tri).unwrap();
    let row = f.row(2).unwrap();
    assert_eq!(row.aet[0].colour, Some([0.25; 3]));
    assert_eq!(f.colour_at(4, 6), Some([0.75; 3]));
}

#[test]
fn parses_and_refuses() {
    assert_eq!(
        parse_polygon("1,2 3, 4;(5,-6)").unwrap(),
        vec![[1, 2], [3, 4], [5, -6]]
    );
    assert_eq!(
        parse_polygon("1,2 3.5,4 5,6").unwrap_err(),
        ScanlineError::NotInteger {
            vertex: 2,
            text: "3.5".into()
        }
    );
    assert!(matches!(
        parse_polygon("1,2 3 5,6"),
        Err(ScanlineError::Malformed { vertex: 2, .. })
    ));
    assert!(matches!(
        parse_polygon("1,2,3"),
        Err(ScanlineError::Malformed { vertex: 1, .. })
    ));
    assert!(matches!(
        parse_polygon("1,x"),
        Err(ScanlineError::Malformed { .. })
    ));
    assert!(matches!(
        parse_polygon("1,99999999999999999999"),
        Err(ScanlineError::OutOfRange { .. })
    ));
    let two = ScanlineInput::polygon(vec![[0, 0], [1, 1]]);
    assert_eq!(
        scanline(&two).unwrap_err(),
        ScanlineError::TooFewVertices(2)
    );
    let far = ScanlineInput::polygon(vec![[0, 0], [MAX_COORD + 1, 0], [0, 1]]);
    assert!(matches!(
        scanline(&far),
        Err(ScanlineError::OutOfRange { vertex: 2, .. })
    ));
    let tall = ScanlineInput::polygon(vec![[0, 0], [1, 0], [0, MAX_TRACE_ROWS + 5]]);
    assert!(matches!(
        scanline(&tall),
        Err(ScanlineError::TooManyRows(_))
    ));
    let mut bad_colours = ScanlineInput::polygon(vec![[0, 0], [4, 0], [0, 4]]);
    bad_colours.colours = Some(vec![[0.0; 3]; 2]);
    assert!(matches!(
        scanline(&bad_colours),
        Err(ScanlineError::ColourCount { .. })
    ));
    assert!(matches!(
        parse_colours("1,0,0 0,2,0"),
        Err(ScanlineError::BadColour { vertex: 2, .. })
    ));
}

#[test]
fn buffer_fill_clips_and_counts() {
    let mut buf = vec![0u8; 10 * 5];
    let n = fill_buffer(
        &[[-5, -5], [20, -5], [20, 20], [-5, 20]],
        Rule::HalfOpen,
        10,
        5,
        &mut buf,
        1,
    )
    .unwrap();
    assert_eq!(n, 50);
    assert!(buf.iter().all(|&b| b == 1));
    let mut small = vec![0u8; 3];
    assert!(matches!(
        fill_buffer(&PITFALL_QUAD, Rule::HalfOpen, 4, 4, &mut small, 1),
        Err(ScanlineError::BufferSize { .. })
    ));
    // The clipped fill sets exactly the visible pixels of the unclipped one.
    let mut buf = vec![0u8; 12 * 8];
    let n = fill_buffer(&PITFALL_QUAD, Rule::HalfOpen, 12, 8, &mut buf, 1).unwrap();
    let mut want = 0;
    fill_spans(&PITFALL_QUAD, Rule::HalfOpen, |y, a, b| {
        for x in a..=b {
            if (0..12).contains(&x) && (0..8).contains(&y) {
                want += 1;
                assert_eq!(buf[(y * 12 + x) as usize], 1);
            }
        }
    })
    .unwrap();
    assert_eq!(n, want);
}

#[test]
fn trace_json_contract() {
    let f = run(&EXAM_POLYGON, Rule::HalfOpen, Removal::BeforeDrawing);
    let json: serde_json::Value = serde_json::from_str(&f.trace.to_json()).unwrap();
    assert_eq!(json["result"]["pixels"][0], serde_json::json!([2, 1]));
    assert_eq!(json["result"]["pixel_count"], 27);
    assert_eq!(
        json["result"]["edge_table"][2],
        serde_json::json!({"id": 4, "x": 6, "k": 0, "ymin": 3, "ymax": 7, "dx": -1, "rx": 1, "dy": 4})
    );
    let s3 = &json["steps"][2];
    assert_eq!(s3["y"], 3);
    assert_eq!(s3["spans"], serde_json::json!([[3, 5], [6, 9]]));
    assert_eq!(s3["aet"][3]["sx"], 9.5);
    assert_eq!(s3["aet"][3]["px"], 9);
    assert_eq!(s3["aet"][3]["k"], 2);
    assert!(s3["events"].as_array().unwrap().len() >= 8);
    // Every message renders in both languages without a missing argument.
    for step in &f.trace.steps {
        for lang in [crate::Lang::En, crate::Lang::De] {
            let text = step.message.render(lang);
            assert!(!text.contains('{'), "{text}");
        }
    }
    for ev in s3["events"].as_array().unwrap() {
        let m: Message = serde_json::from_value(ev["message"].clone()).unwrap();
        assert!(!m.render(crate::Lang::De).contains('{'), "{m:?}");
    }
    Trace::from_json(&f.trace.to_json()).unwrap();
}

/// The events of one scanline, by hand for row 3 of the exam polygon, and as the trace
/// stores them in the step's data.
#[test]
fn events_of_a_scanline() {
    let f = run(&EXAM_POLYGON, Rule::HalfOpen, Removal::BeforeDrawing);
    let ev = f.events(2);
    let lines: Vec<usize> = ev.iter().map(|(l, _)| *l).collect();
    // Take in 4, 3; nothing ends; sort; pairs (5, 4) and (3, 2); y = 4; the updates of
    // 5, 4, 3 (k + rx < Δy) and 2 (k + rx = 2 + 3 ≥ 4, the carry).
    assert_eq!(lines, vec![4, 5, 6, 7, 7, 8, 9, 9, 9, 10]);
    assert_eq!(
        ev[3].1.render(crate::Lang::En),
        "Pair 5, 4: set ⌈2 + 2/6⌉ = 3 … ⌈6⌉ − 1 = 5."
    );
    assert_eq!(
        ev[9].1.render(crate::Lang::En),
        "Edge 2: k + rx = 2 + 3 = 5 ≥ Δy = 4: x = 9 + 0 + 1 = 10, k = 5 − 4 = 1."
    );
    let stored = f.trace.steps[2].data["events"].clone();
    let as_json: Vec<serde_json::Value> = ev
        .iter()
        .map(|(line, m)| serde_json::json!({ "line": line, "message": m }))
        .collect();
    assert_eq!(stored, serde_json::Value::Array(as_json));
    // Teaching mode: the removal comes after the pairs, on its own line.
    let wrong = run(&PITFALL_QUAD, Rule::HalfOpen, Removal::AfterDrawing);
    let i = wrong.rows.iter().position(|r| r.y == 6).unwrap();
    let lines: Vec<usize> = wrong.events(i).iter().map(|(l, _)| *l).collect();
    assert_eq!(&lines[..2], &[4, 5]);
    assert!(lines.contains(&7));
    assert!(wrong.events(99).is_empty());
}

#[test]
fn presets_run() {
    let presets = presets();
    assert!(presets.len() >= 8);
    for (key, input) in presets {
        assert!(
            crate::i18n::template(key, crate::Lang::De).is_some(),
            "{key}"
        );
        let f = scanline(&input).unwrap();
        assert!(f.pixel_count > 0, "{key}");
        for row in &f.rows {
            for a in &row.aet {
                assert!((0..a.dy).contains(&a.k));
            }
        }
    }
}
