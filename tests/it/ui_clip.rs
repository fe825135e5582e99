//! UI tests of the line clipping panel with `egui_kittest`: stepping, switching the method,
//! dragging an endpoint, switching the language; snapshots.

use cg_core::clip::{LineMethod, LineStatus};
use cg_core::{Lang, Rational};
use cg_workbench::WorkbenchApp;
use cg_workbench::panels::PanelId;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;

use crate::common::{app, click_radio, harness};

fn q(s: &str) -> Rational {
    Rational::parse(s).expect("a number")
}

fn steps(h: &Harness<'static, WorkbenchApp>) -> usize {
    h.state()
        .panels
        .clip_line
        .run()
        .map_or(0, |r| r.trace.steps.len())
}

#[test]
fn clip_line_steps_with_keys() {
    let mut h = harness(app(Lang::De, PanelId::ClipLine));
    // NDC, P1 = (−2, −0.5), P2 = (2, 1.5): init; L: test, α, P1′; R: test, α, P2′; B: accept.
    assert_eq!(steps(&h), 8);
    h.key_press(egui::Key::ArrowRight);
    h.key_press(egui::Key::ArrowRight);
    h.key_press(egui::Key::ArrowRight);
    h.run_steps(2);
    assert_eq!(h.state().panels.clip_line.shell.player.step, 3);
    // Step 3 moves P1 onto L: α = (−1)/(−1 − 3) = 1/4, P1′ = (−1, 0).
    let frame = &h
        .state()
        .panels
        .clip_line
        .run()
        .expect("a valid run")
        .frames[3];
    assert_eq!(frame.from, [q("-1"), q("0")]);
    assert_eq!(frame.new_points[0], Some([q("-1"), q("0")]));
    h.key_press(egui::Key::End);
    h.run_steps(2);
    assert_eq!(h.state().panels.clip_line.shell.player.step, 7);
    let run = h.state().panels.clip_line.run().expect("a valid run");
    assert_eq!(run.frames[7].status, LineStatus::Accepted);
    assert_eq!(run.visible, Some([[q("-1"), q("0")], [q("1"), q("1")]]));
    h.key_press(egui::Key::Home);
    h.run_steps(2);
    assert_eq!(h.state().panels.clip_line.shell.player.step, 0);
}

#[test]
fn clip_line_switch_method() {
    let mut h = harness(app(Lang::En, PanelId::ClipLine));
    click_radio(&mut h, "Liang–Barsky");
    assert_eq!(
        h.state().panels.clip_line.input.method,
        LineMethod::LiangBarsky
    );
    // WEC, init, four rows (L, R, B, T), visible.
    assert_eq!(steps(&h), 7);
    let run = h.state().panels.clip_line.run().expect("a valid run");
    // L: q/p = −1/−4 = 1/4 (in), R: 3/4 = 3/4 (out), B: 0.5/−2 = −1/4, T: 1.5/2 = 3/4.
    assert_eq!(run.alpha_range, Some([q("1/4"), q("3/4")]));
    assert_eq!(run.visible, Some([[q("-1"), q("0")], [q("1"), q("1")]]));
    assert_eq!(h.state().panels.clip_line.shell.player.step, 0);
    click_radio(&mut h, "TBRL");
    // P1 = (−2, −0.5) is left of the window: L is the rightmost bit in TBRL.
    let run = h.state().panels.clip_line.run().expect("a valid run");
    let left = run.regions.iter().find(|r| r.bits == "0001");
    assert!(left.is_some_and(|r| r.x[0].is_none() && r.y == [Some(q("-1")), Some(q("1"))]));
    click_radio(&mut h, "Outcodes (Cohen–Sutherland)");
    assert_eq!(h.state().panels.clip_line.input.method, LineMethod::Outcode);
    assert_eq!(steps(&h), 8);
}

#[test]
fn clip_line_drag_endpoint_recomputes() {
    let mut h = harness(app(Lang::En, PanelId::ClipLine));
    let from = h
        .state()
        .panels
        .clip_line
        .shell
        .screen_of([2.0, 1.5])
        .expect("canvas");
    let to = h
        .state()
        .panels
        .clip_line
        .shell
        .screen_of([1.5, -1.5])
        .expect("canvas");
    h.hover_at(from);
    h.drag_at(from);
    h.run_steps(1);
    for k in 1..=6 {
        h.hover_at(from + (to - from) * (k as f32 / 6.0));
        h.run_steps(1);
    }
    h.drop_at(to);
    h.run_steps(3);
    assert_eq!(h.state().panels.clip_line.input.to, [q("1.5"), q("-1.5")]);
    // (−2, −0.5) → (1.5, −1.5), direction (3.5, −1): at x = −1, α = 1/3.5 = 2/7 and
    // y = −0.5 − 2/7 = −11/14; at y = −1, α = 0.5/1 = 1/2 and x = −2 + 1.75 = −0.25.
    let run = h.state().panels.clip_line.run().expect("a valid run");
    assert_eq!(
        run.visible,
        Some([[q("-1"), q("-11/14")], [q("-1/4"), q("-1")]])
    );
    // The player shows the outcome while dragging.
    assert_eq!(h.state().panels.clip_line.shell.player.step, steps(&h) - 1);
}

#[test]
fn clip_line_language_switch_and_snapshots() {
    let mut h = harness(app(Lang::De, PanelId::ClipLine));
    assert!(h.query_by_label("Erklärung").is_some());
    assert!(h.query_by_label("7.1  Linien-Clipping").is_some());
    // The α step of the clip against L.
    for _ in 0..2 {
        h.key_press(egui::Key::ArrowRight);
    }
    h.run_steps(3);
    h.snapshot("clip_line_de");
    h.get_by_label("EN").click();
    h.run_steps(3);
    assert_eq!(h.state().settings.lang, Lang::En);
    assert!(h.query_by_label("Explanation").is_some());
    assert!(h.query_by_label("7.1  Line clipping").is_some());
    h.key_press(egui::Key::End);
    h.run_steps(3);
    h.snapshot("clip_line_en");
}
