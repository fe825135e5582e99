//! UI tests of the polygon clipping and the homogeneous clipping panels with `egui_kittest`:
//! stepping, window against convex clip polygon, a refused clip polygon, editing on the canvas,
//! a preset, switching the language; snapshots.

use cg_core::clip::{Edge, Orientation, ShCase};
use cg_core::{Lang, Rational};
use cg_workbench::WorkbenchApp;
use cg_workbench::panels::PanelId;
use cg_workbench::panels::clip_homogeneous::PrimitiveKind;
use cg_workbench::panels::clip_polygon::ClipKind;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;

use crate::common::{app, click_radio, harness};

fn q(s: &str) -> Rational {
    Rational::parse(s).expect("a number")
}

fn p(x: &str, y: &str) -> [Rational; 2] {
    [q(x), q(y)]
}

fn press(h: &mut Harness<'static, WorkbenchApp>, key: egui::Key, times: usize) {
    for _ in 0..times {
        h.key_press(key);
    }
    h.run_steps(2);
}

/// A drag on the canvas from model point `from` to `to`, in small moves.
fn drag_poly(h: &mut Harness<'static, WorkbenchApp>, from: [f64; 2], to: [f64; 2]) {
    let a = h
        .state()
        .panels
        .clip_polygon
        .shell
        .screen_of(from)
        .expect("canvas");
    let b = h
        .state()
        .panels
        .clip_polygon
        .shell
        .screen_of(to)
        .expect("canvas");
    h.hover_at(a);
    h.drag_at(a);
    h.run_steps(1);
    for k in 1..=6 {
        h.hover_at(a + (b - a) * (k as f32 / 6.0));
        h.run_steps(1);
    }
    h.drop_at(b);
    h.run_steps(3);
}

fn has_label(h: &Harness<'static, WorkbenchApp>, label: &str) -> bool {
    h.query_all_by_label(label).next().is_some()
}

#[test]
fn clip_polygon_steps_through_edges_and_pairs() {
    let mut h = harness(app(Lang::De, PanelId::ClipPolygon));
    let len = |h: &Harness<'static, WorkbenchApp>| {
        h.state()
            .panels
            .clip_polygon
            .run()
            .map_or(0, |r| r.trace.steps.len())
    };
    // Set-up, L (start, 3 pairs, end), R (5), B (start, 4 pairs, end), T (6), result.
    assert_eq!(len(&h), 1 + 5 + 5 + 6 + 6 + 1);
    // Step 8 is R's second pair (A, B): in → out, α = 1.5/2.5 = 3/5, I = (1, −0.2).
    press(&mut h, egui::Key::ArrowRight, 8);
    assert_eq!(h.state().panels.clip_polygon.shell.player.step, 8);
    {
        let run = h.state().panels.clip_polygon.run().expect("a valid run");
        let fr = run.frames[8];
        assert_eq!((fr.stage, fr.pair, fr.emitted), (Some(1), Some(1), 2));
        let pair = &run.stages[1].pairs[1];
        assert_eq!(
            (pair.s.clone(), pair.e.clone()),
            (p("-0.5", "-0.5"), p("2", "0"))
        );
        assert_eq!(pair.case, ShCase::InOut);
        assert_eq!(pair.alpha, Some(q("3/5")));
        assert_eq!(pair.intersection, Some(p("1", "-0.2")));
    }
    // The lists below the canvas: R's input list and two of its four output vertices.
    assert!(has_label(&h, "Eingabeliste von R"));
    assert!(has_label(&h, "wec = 1 − x"));
    assert!(has_label(&h, "Ausgabeliste von R (2 / 4)"));
    // One more: (B, C) out → in writes I = (1, 1) and C.
    press(&mut h, egui::Key::ArrowRight, 1);
    assert!(has_label(&h, "Ausgabeliste von R (4 / 4)"));
    press(&mut h, egui::Key::End, 1);
    let run = h.state().panels.clip_polygon.run().expect("a valid run");
    assert_eq!(h.state().panels.clip_polygon.shell.player.step, len(&h) - 1);
    assert_eq!(
        run.polygon,
        vec![
            p("-0.2", "1"),
            p("-0.5", "-0.5"),
            p("1", "-0.2"),
            p("1", "1")
        ]
    );
    assert_eq!(run.area, q("1.8"));
    assert!(has_label(&h, "geclipptes Polygon (A = 1.8)"));
}

#[test]
fn clip_polygon_window_against_convex_polygon() {
    let mut h = harness(app(Lang::En, PanelId::ClipPolygon));
    click_radio(&mut h, "Convex clip polygon Q");
    assert_eq!(h.state().panels.clip_polygon.kind, ClipKind::Convex);
    {
        let run = h.state().panels.clip_polygon.run().expect("a valid run");
        let labels: Vec<&str> = run.edges.iter().map(|e| e.label.as_str()).collect();
        assert_eq!(labels, ["Q1Q2", "Q2Q3", "Q3Q4", "Q4Q5", "Q5Q6", "Q6Q1"]);
        assert_eq!(run.orientation, Some(Orientation::CounterClockwise));
        // Q1Q2 from (1, 0) to (0.5, 1): n = (Δy, −Δx) = (1, 0.5), wec = −x − 0.5y + 1.
        assert_eq!(run.edges[0].normal, p("1", "0.5"));
        assert_eq!(run.edges[0].formula, "−x − 0.5y + 1");
        // Every vertex of the result lies inside every clip edge.
        assert!(run.polygon.len() >= 3);
        for v in &run.polygon {
            for e in &run.edges {
                assert!(e.wec(v).expect("exact") >= Rational::ZERO);
            }
        }
    }
    let area_ccw = h.state().panels.clip_polygon.run().map(|r| r.area.clone());
    // The orientation is the canvas's banner and the explanation's first words.
    assert!(
        h.query_all_by_label_contains("counter-clockwise (2·area")
            .next()
            .is_some()
    );
    assert!(has_label(
        &h,
        "either vertex order: found from the signed area"
    ));
    // The other vertex order: the normals turn, the result stays.
    h.get_by_label("⇄ Reverse Q").click();
    h.run_steps(3);
    let run = h.state().panels.clip_polygon.run().expect("a valid run");
    assert_eq!(run.orientation, Some(Orientation::Clockwise));
    assert_eq!(run.edges[0].label, "Q1Q2");
    assert_eq!(Some(run.area.clone()), area_ccw);
    // Back to the window: L, R, B, T and the worked example's area.
    click_radio(&mut h, "Window (L, R, B, T)");
    let run = h.state().panels.clip_polygon.run().expect("a valid run");
    let labels: Vec<&str> = run.edges.iter().map(|e| e.label.as_str()).collect();
    assert_eq!(labels, ["L", "R", "B", "T"]);
    assert_eq!(run.area, q("1.8"));
}

#[test]
fn clip_polygon_refuses_a_non_convex_clip_polygon() {
    let mut h = harness(app(Lang::En, PanelId::ClipPolygon));
    click_radio(&mut h, "Convex clip polygon Q");
    // Drag Q1 = (1, 0) of the hexagon into its centre: a dent.
    drag_poly(&mut h, [1.0, 0.0], [0.0, 0.0]);
    assert_eq!(h.state().panels.clip_polygon.clip_polygon[0], p("0", "0"));
    assert!(h.state().panels.clip_polygon.run().is_none());
    // Q1Q2 runs from (0, 0) to (0.5, 1); Q6 = (0.5, −1) lies outside its line.
    let msg = "⚠ the clip polygon is not convex: Q6 lies outside the line through its edge Q1Q2; Sutherland–Hodgman needs a convex clip polygon";
    assert!(h.query_by_label(msg).is_some());
    h.get_by_label("DE").click();
    h.run_steps(3);
    assert!(
        h.query_by_label_contains("das Clip-Polygon ist nicht konvex: Q6 liegt außerhalb")
            .is_some()
    );
    // Dragged back, Q is convex again.
    drag_poly(&mut h, [0.0, 0.0], [1.0, 0.0]);
    assert!(h.state().panels.clip_polygon.run().is_some());
    assert!(
        h.query_by_label_contains("das Clip-Polygon ist nicht konvex:")
            .is_none()
    );
}

#[test]
fn clip_polygon_drag_add_and_delete_vertices() {
    let mut h = harness(app(Lang::En, PanelId::ClipPolygon));
    // P2 = (2, 0) → (0.5, −0.5): the triangle (−0.5, −0.5), (0.5, −0.5), (0, 2) loses its tip
    // above y = 1: area 1 · 2.5 / 2 − 0.4² · 1.25 = 1.25 − 0.2 = 1.05.
    drag_poly(&mut h, [2.0, 0.0], [0.5, -0.5]);
    assert_eq!(h.state().panels.clip_polygon.subject[1], p("0.5", "-0.5"));
    let run = h.state().panels.clip_polygon.run().expect("a valid run");
    assert_eq!(run.area, q("1.05"));
    assert!(run.polygon.contains(&p("0.2", "1")) && run.polygon.contains(&p("-0.2", "1")));
    // The canvas shows the outcome.
    assert_eq!(
        h.state().panels.clip_polygon.shell.player.step,
        run.trace.steps.len() - 1
    );
    // A click on empty canvas adds P4.
    let at = h
        .state()
        .panels
        .clip_polygon
        .shell
        .screen_of([0.8, 0.6])
        .expect("canvas");
    h.hover_at(at);
    h.drag_at(at);
    h.run_steps(1);
    h.drop_at(at);
    h.run_steps(3);
    let subject = &h.state().panels.clip_polygon.subject;
    assert_eq!(subject.len(), 4);
    assert_eq!(subject[3], p("0.8", "0.6"));
    // P4 = (0.8, 0.6) adds the triangle P2 P3 P4 … inside the window the quadrilateral
    // (−0.5, −0.5), (0.5, −0.5), (0, 2), (0.8, 0.6) is still clipped at T only.
    let run = h.state().panels.clip_polygon.run().expect("a valid run");
    assert_eq!(run.stages[3].input.len(), 4);
    // A right click on P4 deletes it again.
    h.event(egui::Event::PointerButton {
        pos: at,
        button: egui::PointerButton::Secondary,
        pressed: true,
        modifiers: egui::Modifiers::NONE,
    });
    h.run_steps(1);
    h.event(egui::Event::PointerButton {
        pos: at,
        button: egui::PointerButton::Secondary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    h.run_steps(3);
    assert_eq!(h.state().panels.clip_polygon.subject.len(), 3);
    assert_eq!(
        h.state().panels.clip_polygon.run().map(|r| r.area.clone()),
        Some(q("1.05"))
    );
}

#[test]
fn clip_homogeneous_preset_through_the_near_plane() {
    let mut h = harness(app(Lang::De, PanelId::ClipHomogeneous));
    h.get_by_role_and_label(egui::accesskit::Role::ComboBox, "Beispiele")
        .click();
    h.run_steps(2);
    h.get_by_label("Ein Dreieck durch die vordere Ebene")
        .click();
    h.run_steps(3);
    let panel = &h.state().panels.clip_homogeneous;
    assert_eq!(panel.kind, PrimitiveKind::Triangle);
    assert_eq!(panel.vertices[1], [q("0.5"), q("0"), q("-3"), q("1")]);
    assert_eq!(panel.shell.player.step, 0);
    let run = panel.run().expect("a valid run");
    // WEC of B: w+z = 1 − 3 = −2 < 0: outside N only.
    assert_eq!(
        run.wec[1],
        [q("1.5"), q("0.5"), q("1"), q("1"), q("-2"), q("4")]
    );
    let ndc: Vec<[Rational; 3]> = run.clipped.iter().filter_map(|c| c.ndc.clone()).collect();
    assert_eq!(
        ndc,
        vec![
            [q("0"), q("1/4"), q("-1")],
            [q("0"), q("0"), q("0")],
            [q("1/6"), q("0"), q("-1")],
        ]
    );
    // The first pair of N: (C, A) out → in at α = 1/3; the left view follows to z–w.
    let target = run
        .frames
        .iter()
        .position(|fr| fr.plane == Some(Edge::N) && fr.polygon.is_some_and(|pf| pf.pair == Some(0)))
        .expect("a step of N");
    assert_eq!(run.stages[4].pairs[0].alpha, Some(q("1/3")));
    press(&mut h, egui::Key::ArrowRight, target);
    assert_eq!(h.state().panels.clip_homogeneous.shell.player.step, target);
    assert_eq!(h.state().panels.clip_homogeneous.shown_axis(target), 2);
    // The WEC table: its N column, and B divided first, outside the cube.
    assert!(has_label(&h, "w+z"));
    assert!(h.query_by_label("(0.5, 0, -3)").is_some());
    // A segment instead: six Liang–Barsky rows, then the divide.
    click_radio(&mut h, "Strecke");
    let run = h
        .state()
        .panels
        .clip_homogeneous
        .run()
        .expect("a valid run");
    assert_eq!(run.lb_rows.len(), 6);
    assert_eq!(
        h.state().panels.clip_homogeneous.kind,
        PrimitiveKind::Segment
    );
}

#[test]
fn clip_homogeneous_vertex_behind_the_eye() {
    let mut h = harness(app(Lang::En, PanelId::ClipHomogeneous));
    h.get_by_role_and_label(egui::accesskit::Role::ComboBox, "Presets")
        .click();
    h.run_steps(2);
    h.get_by_label("A triangle with a vertex behind the eye")
        .click();
    h.run_steps(3);
    assert!(has_label(&h, "w ≤ 0: behind the eye"));
    press(&mut h, egui::Key::End, 1);
    let run = h
        .state()
        .panels
        .clip_homogeneous
        .run()
        .expect("a valid run");
    assert!(run.visible);
    for c in &run.clipped {
        assert!(c.clip[3] > Rational::ZERO);
    }
    // C = (0, 0.5, 0, −1) divided first lands at (0, −0.5, 0), inside the square.
    assert_eq!(run.divided_first[2], Some([q("0"), q("-0.5"), q("0")]));
    assert!(has_label(&h, "(0, -0.5, 0)  ⚠ in the cube, yet outside"));
}

#[test]
fn clip_polygon_and_homogeneous_language_switch_and_snapshots() {
    let mut h = harness(app(Lang::De, PanelId::ClipPolygon));
    assert!(h.query_by_label("7.1  Polygon-Clipping").is_some());
    assert!(h.query_by_label("7.1  Homogenes Clipping").is_some());
    // R's (A, B): in → out.
    press(&mut h, egui::Key::ArrowRight, 8);
    h.snapshot("clip_polygon_de");
    h.get_by_label("EN").click();
    h.run_steps(3);
    assert_eq!(h.state().settings.lang, Lang::En);
    assert!(h.query_by_label("7.1  Polygon clipping").is_some());
    assert!(has_label(&h, "Output list of R (2 / 4)"));
    click_radio(&mut h, "Convex clip polygon Q");
    press(&mut h, egui::Key::ArrowRight, 9);
    h.snapshot("clip_polygon_en");

    h.get_by_label("7.1  Homogeneous clipping").click();
    h.run_steps(3);
    assert_eq!(h.state().settings.panel, PanelId::ClipHomogeneous);
    // The worked example at R's second pair (A, B): in → out.
    let target = h
        .state()
        .panels
        .clip_homogeneous
        .run()
        .and_then(|r| {
            r.frames.iter().position(|fr| {
                fr.plane == Some(Edge::R) && fr.polygon.is_some_and(|pf| pf.pair == Some(1))
            })
        })
        .expect("a step of R");
    press(&mut h, egui::Key::ArrowRight, target);
    h.snapshot("clip_homogeneous_en");
    h.get_by_label("DE").click();
    h.run_steps(3);
    assert!(h.query_by_label("Erklärung").is_some());
    press(&mut h, egui::Key::End, 1);
    h.snapshot("clip_homogeneous_de");
}

#[test]
fn clip_homogeneous_switching_the_primitive_at_the_last_step() {
    // Each switch happens at the last step of the previous primitive, whose run has a
    // different number of vertices, steps and table rows: the panel must draw the new run.
    let mut h = harness(app(Lang::En, PanelId::ClipHomogeneous));
    for (label, kind, vertices) in [
        ("Point", PrimitiveKind::Point, 1),
        ("Triangle", PrimitiveKind::Triangle, 3),
        ("Segment", PrimitiveKind::Segment, 2),
        ("Point", PrimitiveKind::Point, 1),
        ("Segment", PrimitiveKind::Segment, 2),
        ("Triangle", PrimitiveKind::Triangle, 3),
    ] {
        press(&mut h, egui::Key::End, 1);
        assert!(
            h.state().panels.clip_homogeneous.shell.player.step > 0,
            "at the end before {label}"
        );
        click_radio(&mut h, label);
        let panel = &h.state().panels.clip_homogeneous;
        assert_eq!(panel.kind, kind);
        assert_eq!(
            panel.shell.player.step, 0,
            "a new primitive starts at step 0"
        );
        let run = panel.run().expect("a valid run");
        assert_eq!(run.vertices.len(), vertices);
        assert_eq!(run.wec.len(), vertices);
        // The WEC strip shows a row per vertex of the new primitive.
        let names: &[&str] = match kind {
            PrimitiveKind::Point => &["P"],
            PrimitiveKind::Segment => &["P1", "P2"],
            PrimitiveKind::Triangle => &["A", "B", "C"],
        };
        for name in names {
            assert!(has_label(&h, name), "row {name} for {label}");
        }
    }
}
