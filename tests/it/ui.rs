//! UI tests of the panels with `egui_kittest`: stepping, jumping, typing, dragging, switching the
//! language; snapshots of what was judged good in a real window.

use cg_core::Lang;
use cg_workbench::panels::PanelId;
use egui_kittest::kittest::Queryable as _;

use crate::common::{app, harness};

#[test]
fn bresenham_steps_with_keys_and_buttons() {
    let mut h = harness(app(Lang::De, PanelId::Bresenham));
    let len = h
        .state()
        .panels
        .bresenham
        .run()
        .map_or(0, |r| r.trace.steps.len());
    // (1,1) → (11,5): 4 setup steps, 3 per further pixel.
    assert_eq!(len, 4 + 3 * 10);
    h.key_press(egui::Key::ArrowRight);
    h.key_press(egui::Key::ArrowRight);
    h.run_steps(2);
    assert_eq!(h.state().panels.bresenham.shell.player.step, 2);
    h.key_press(egui::Key::End);
    h.run_steps(2);
    assert_eq!(h.state().panels.bresenham.shell.player.step, len - 1);
    h.key_press(egui::Key::ArrowLeft);
    h.run_steps(2);
    assert_eq!(h.state().panels.bresenham.shell.player.step, len - 2);
    h.get_by_label("⏮").click();
    h.run_steps(2);
    assert_eq!(h.state().panels.bresenham.shell.player.step, 0);
    // Show a test of the midpoint: step 4 tests M = (2, 1.5) with d = 2·4 − 10 = −2.
    for _ in 0..4 {
        h.get_by_label("⏵⏵").click();
        h.run_steps(1);
    }
    assert_eq!(h.state().panels.bresenham.shell.player.step, 4);
    h.run_steps(2);
    h.snapshot("bresenham_de");
}

#[test]
fn bresenham_table_row_click_jumps() {
    let mut h = harness(app(Lang::En, PanelId::Bresenham));
    // The midpoint column holds a different value in every row: click row 3's.
    let m = h
        .state()
        .panels
        .bresenham
        .run()
        .map(|r| r.trace.table.rows[3].cells[3].format(4))
        .unwrap_or_default();
    assert_eq!(m, "(5, 2.5)");
    // The lesson pane shows a worked table too: take the cell of the trace table (leftmost).
    let cell = h
        .get_all_by_label(&m)
        .min_by(|a, b| a.rect().min.x.total_cmp(&b.rect().min.x));
    cell.expect("a cell with the midpoint").click();
    h.run_steps(3);
    let run = h.state().panels.bresenham.run().map(|r| r.trace.clone());
    let trace = run.expect("trace");
    let step = h.state().panels.bresenham.shell.player.step;
    let row = trace.steps[step].row;
    assert_eq!(row, Some(3), "the clicked row is current");
    assert_eq!(trace.table.rows[3].step, Some(step));
    assert_eq!(trace.table.rows[3].cells[1], cg_core::Value::Int(4));
}

#[test]
fn bresenham_drag_endpoint_recomputes() {
    let mut h = harness(app(Lang::En, PanelId::Bresenham));
    let from = h
        .state()
        .panels
        .bresenham
        .screen_of([11, 5])
        .expect("canvas shown");
    let to = h
        .state()
        .panels
        .bresenham
        .screen_of([9, 7])
        .expect("canvas shown");
    h.hover_at(from);
    h.drag_at(from);
    h.run_steps(1);
    for k in 1..=6 {
        let t = k as f32 / 6.0;
        h.hover_at(from + (to - from) * t);
        h.run_steps(1);
    }
    h.drop_at(to);
    h.run_steps(3);
    assert_eq!(h.state().panels.bresenham.input.to, [9, 7]);
    let pixels = h
        .state()
        .panels
        .bresenham
        .run()
        .map(|r| r.pixels.clone())
        .unwrap_or_default();
    // (1,1) → (9,7): Dx = 8 ≥ Dy = 6, so 9 pixels ending at the new endpoint.
    assert_eq!(pixels.len(), 9);
    assert_eq!(pixels.last(), Some(&[9, 7]));
}

#[test]
fn bresenham_language_switch_and_snapshot() {
    let mut h = harness(app(Lang::De, PanelId::Bresenham));
    assert!(h.query_by_label("Erklärung").is_some());
    h.get_by_label("EN").click();
    h.run_steps(3);
    assert_eq!(h.state().settings.lang, Lang::En);
    assert!(h.query_by_label("Explanation").is_some());
    assert!(h.query_by_label("Erklärung").is_none());
    h.key_press(egui::Key::End);
    h.run_steps(3);
    h.snapshot("bresenham_en");
}

#[test]
fn wtv_type_a_number() {
    let mut h = harness(app(Lang::En, PanelId::Wtv));
    let field = h.get_by_label("x_max^V");
    field.focus();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    field.type_text("800");
    h.run_steps(2);
    h.key_press(egui::Key::Enter);
    h.run_steps(3);
    assert_eq!(
        h.state().panels.wtv.input.viewport[2],
        cg_core::Rational::int(800)
    );
    let trace = h.state().wtv_trace_json();
    // Window [-1,3] × [-1,2] onto [0,800] × [0,300]: s_x = 200, P2 = (2, 1.5) ↦ (600, 250).
    assert_eq!(
        trace["result"]["points"][1],
        serde_json::json!([600.0, 250.0])
    );
    assert_eq!(trace["result"]["aspect_equal"], serde_json::json!(false));
}

#[test]
fn wtv_snapshots_both_languages() {
    let mut h = harness(app(Lang::De, PanelId::Wtv));
    h.key_press(egui::Key::End);
    h.run_steps(3);
    h.snapshot("wtv_de");
    h.get_by_label("EN").click();
    h.run_steps(3);
    h.snapshot("wtv_en");
}

#[test]
fn wtv_drag_point() {
    let mut h = harness(app(Lang::En, PanelId::Wtv));
    let from = h
        .state()
        .panels
        .wtv
        .shell
        .screen_of([2.0, 1.5])
        .expect("canvas shown");
    let to = h
        .state()
        .panels
        .wtv
        .shell
        .screen_of([1.0, -0.5])
        .expect("canvas shown");
    h.hover_at(from);
    h.drag_at(from);
    h.run_steps(1);
    for k in 1..=5 {
        h.hover_at(from + (to - from) * (k as f32 / 5.0));
        h.run_steps(1);
    }
    h.drop_at(to);
    h.run_steps(3);
    let p = &h.state().panels.wtv.input.points[1];
    assert_eq!(
        p,
        &[
            cg_core::Rational::int(1),
            cg_core::Rational::parse("-0.5").unwrap()
        ]
    );
}

#[test]
fn navigation_switches_panel() {
    let mut h = harness(app(Lang::En, PanelId::Bresenham));
    h.get_by_label("7.2  Window to viewport").click();
    h.run_steps(3);
    assert_eq!(h.state().settings.panel, PanelId::Wtv);
}

#[test]
fn the_presets_combo_names_the_loaded_preset_until_the_input_changes() {
    use egui::accesskit::Role;
    let presets = cg_core::bresenham::presets();
    let (key, input) = presets[2];
    for lang in [Lang::En, Lang::De] {
        let mut a = app(lang, PanelId::Bresenham);
        a.panels.bresenham.input = input;
        let mut h = harness(a);
        let name = cg_core::i18n::text(key, lang);
        assert!(
            h.query_all_by_role(Role::ComboBox)
                .any(|n| n.value().as_deref() == Some(name.as_str())),
            "the combo shows {name}"
        );
        h.state_mut().panels.bresenham.input.to[0] += 1;
        h.run_steps(2);
        let own = lang.pick("own input", "eigene Eingabe");
        assert!(
            h.query_all_by_role(Role::ComboBox)
                .any(|n| n.value().as_deref() == Some(own)),
            "the combo shows {own}"
        );
    }
}
