//! UI tests of the colour models panel with `egui_kittest`: editing RGB updates the other
//! models, switching the edited model and the target (a chain), entering a matrix (and a
//! singular one), out-of-range input, a grey, orbiting the 3D views, the language; snapshots.

// Typed numbers are compared exactly: "0.875" must arrive as 0.875.
#![allow(clippy::float_cmp)]

use cg_core::Lang;
use cg_core::colour::{ColourError, MatrixChoice, Model};
use cg_workbench::WorkbenchApp;
use cg_workbench::panels::PanelId;
use cg_workbench::panels::colour::ColourView;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;

use crate::common::harness;

fn app(lang: Lang) -> WorkbenchApp {
    let mut app = WorkbenchApp::default();
    app.settings.lang = lang;
    app.settings.panel = PanelId::Colour;
    app
}

#[track_caller]
fn assert_close(got: &[f64], want: &[f64], eps: f64) {
    assert!(
        got.len() == want.len() && got.iter().zip(want).all(|(a, b)| (a - b).abs() <= eps),
        "{got:?} vs {want:?}"
    );
}

/// Types `text` into the number field named `name` (a component or a matrix entry).
fn type_into(h: &mut Harness<'static, WorkbenchApp>, name: &str, text: &str) {
    let field = h.get_by_role_and_label(Role::TextInput, name);
    field.focus();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.get_by_role_and_label(Role::TextInput, name)
        .type_text(text);
    h.run_steps(2);
    h.key_press(egui::Key::Enter);
    h.run_steps(3);
}

/// The button of the model the colour is edited in.
fn edit_in(h: &mut Harness<'static, WorkbenchApp>, model: &str) {
    h.get_by_role_and_label(Role::Button, model).click();
    h.run_steps(3);
}

#[test]
fn colour_editing_rgb_updates_hls_and_hsv() {
    let mut h = harness(app(Lang::En));
    // The default: the exam colour RGB (0.8, 0.2, 0.4) → HLS (340°, 0.5, 0.6).
    assert_close(
        &h.state().panels.colour.run().expect("valid").value,
        &[340.0, 0.5, 0.6],
        1e-12,
    );
    type_into(&mut h, "R", "0.2");
    type_into(&mut h, "G", "0,6");
    assert_eq!(h.state().panels.colour.input.value, vec![0.2, 0.6, 0.4]);
    // By hand: max = G = 0.6, min = 0.2, L = 0.4, S = 0.4/0.8 = 0.5 (L ≤ 0.5),
    // H′ = 2 + (B − R)/Δ = 2 + 0.2/0.4 = 2.5, H = 150°; HSV: V = 0.6, S = 0.4/0.6.
    let all = h.state().panels.colour.all().clone();
    assert_close(&all.hls.expect("HLS"), &[150.0, 0.4, 0.5], 1e-12);
    assert_close(&all.hsv.expect("HSV"), &[150.0, 0.4 / 0.6, 0.6], 1e-12);
    assert_eq!(all.rgb255, Some([51, 153, 102]));
    // The table of every model shows them at four decimals.
    assert!(h.query_by_label("(150°, 0.4, 0.5)").is_some());
    assert!(h.query_by_label("(150°, 0.6667, 0.6)").is_some());
    // The traced conversion, step by step: the last step is the result.
    h.key_press(egui::Key::End);
    h.run_steps(2);
    let run = h.state().panels.colour.run().expect("valid");
    assert_eq!(
        h.state().panels.colour.player.step,
        run.trace.steps.len() - 1
    );
    assert_close(&run.value, &[150.0, 0.4, 0.5], 1e-12);
    // The line of S as on paper (L = 0.4 ≤ 0.5), and the decision for the hue's formula.
    assert!(
        h.query_by_label("S = (max − min)/(max + min) = (0.6 − 0.2)/(0.6 + 0.2) = 0.5")
            .is_some()
    );
    assert!(h.query_by_label_contains("argmax = ").is_some());
    // A slider moves in steps of 0.01.
    h.get_by_role_and_label(Role::Slider, "B").focus();
    h.key_press(egui::Key::ArrowRight);
    h.run_steps(3);
    assert_close(
        &h.state().panels.colour.input.value,
        &[0.2, 0.6, 0.41],
        1e-12,
    );
}

#[test]
fn colour_switching_the_conversion_path() {
    let mut h = harness(app(Lang::En));
    // Edit in HLS: the colour is converted, and the target HLS turns into RGB.
    edit_in(&mut h, "HLS");
    let c = &h.state().panels.colour;
    assert_eq!((c.input.from, c.input.to), (Model::Hls, Model::Rgb));
    assert_close(&c.input.value, &[340.0, 0.5, 0.6], 1e-9);
    let run = c.run().expect("valid");
    assert_close(&run.value, &[0.8, 0.2, 0.4], 1e-9);
    assert_eq!(run.path, vec![Model::Hls, Model::Rgb]);
    // Convert to xyY: a chain of three conversions.
    h.get_by_label("convert to").click();
    h.run_steps(2);
    h.get_all_by_role_and_label(Role::Button, "xyY")
        .max_by(|a, b| a.rect().min.y.total_cmp(&b.rect().min.y))
        .expect("the menu entry")
        .click();
    h.run_steps(3);
    let run = h.state().panels.colour.run().expect("valid");
    assert_eq!(
        run.path,
        vec![Model::Hls, Model::Rgb, Model::Xyz, Model::Xyy]
    );
    assert_eq!(run.legs.len(), 3);
    assert!(h.query_by_label("path: HLS → RGB → XYZ → xyY").is_some());
    // By hand with the CIE RGB matrix: X = 0.49·0.8 + 0.31·0.2 + 0.2·0.4 = 0.534,
    // Y = 0.17697·0.8 + 0.8124·0.2 + 0.01063·0.4 = 0.308308, Z = 0.01·0.2 + 0.99·0.4 = 0.398;
    // x = 0.534/1.240308, y = 0.308308/1.240308.
    assert_close(
        &run.value,
        &[0.534 / 1.240_308, 0.308_308 / 1.240_308, 0.308_308],
        1e-9,
    );
    let legs: Vec<String> = run
        .trace
        .table
        .rows
        .iter()
        .map(|r| r.cells[0].format(4))
        .collect();
    for leg in ["HLS → RGB", "RGB → XYZ", "XYZ → xyY"] {
        assert!(legs.iter().any(|l| l == leg), "{leg} missing in {legs:?}");
    }
    assert_eq!(h.state().panels.colour.player.step, 0);
}

#[test]
fn colour_custom_matrix_and_a_singular_one() {
    let mut h = harness(app(Lang::En));
    edit_in(&mut h, "XYZ");
    h.get_by_label("convert to").click();
    h.run_steps(2);
    // The menu entry lies below the row of model buttons.
    h.get_all_by_role_and_label(Role::Button, "RGB")
        .max_by(|a, b| a.rect().min.y.total_cmp(&b.rect().min.y))
        .expect("the menu entry")
        .click();
    h.run_steps(3);
    assert_eq!(h.state().panels.colour.input.to, Model::Rgb);
    type_into(&mut h, "X", "1");
    type_into(&mut h, "Y", "1");
    type_into(&mut h, "Z", "1");
    // White E gives R = G = B = 1 with the course's matrix.
    assert_close(
        &h.state().panels.colour.run().expect("valid").value,
        &[1.0, 1.0, 1.0],
        1e-9,
    );
    h.get_by_label("Matrix RGB ↔ XYZ").click();
    h.run_steps(2);
    assert_eq!(h.state().panels.colour.view, ColourView::Matrix);
    h.get_by_role_and_label(Role::RadioButton, "user-entered matrix")
        .click();
    h.run_steps(3);
    // The editor starts from the course's printed matrix; enter the misprint −0.875.
    type_into(&mut h, "m12", "-0.875");
    let c = &h.state().panels.colour;
    let MatrixChoice::Custom { matrix, .. } = c.input.matrix else {
        panic!("a custom matrix: {:?}", c.input.matrix);
    };
    assert_eq!(matrix[0], [2.3646, -0.875, -0.4681]);
    // White E → the row sums: R = 2.3646 − 0.875 − 0.4681 = 1.0215.
    let rgb = &c.run().expect("valid").value;
    assert_close(rgb, &[1.0215, -0.5152 + 1.4264 + 0.0888, 1.0], 1e-9);
    assert!(h.query_by_label_contains("≠ (1, 1, 1)").is_some());
    // A zero row makes it singular: refused with a message.
    for name in ["m31", "m32", "m33"] {
        type_into(&mut h, name, "0");
    }
    assert!(matches!(
        h.state().panels.colour.error(),
        Some(ColourError::Singular { .. })
    ));
    // Both in the panel's warning line and under the matrix.
    let shown = h
        .query_all_by_label(
            "⚠ the matrix is singular (det = 0), so it has no inverse: it is refused",
        )
        .count();
    assert_eq!(shown, 2);
}

#[test]
fn colour_out_of_range_input_and_grey() {
    let mut h = harness(app(Lang::De));
    type_into(&mut h, "R", "1.2");
    assert!(matches!(
        h.state().panels.colour.error(),
        Some(ColourError::OutOfRange { .. })
    ));
    assert!(
        h.query_by_label("⚠ RGB: R = 1.2 liegt außerhalb von [0, 1]")
            .is_some()
    );
    // Nothing is converted, so no trace; the typed text stays.
    assert!(h.state().panels.colour.run().is_none());
    assert_eq!(h.state().panels.colour.input.value[0], 1.2);
    // A grey: the hue is undefined, computed with 0.
    for name in ["R", "G", "B"] {
        type_into(&mut h, name, "0.5");
    }
    assert!(h.state().panels.colour.error().is_none());
    let all = h.state().panels.colour.all().clone();
    assert!(all.hue_undefined);
    assert_close(&all.hls.expect("HLS"), &[0.0, 0.5, 0.0], 1e-12);
    assert!(
        h.query_by_label("Grau: der Farbton H ist undefiniert; gerechnet mit H = 0")
            .is_some()
    );
}

#[test]
fn colour_orbit_the_3d_views() {
    let mut h = harness(app(Lang::En));
    h.get_by_label("Cube and cone").click();
    h.run_steps(3);
    assert_eq!(h.state().panels.colour.view, ColourView::Solids);
    let [Some(cube), Some(cone)] = h.state().panels.colour.solid_rects() else {
        panic!("both views shown");
    };
    assert!(cube.width() >= 140.0 && cone.left() > cube.right());
    let from = cube.center();
    let to = from + egui::vec2(-60.0, 20.0);
    h.hover_at(from);
    h.drag_at(from);
    h.run_steps(1);
    for k in 1..=6 {
        h.hover_at(from + (to - from) * (k as f32 / 6.0));
        h.run_steps(1);
    }
    h.drop_at(to);
    h.run_steps(3);
    // Dragging left turns the view by half a degree per point, down tilts it.
    let orbit = h.state().panels.colour.orbit;
    assert!(orbit[0] > 20.0 && orbit[1] > 4.0, "{orbit:?}");
    h.get_by_role_and_label(Role::RadioButton, "HSV").click();
    h.run_steps(3);
    assert_eq!(
        h.state().panels.colour.cone,
        cg_workbench::panels::colour::Cone::Hsv
    );
}

#[test]
fn colour_language_switch_and_snapshots() {
    let mut h = harness(app(Lang::De));
    assert!(h.query_by_label("1.2  Farbmodelle").is_some());
    assert!(h.query_by_label("Rechnung von Hand").is_some());
    // The step of S in the exam conversion.
    for _ in 0..4 {
        h.key_press(egui::Key::ArrowRight);
    }
    h.run_steps(3);
    assert_eq!(h.state().panels.colour.player.step, 4);
    h.snapshot("colour_de");
    h.get_by_label("EN").click();
    h.run_steps(3);
    assert_eq!(h.state().settings.lang, Lang::En);
    assert!(h.query_by_label("1.2  Colour models").is_some());
    assert!(h.query_by_label("Hand computation").is_some());
    assert!(h.query_by_label("Rechnung von Hand").is_none());
    h.get_by_label("Cube and cone").click();
    h.run_steps(3);
    h.key_press(egui::Key::End);
    h.run_steps(3);
    h.snapshot("colour_en");
}
