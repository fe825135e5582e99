//! UI tests of the scanline fill panel with `egui_kittest`: stepping, switching the rule and the
//! teaching mode, adding a vertex by a click, dragging and deleting one, a preset, the language
//! switch; snapshots.

use cg_core::Lang;
use cg_core::scanline::{EXAM_POLYGON, PITFALL_QUAD, Removal, Rule};
use cg_workbench::WorkbenchApp;
use cg_workbench::panels::PanelId;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;

use crate::common::{click_radio, harness};

fn app(lang: Lang) -> WorkbenchApp {
    let mut app = WorkbenchApp::default();
    app.settings.lang = lang;
    app.settings.panel = PanelId::Scanline;
    app
}

fn steps(h: &Harness<'static, WorkbenchApp>) -> usize {
    h.state()
        .panels
        .scanline
        .run()
        .map_or(0, |r| r.trace.steps.len())
}

/// The spans of scanline y in the current run.
fn spans(h: &Harness<'static, WorkbenchApp>, y: i64) -> Vec<[i64; 2]> {
    h.state()
        .panels
        .scanline
        .run()
        .and_then(|r| r.row(y))
        .map(|r| r.spans.clone())
        .unwrap_or_default()
}

fn pixel_count(h: &Harness<'static, WorkbenchApp>) -> u64 {
    h.state().panels.scanline.run().map_or(0, |r| r.pixel_count)
}

/// A click of `button` at grid point `p` of the canvas.
fn click_grid(h: &mut Harness<'static, WorkbenchApp>, p: [i64; 2], button: egui::PointerButton) {
    let at = h
        .state()
        .panels
        .scanline
        .screen_of(p)
        .expect("the canvas was drawn");
    h.hover_at(at);
    h.run_steps(1);
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos: at,
            button,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
        h.run_steps(1);
    }
    h.remove_cursor();
    h.run_steps(3);
}

/// Opens the preset list and picks `name` (the lesson pane names the presets too).
fn choose_preset(h: &mut Harness<'static, WorkbenchApp>, name: &str) {
    h.get_by_role(egui::accesskit::Role::ComboBox).click();
    h.run_steps(2);
    h.get_by_role_and_label(egui::accesskit::Role::Button, name)
        .click();
}

#[test]
fn scanline_steps_with_keys() {
    let mut h = harness(app(Lang::De));
    assert!(h.query_by_label("7.4  Scanline-Polygonfüllung").is_some());
    assert_eq!(h.state().panels.scanline.vertices, EXAM_POLYGON.to_vec());
    // The exam polygon spans the scanlines 1 … 7.
    assert_eq!(steps(&h), 7);
    assert!(h.query_by_label("AET bei y = 1").is_some());
    h.key_press(egui::Key::ArrowRight);
    h.key_press(egui::Key::ArrowRight);
    h.run_steps(3);
    assert_eq!(h.state().panels.scanline.shell.player.step, 2);
    // y = 3 takes in edges 4 and 3 at (6, 3); sorted AET 5, 4, 3, 2 with p_x 3, 5, 6, 9.
    let run = h.state().panels.scanline.run().expect("a valid run");
    let row = &run.rows[2];
    assert_eq!(row.y, 3);
    assert_eq!(row.taken_in, vec![4, 3]);
    let aet: Vec<(usize, Option<i64>)> = row.aet.iter().map(|a| (a.id, a.px)).collect();
    assert_eq!(
        aet,
        vec![(5, Some(3)), (4, Some(5)), (3, Some(6)), (2, Some(9))]
    );
    assert_eq!(row.spans, vec![[3, 5], [6, 9]]);
    // The AET table of the panel shows this scanline, s_x written x + k/Δy.
    assert!(h.query_by_label("AET bei y = 3").is_some());
    assert!(h.query_by_label(" 2 + 2/6").is_some());
    assert!(h.query_by_label(" 9 + 2/4").is_some());
    h.key_press(egui::Key::End);
    h.run_steps(3);
    assert_eq!(h.state().panels.scanline.shell.player.step, 6);
    assert!(h.query_by_label("AET bei y = 7").is_some());
    h.key_press(egui::Key::Home);
    h.run_steps(3);
    assert_eq!(h.state().panels.scanline.shell.player.step, 0);
}

#[test]
fn scanline_rule_and_teaching_mode_change_the_pixels() {
    let mut h = harness(app(Lang::En));
    h.key_press(egui::Key::ArrowRight);
    h.run_steps(3);
    // Half-open: 27 pixels, row 1 stops before (8, 1) on the right edge 2.
    assert_eq!(pixel_count(&h), 27);
    assert_eq!(spans(&h, 1), vec![[2, 7]]);
    click_radio(&mut h, "closed");
    assert_eq!(h.state().panels.scanline.rule, Rule::Closed);
    // Closed: (8, 1), the top vertex (11, 5) and (3, 7) come in: 30 pixels.
    assert_eq!(pixel_count(&h), 30);
    assert_eq!(spans(&h, 1), vec![[2, 8]]);
    assert_eq!(spans(&h, 7), vec![[3, 3]]);
    // The rule keeps the scanline shown.
    assert_eq!(h.state().panels.scanline.shell.player.step, 1);
    click_radio(&mut h, "half-open");
    assert_eq!(pixel_count(&h), 27);

    // The pitfall quad in the teaching mode: row 6 loses all its pixels.
    h.state_mut().panels.scanline.vertices = PITFALL_QUAD.to_vec();
    h.run_steps(3);
    assert_eq!(spans(&h, 6), vec![[1, 15]]);
    h.get_by_label("remove after drawing (teaching mode)")
        .click();
    h.run_steps(3);
    assert_eq!(h.state().panels.scanline.removal, Removal::AfterDrawing);
    assert_eq!(spans(&h, 6), Vec::<[i64; 2]>::new());
    let run = h.state().panels.scanline.run().expect("a valid run");
    let ys: Vec<i64> = run.differences.iter().map(|d| d.y).collect();
    assert_eq!(ys, vec![6]);
    assert_eq!(run.differences[0].missing, vec![[1, 15]]);
}

#[test]
fn scanline_click_adds_drag_moves_right_click_deletes() {
    let mut h = harness(app(Lang::En));
    // (13, 2) is nearest to edge 2 (8,1)–(11,5): the new vertex goes between P2 and P3.
    click_grid(&mut h, [13, 2], egui::PointerButton::Primary);
    assert_eq!(
        h.state().panels.scanline.vertices,
        vec![[2, 1], [8, 1], [13, 2], [11, 5], [6, 3], [3, 7]]
    );
    // The canvas edit shows the whole fill.
    assert_eq!(h.state().panels.scanline.shell.player.step, steps(&h) - 1);
    // Row 2 now reaches the new edge (8,1)–(13,2) at x = 13: span 3 … 12.
    assert_eq!(spans(&h, 2), vec![[3, 12]]);

    // Drag P6 = (3, 7) to (1, 9).
    let from = h.state().panels.scanline.screen_of([3, 7]).expect("canvas");
    let to = h.state().panels.scanline.screen_of([1, 9]).expect("canvas");
    h.hover_at(from);
    h.drag_at(from);
    h.run_steps(1);
    for k in 1..=6 {
        h.hover_at(from + (to - from) * (k as f32 / 6.0));
        h.run_steps(1);
    }
    h.drop_at(to);
    h.run_steps(3);
    assert_eq!(h.state().panels.scanline.vertices[5], [1, 9]);
    assert_eq!(steps(&h), 9, "the polygon now spans the scanlines 1 … 9");

    // A right click on P3 = (13, 2) deletes it again.
    click_grid(&mut h, [13, 2], egui::PointerButton::Secondary);
    assert_eq!(
        h.state().panels.scanline.vertices,
        vec![[2, 1], [8, 1], [11, 5], [6, 3], [1, 9]]
    );
}

#[test]
fn scanline_clear_click_and_close() {
    let mut h = harness(app(Lang::En));
    h.get_by_role_and_label(egui::accesskit::Role::Button, "Clear")
        .click();
    h.run_steps(3);
    assert!(h.state().panels.scanline.vertices.is_empty());
    assert!(h.state().panels.scanline.run().is_none());
    for p in [[2, 2], [10, 3], [6, 9]] {
        click_grid(&mut h, p, egui::PointerButton::Primary);
    }
    assert_eq!(
        h.state().panels.scanline.vertices,
        vec![[2, 2], [10, 3], [6, 9]]
    );
    assert!(
        h.state().panels.scanline.run().is_none(),
        "open: nothing filled"
    );
    // A click on P1 closes the polygon and starts at its first scanline.
    click_grid(&mut h, [2, 2], egui::PointerButton::Primary);
    assert!(h.state().panels.scanline.closed);
    assert_eq!(steps(&h), 8);
    assert_eq!(h.state().panels.scanline.shell.player.step, 0);
    // Row 2 holds only the bottom vertex (an empty pair); row 3 runs from edge 3 at
    // 2 + 4/7 to edge 2 at 10: pixels 3 … 9.
    assert_eq!(spans(&h, 2), Vec::<[i64; 2]>::new());
    assert_eq!(spans(&h, 3), vec![[3, 9]]);
}

#[test]
fn scanline_preset_and_gouraud() {
    let mut h = harness(app(Lang::En));
    choose_preset(&mut h, "Star (pentagram)");
    h.run_steps(3);
    assert_eq!(
        h.state().panels.scanline.vertices,
        vec![[10, 1], [15, 17], [2, 7], [18, 7], [5, 17]]
    );
    // Even-odd: the inner pentagon stays empty, row 10 has two spans.
    assert_eq!(spans(&h, 10).len(), 2);
    assert_eq!(h.state().panels.scanline.shell.player.step, 0);
    choose_preset(&mut h, "Gouraud square turned by 45°");
    h.run_steps(3);
    assert!(h.state().panels.scanline.gouraud);
    // The centre row runs from the white corner (1, 7) to the white corner (13, 7).
    let run = h.state().panels.scanline.run().expect("a valid run");
    let centre = run.colour_at(7, 7).expect("a colour");
    assert!(centre.iter().all(|c| (c - 1.0).abs() < 1e-9), "{centre:?}");
    // Turned by 90° about (7, 7) the diamond covers the same pixels, but now its black corners
    // lie on row 7: the centre, a fixed point of the turn, comes out black.
    h.get_by_role_and_label(egui::accesskit::Role::Button, "⟲ 90°")
        .click();
    h.run_steps(3);
    let run = h.state().panels.scanline.run().expect("a valid run");
    let centre = run.colour_at(7, 7).expect("a colour");
    assert!(centre.iter().all(|c| c.abs() < 1e-9), "turned: {centre:?}");
}

#[test]
fn scanline_language_switch_and_snapshots() {
    let mut h = harness(app(Lang::De));
    assert!(h.query_by_label("Erklärung").is_some());
    assert!(h.query_by_label("Kantentabelle (ET)").is_some());
    // y = 3 of the exam polygon: four AET entries, two spans.
    for _ in 0..2 {
        h.key_press(egui::Key::ArrowRight);
    }
    h.run_steps(3);
    h.snapshot("scanline_de");
    h.get_by_label("EN").click();
    h.run_steps(3);
    assert_eq!(h.state().settings.lang, Lang::En);
    assert!(h.query_by_label("Edge table (ET)").is_some());
    assert!(h.query_by_label("7.4  Scanline polygon fill").is_some());
    assert!(h.query_by_label("AET at y = 3").is_some());
    h.key_press(egui::Key::ArrowRight);
    h.run_steps(3);
    h.snapshot("scanline_en");
}

#[test]
fn scanline_export_holds_the_edited_tables() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let mut a = app(Lang::En);
    a.settings.export_dir = dir.path().display().to_string();
    let mut h = harness(a);
    // Insert (13, 2) into edge 2: the new edge 2 runs (8,1)–(13,2), Δx = 5, Δy = 1.
    click_grid(&mut h, [13, 2], egui::PointerButton::Primary);
    h.get_by_role_and_label(egui::accesskit::Role::Button, "💾 Export")
        .click();
    h.run_steps(3);
    h.get_by_label("Save trace").click();
    h.run_steps(3);
    let md = std::fs::read_to_string(dir.path().join("scanline.md")).expect("the export");
    assert!(md.contains("Edge table (ET)"), "{md}");
    // ID, x, k, y_min, y_max, dx, rx, Δy in the course's order.
    assert!(md.contains("| 2 | 8 | 0 | 1 | 2 | 5 | 0 | 1 |"), "{md}");
    assert!(md.contains("| 6 | 2 | 0 | 1 | 7 | 0 | 1 | 6 |"), "{md}");
    assert!(md.contains("Active edge table (AET) per scanline"), "{md}");
}
