//! UI tests of the Phong panel with `egui_kittest`: the hand-worked exam task step by step,
//! typing an input, switching the light type, picking P on the sphere, an invalid input, copying
//! the computation, switching the language; snapshots.

// Exact values (the sphere's round radius and centre) are part of the contract.
#![allow(clippy::float_cmp)]

use cg_core::Lang;
use cg_core::phong::LightKind;
use cg_core::render::Shading;
use cg_workbench::WorkbenchApp;
use cg_workbench::panels::PanelId;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use glam::DVec3;

use crate::common::{click_radio, harness, type_into};

fn app(lang: Lang) -> WorkbenchApp {
    let mut app = WorkbenchApp::default();
    app.settings.lang = lang;
    app.settings.panel = PanelId::Phong;
    app
}

fn steps(h: &Harness<'static, WorkbenchApp>) -> usize {
    h.state()
        .panels
        .phong
        .run()
        .map_or(0, |r| r.trace.steps.len())
}

fn total(h: &Harness<'static, WorkbenchApp>) -> DVec3 {
    h.state().panels.phong.run().expect("a valid run").total
}

/// True when line `number` of the computation (number, two spaces, text) contains `part`.
fn sheet_has(h: &Harness<'static, WorkbenchApp>, number: usize, part: &str) -> bool {
    let head = format!("{number:>2}  ");
    h.root().children_recursive().any(|n| {
        let node = n.accesskit_node();
        node.value()
            .is_some_and(|v| v.starts_with(&head) && v.contains(part))
    })
}

// The grey exam task, worked by hand in the lesson: n̂ = (0, 0, 1), l̂ = (0.6, 0, 0.8),
// v̂ = (0, 0.8, 0.6), r̂_v = (0, −0.8, 0.6), cos Θ = 0.8, cos α = 0.48, 0.48² = 0.2304,
// I = 0.1 + 0.4 + 0.09216 = 0.59216.
#[test]
fn phong_steps_show_the_hand_worked_values() {
    let mut h = harness(app(Lang::En));
    // n̂, l̂, v̂, r̂_v, cos Θ, cos α, the other form, the power, I_a, I_d, I_s, the sum, the clamp.
    assert_eq!(steps(&h), 13);
    assert!(sheet_has(&h, 1, "n̂ = (0, 0, 3) / 3 = (0, 0, 1)"));
    for _ in 0..4 {
        h.key_press(egui::Key::ArrowRight);
    }
    h.run_steps(2);
    assert_eq!(h.state().panels.phong.shell.player.step, 4);
    assert!(sheet_has(
        &h,
        5,
        "cos Θ = n̂·l̂ = (0, 0, 1)·(0.6, 0, 0.8) = 0.8"
    ));
    for _ in 0..3 {
        h.key_press(egui::Key::ArrowRight);
    }
    h.run_steps(2);
    assert_eq!(h.state().panels.phong.shell.player.step, 7);
    assert!(sheet_has(&h, 8, "max(0.48, 0)^2 = 0.48^2 = 0.2304"));
    // The current line is also the explanation on the right.
    assert!(
        h.query_all_by_label_contains("max(0.48, 0)^2 = 0.48^2 = 0.2304")
            .count()
            >= 2
    );
    h.key_press(egui::Key::End);
    h.run_steps(3);
    assert_eq!(h.state().panels.phong.shell.player.step, 12);
    // Four decimals by default: 0.09216 shows as 0.0922.
    assert!(sheet_has(&h, 12, "= 0.1 + 0.4 + 0.0922 = 0.5922"));
    // Five decimals from the View menu.
    h.state_mut().settings.decimals = 5;
    h.run_steps(3);
    assert!(sheet_has(&h, 12, "= 0.1 + 0.4 + 0.09216 = 0.59216"));
    assert!(cg_core::approx::close(total(&h).x, 0.59216, 1e-12));
    // The rendered sphere agrees at P: 0.59216 · 255 ≈ 151.
    let px = h
        .state()
        .panels
        .phong
        .pixel_at_p(Shading::Phong)
        .expect("rendered");
    assert!((i32::from(px[0]) - 151).abs() <= 5, "{px:?}");
}

#[test]
fn phong_typing_an_input_changes_the_result() {
    let mut h = harness(app(Lang::De));
    h.key_press(egui::Key::End);
    h.run_steps(2);
    // k_d = 0,8 (German decimal comma): I_d = 0.8 · 0.8 = 0.64, I = 0.1 + 0.64 + 0.09216.
    type_into(&mut h, "k_d", "0,8");
    assert!(cg_core::approx::close(
        h.state().panels.phong.input.material.diffuse.rgb().x,
        0.8,
        1e-15
    ));
    assert!(cg_core::approx::close(total(&h).x, 0.83216, 1e-12));
    // The step stays where it was: the sum, now with the new diffuse term.
    assert_eq!(h.state().panels.phong.shell.player.step, 12);
    assert!(
        sheet_has(&h, 12, "= 0,1 + 0,64 + 0,0922 = 0,8322")
            || sheet_has(&h, 12, "= 0.1 + 0.64 + 0.0922 = 0.8322")
    );
    // The exponent: n = 1 gives I_s = 0.48 · 0.4 = 0.192.
    type_into(&mut h, "n (Reflexionsexponent)", "1");
    assert!(cg_core::approx::close(
        total(&h).x,
        0.1 + 0.64 + 0.192,
        1e-12
    ));
    // RGB terms: k_d becomes a triple; its red channel alone changes.
    h.get_by_label("k_d RGB").click();
    h.run_steps(3);
    type_into(&mut h, "k_d R", "0.5");
    let t = total(&h);
    assert!(cg_core::approx::close(t.x, 0.1 + 0.4 + 0.192, 1e-12), "{t}");
    assert!(
        cg_core::approx::close(t.y, 0.1 + 0.64 + 0.192, 1e-12),
        "{t}"
    );
}

#[test]
fn phong_switching_the_light_type() {
    let mut h = harness(app(Lang::En));
    let grey = total(&h).x;
    // Directional: l = L − P = (3, 0, 4), the same l̂ at P, so the same numbers.
    click_radio(&mut h, "directional");
    let kind = h.state().panels.phong.input.lights[0].kind;
    assert_eq!(
        kind,
        LightKind::Directional {
            direction: DVec3::new(3.0, 0.0, 4.0)
        }
    );
    assert!(cg_core::approx::close(total(&h).x, grey, 1e-12));
    assert!(sheet_has(&h, 2, "directional light"));
    // The direction is an input now: straight above gives cos Θ = 1.
    type_into(&mut h, "l x", "0");
    type_into(&mut h, "l z", "1");
    let r = h.state().panels.phong.run().expect("valid");
    assert!(cg_core::approx::close(r.lights[0].cos_theta, 1.0, 1e-12));
    // Back to a point light at L = P + l = (0, 0, 1); move it to (3, 0, 4) again.
    click_radio(&mut h, "point");
    assert_eq!(
        h.state().panels.phong.input.lights[0].kind,
        LightKind::Point { position: DVec3::Z }
    );
    type_into(&mut h, "L x", "3");
    type_into(&mut h, "L z", "4");
    assert!(cg_core::approx::close(total(&h).x, grey, 1e-12));
    // A spot at L aimed at P: one step more (the spot factor); f = 1 on the axis.
    click_radio(&mut h, "spot");
    assert_eq!(steps(&h), 14);
    let r = h.state().panels.phong.run().expect("valid");
    let spot = r.lights[0].spot.expect("a spot");
    assert!(spot.1.inside && cg_core::approx::close(spot.1.factor, 1.0, 1e-12));
    assert!(sheet_has(&h, 3, "inside the cone"));
    // Turn the axis: d̂ = (−0.6, 0, −0.8) from L to P and d₀ = (0, 0, −1) make an angle of
    // acos 0.8 = 36.87° > 30°: P is outside the cone.
    type_into(&mut h, "d₀ x", "0");
    type_into(&mut h, "d₀ y", "0");
    type_into(&mut h, "d₀ z", "-1");
    let r = h.state().panels.phong.run().expect("valid");
    assert!(!r.lights[0].spot.expect("a spot").1.inside);
    // Only the ambient term is left, in the hand computation and in the picture.
    assert!(cg_core::approx::close(r.total.x, 0.1, 1e-12));
    let px = h
        .state()
        .panels
        .phong
        .pixel_at_p(Shading::Phong)
        .expect("rendered");
    assert!((i32::from(px[0]) - 26).abs() <= 2, "{px:?}");
}

#[test]
fn phong_click_on_the_sphere_sets_p_and_n() {
    let mut h = harness(app(Lang::En));
    let sphere = h.state().panels.phong.sphere.expect("a sphere");
    // The grey task's sphere: r = 0.4 · |V − P| = 2, C = P − 2·n̂.
    assert_eq!(sphere.radius, 2.0);
    assert_eq!(sphere.centre, DVec3::new(0.0, 0.0, -2.0));
    // A point on the front of the sphere, towards the light.
    let u = DVec3::new(0.4, 0.5, 0.77).normalize();
    let q = sphere.centre + sphere.radius * u;
    let at = h
        .state()
        .panels
        .phong
        .screen_of(Shading::Phong, q)
        .expect("shown");
    h.hover_at(at);
    h.drag_at(at);
    h.drop_at(at);
    h.run_steps(3);
    let input = h.state().panels.phong.input.clone();
    assert!((input.point - q).length() < 0.02, "{}", input.point);
    assert!((input.normal - u).length() < 0.02, "{}", input.normal);
    // P rounded for the sheet (two decimals); n the unit normal there, not rounded (rounded
    // components gave |n| = 1.0015).
    assert!(
        (input.normal.length() - 1.0).abs() < 1e-5,
        "{}",
        input.normal
    );
    for x in input.point.to_array() {
        assert!(
            cg_core::approx::close(x * 100.0, (x * 100.0).round(), 1e-9),
            "{x}"
        );
    }
    // The sphere stays, and the computation is the new one.
    assert_eq!(h.state().panels.phong.sphere, Some(sphere));
    let r = h.state().panels.phong.run().expect("valid");
    assert!((r.n_hat - input.normal.normalize()).length() < 1e-12);
    assert!(
        !cg_core::approx::close(r.total.x, 0.59216, 1e-3),
        "{}",
        r.total
    );
    // A click beside the sphere changes nothing.
    let corner = h
        .state()
        .panels
        .phong
        .screen_of(Shading::Phong, sphere.centre)
        .expect("shown")
        + egui::vec2(-125.0, 120.0);
    h.hover_at(corner);
    h.drag_at(corner);
    h.drop_at(corner);
    h.run_steps(3);
    assert_eq!(h.state().panels.phong.input, input);
}

#[test]
fn phong_invalid_input_shows_the_message() {
    let mut h = harness(app(Lang::En));
    type_into(&mut h, "n z", "0");
    assert_eq!(h.state().panels.phong.input.normal, DVec3::ZERO);
    assert!(h.state().panels.phong.run().is_none());
    assert!(
        h.query_by_label("⚠ the normal n is the zero vector and has no direction")
            .is_some()
    );
    h.get_by_label("DE").click();
    h.run_steps(3);
    assert!(
        h.query_by_label("⚠ die Normale n ist der Nullvektor und hat keine Richtung")
            .is_some()
    );
    // A typo stays in the field, marked, and the last valid value is kept.
    type_into(&mut h, "n z", "3x");
    assert_eq!(h.state().panels.phong.input.normal, DVec3::ZERO);
    type_into(&mut h, "n z", "2/3");
    assert!(cg_core::approx::close(
        h.state().panels.phong.input.normal.z,
        2.0 / 3.0,
        1e-15
    ));
    assert!(h.state().panels.phong.run().is_some());
}

#[test]
fn phong_copy_as_markdown_and_latex() {
    let mut h = harness(app(Lang::En));
    h.get_by_label("📋 Markdown").click();
    h.run_steps(1);
    let copied: Vec<String> = h
        .output()
        .platform_output
        .commands
        .iter()
        .filter_map(|c| match c {
            egui::OutputCommand::CopyText(t) => Some(t.clone()),
            _ => None,
        })
        .collect();
    let md = copied.last().expect("copied");
    assert!(
        md.contains("| 1 | I_s | max(cos α, 0)^n · k_s * L_s | 0.0922 |"),
        "{md}"
    );
    assert!(
        md.contains("Sum: I = I_a + I_d + I_s = 0.1 + 0.4 + 0.0922 = 0.5922."),
        "{md}"
    );
    h.run_steps(2);
    h.get_by_label("📋 LaTeX").click();
    h.run_steps(1);
    let tex = h
        .output()
        .platform_output
        .commands
        .iter()
        .find_map(|c| match c {
            egui::OutputCommand::CopyText(t) => Some(t.clone()),
            _ => None,
        })
        .expect("copied");
    assert!(tex.contains("\\begin{tabular}{rrrr}"), "{tex}");
    assert!(tex.contains("$\\hat{n}$"), "{tex}");
}

#[test]
fn phong_language_switch_and_snapshots() {
    let mut h = harness(app(Lang::De));
    assert!(h.query_by_label("3  Phong-Beleuchtung").is_some());
    assert!(h.query_by_label("Rechenweg, Zeile für Zeile").is_some());
    // The step of cos α, with its angle drawn on the sphere.
    for _ in 0..5 {
        h.key_press(egui::Key::ArrowRight);
    }
    h.run_steps(3);
    assert!(
        sheet_has(&h, 6, "cos α = l̂·r̂_v = (0,6, 0, 0,8)·(0, −0,8, 0,6) = 0,48")
            || sheet_has(&h, 6, "cos α = l̂·r̂_v = (0.6, 0, 0.8)·(0, -0.8, 0.6) = 0.48")
    );
    h.snapshot("phong_de");
    h.get_by_label("EN").click();
    h.run_steps(3);
    assert_eq!(h.state().settings.lang, Lang::En);
    assert!(h.query_by_label("3  Phong lighting").is_some());
    assert!(h.query_by_label("Computation, line by line").is_some());
    assert!(h.query_by_label("Rechenweg, Zeile für Zeile").is_none());
    h.key_press(egui::Key::End);
    h.run_steps(3);
    h.snapshot("phong_en");
}
