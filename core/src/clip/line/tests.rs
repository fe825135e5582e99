#![allow(clippy::unwrap_used)]
use super::*;

fn p(x: &str, y: &str) -> Point {
    [q(x), q(y)]
}

fn run(window: [Rational; 4], from: Point, to: Point, method: LineMethod) -> LineClip {
    clip_line(&LineClipInput {
        window,
        from,
        to,
        method,
        bits: BitOrder::Lrbt,
    })
    .unwrap()
}

/// Worked by hand (NDC): P1 = (−2, −0.5) has WEC (−1, 3, 0.5, 1.5), oc 1000; P2 = (2, 1.5)
/// has WEC (3, −1, 2.5, −0.5), oc 0101. L: α = −1/(−1−3) = 1/4, P1′ = (−1, 0), oc 0000.
/// R: α = 2/(2−(−1)) = 2/3 from P1′ to P2, P2′ = (1, 1), oc 0000. B: OR = 0: accept.
#[test]
fn hand_worked_outcode_table() {
    let c = clip_line(&LineClipInput::default()).unwrap();
    assert_eq!(c.visible, Some([p("-1", "0"), p("1", "1")]));
    let v = &c.outcode_steps;
    assert_eq!(v.len(), 3);
    assert_eq!(v[0].edge, Some(Edge::L));
    assert_eq!(v[0].oc_from.bits4(BitOrder::Lrbt), "1000");
    assert_eq!(v[0].oc_to.bits4(BitOrder::Lrbt), "0101");
    assert_eq!(v[0].decision, OutcodeDecision::ClipFrom);
    assert_eq!(v[0].wec, Some([q("-1"), q("3")]));
    assert_eq!(v[0].alpha, Some(q("1/4")));
    assert_eq!(v[0].new_point, Some(p("-1", "0")));
    assert_eq!(v[1].edge, Some(Edge::R));
    assert_eq!(v[1].decision, OutcodeDecision::ClipTo);
    assert_eq!(v[1].wec, Some([q("2"), q("-1")]));
    assert_eq!(v[1].alpha, Some(q("2/3")));
    assert_eq!(v[1].new_point, Some(p("1", "1")));
    assert_eq!(v[2].edge, Some(Edge::B));
    assert_eq!(v[2].decision, OutcodeDecision::TrivialAccept);
    // The trace table: one row per visited edge.
    assert_eq!(c.trace.table.rows.len(), 3);
    assert_eq!(c.trace.table.rows[0].cells[2], Value::from("1000"));
    assert_eq!(c.trace.table.rows[1].cells[10], Value::from(q("2/3")));
    // WEC table: P1, P2, P1′, P2′.
    let wec = &c.trace.tables[0];
    assert_eq!(wec.rows.len(), 4);
    assert_eq!(wec.rows[2].cells[0], Value::from("P1′"));
    assert_eq!(wec.rows[3].cells[6], Value::from("0000"));
    // Steps carry bit strings.
    assert_eq!(c.trace.steps[0].data["oc2"], "0101");
    assert_eq!(c.frames.len(), c.trace.steps.len());
}

#[test]
fn tbrl_writes_the_same_codes_reversed() {
    let c = clip_line(&LineClipInput {
        bits: BitOrder::Tbrl,
        ..LineClipInput::default()
    })
    .unwrap();
    assert_eq!(c.trace.steps[0].data["oc1"], "0001");
    assert_eq!(c.trace.steps[0].data["oc2"], "1010");
    assert_eq!(c.visible, Some([p("-1", "0"), p("1", "1")]));
}

/// Worked by hand: the same segment with Liang–Barsky.
/// L: p = −1−3 = −4, q = −1, q/p = 1/4 (in). R: p = 3−(−1) = 4, q = 3, 3/4 (out).
/// B: p = 0.5−2.5 = −2, q = 0.5, −1/4 (in). T: p = 1.5−(−0.5) = 2, q = 1.5, 3/4 (out).
/// `α_in = max(0, 1/4, −1/4) = 1/4`, `α_out = min(1, 3/4, 3/4) = 3/4`.
#[test]
fn hand_worked_liang_barsky_table() {
    let d = LineClipInput::default();
    let c = run(d.window, d.from, d.to, LineMethod::LiangBarsky);
    let r = &c.lb_rows;
    let cols: Vec<(Rational, Rational, Option<Rational>, LbKind)> = r
        .iter()
        .map(|r| (r.p.clone(), r.q.clone(), r.ratio.clone(), r.kind))
        .collect();
    assert_eq!(
        cols,
        vec![
            (q("-4"), q("-1"), Some(q("1/4")), LbKind::Entering),
            (q("4"), q("3"), Some(q("3/4")), LbKind::Leaving),
            (q("-2"), q("0.5"), Some(q("-1/4")), LbKind::Entering),
            (q("2"), q("1.5"), Some(q("3/4")), LbKind::Leaving),
        ]
    );
    assert_eq!(c.alpha_range, Some([q("1/4"), q("3/4")]));
    assert_eq!(c.visible, Some([p("-1", "0"), p("1", "1")]));
    assert_eq!(c.trace.result["alpha_in"], 0.25);
}

#[test]
fn degenerate_segments() {
    let ndc = Window::NDC.rect();
    for method in [LineMethod::Outcode, LineMethod::LiangBarsky] {
        // A point inside and outside.
        let c = run(ndc.clone(), p("0.5", "0.5"), p("0.5", "0.5"), method);
        assert_eq!(c.visible, Some([p("0.5", "0.5"), p("0.5", "0.5")]));
        let c = run(ndc.clone(), p("2", "0"), p("2", "0"), method);
        assert_eq!(c.visible, None);
        // On an edge: visible (the window is closed).
        let c = run(ndc.clone(), p("-1", "-2"), p("-1", "0.5"), method);
        assert_eq!(c.visible, Some([p("-1", "-1"), p("-1", "0.5")]));
        // Through a corner from outside to outside: one point.
        let c = run(ndc.clone(), p("-2", "0"), p("0", "-2"), method);
        assert_eq!(c.visible, Some([p("-1", "-1"), p("-1", "-1")]));
        // Parallel to an edge, outside: p = 0, q < 0.
        let c = run(ndc.clone(), p("-2", "1.5"), p("2", "1.5"), method);
        assert_eq!(c.visible, None);
        // Passing a corner outside: not trivially rejected, rejected after a clip.
        let c = run(ndc.clone(), p("-3", "0"), p("0", "-3"), method);
        assert_eq!(c.visible, None);
        // Reversed direction gives the same part, reversed.
        let c = run(ndc.clone(), p("2", "1.5"), p("-2", "-0.5"), method);
        assert_eq!(c.visible, Some([p("1", "1"), p("-1", "0")]));
    }
    let c = run(
        ndc.clone(),
        p("-2", "1.5"),
        p("2", "1.5"),
        LineMethod::LiangBarsky,
    );
    assert_eq!(c.lb_rows[3].kind, LbKind::ParallelOutside);
    assert_eq!(c.lb_rows[3].ratio, None);
    let c = run(ndc, p("-3", "0"), p("0", "-3"), LineMethod::Outcode);
    assert_eq!(
        c.outcode_steps
            .iter()
            .map(|v| v.decision)
            .collect::<Vec<_>>(),
        vec![OutcodeDecision::ClipFrom, OutcodeDecision::TrivialReject]
    );
}

/// Window [0, 1]²; P1 = (−1, 0.5), P2 = (2, 0): `α_L` = 1/3, P = (0, 1/3); `α_R` = 2/3,
/// P = (1, 1/6). Thirds and sixths stay exact.
#[test]
fn thirds_stay_exact() {
    let w = [q("0"), q("0"), q("1"), q("1")];
    for method in [LineMethod::Outcode, LineMethod::LiangBarsky] {
        let c = run(w.clone(), p("-1", "0.5"), p("2", "0"), method);
        assert_eq!(c.visible, Some([p("0", "1/3"), p("1", "1/6")]));
    }
}

#[test]
fn bad_input_is_refused() {
    let e = clip_line(&LineClipInput {
        window: [q("1"), q("-1"), q("-1"), q("1")],
        ..LineClipInput::default()
    })
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "window: x_max (-1) must be greater than x_min (1)"
    );
}

#[test]
fn presets_run() {
    for (key, input) in line_presets() {
        for method in [LineMethod::Outcode, LineMethod::LiangBarsky] {
            let c = clip_line(&LineClipInput {
                method,
                ..input.clone()
            })
            .unwrap();
            assert!(!c.trace.steps.is_empty(), "{key}");
            assert!(
                crate::i18n::template(key, crate::Lang::De).is_some(),
                "{key}"
            );
        }
    }
}
