//! UI tests of the 3D pipeline panel with `egui_kittest`: the live render, the projection
//! switch and its matrices, orbiting by dragging, picking a vertex and a pixel by clicking,
//! the culling switch, the language switch; snapshots.

// Exact on purpose: the trace must equal the framebuffer, and the matrix entries are exact.
#![allow(clippy::float_cmp)]

use cg_core::Lang;
use cg_core::render::Light;
use cg_core::render::trace::{VertexInput, trace_vertex};
use cg_workbench::WorkbenchApp;
use cg_workbench::panels::PanelId;
use cg_workbench::panels::pipeline::{Orbit, TraceKind};
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT as _, Queryable as _};
use glam::{DVec3, Vec3};

use crate::common::{click_radio, harness};

fn app(lang: Lang) -> WorkbenchApp {
    let mut app = WorkbenchApp::default();
    app.settings.lang = lang;
    app.settings.panel = PanelId::Pipeline;
    app
}

/// The cube straight from the front: eye (0, 0, 4), so `T_V = T(0, 0, −4)`.
fn cube_app(lang: Lang) -> WorkbenchApp {
    let mut app = app(lang);
    app.panels.pipeline.input.scene = "cube".into();
    app.panels.pipeline.input.orbit = Orbit {
        yaw: 0.0,
        pitch: 0.0,
        distance: 4.0,
        target: [0.0; 3],
    };
    app
}

fn click_at(h: &mut Harness<'static, WorkbenchApp>, pos: egui::Pos2) {
    h.hover_at(pos);
    h.run_steps(1);
    h.drag_at(pos);
    h.run_steps(1);
    h.drop_at(pos);
    h.run_steps(3);
}

/// Whether some widget shows exactly `label`.
fn shown(h: &Harness<'static, WorkbenchApp>, label: &str) -> bool {
    h.query_all_by_label(label).next().is_some()
}

fn viewport(h: &Harness<'static, WorkbenchApp>) -> [u32; 2] {
    let fb = h.state().panels.pipeline.framebuffer().expect("a frame");
    [fb.width(), fb.height()]
}

#[test]
fn pipeline_renders_the_teapot() {
    let h = harness(app(Lang::En));
    let p = &h.state().panels.pipeline;
    assert_eq!(p.error(), None);
    let frame = p.frame().expect("a frame");
    // Newell's teapot with n = 10: 32·2·10² − 8·10 triangles.
    assert_eq!(frame.stats.triangles, 6320);
    assert!(frame.stats.covered_pixels > 10_000, "{:?}", frame.stats);
    // The image fills the central area: wider than 400 points at 1500 × 940.
    let [w, hh] = viewport(&h);
    assert!(w > 400 && hh > 300, "{w} × {hh}");
    // The teapot's clay colour, not the background, at the centre.
    let fb = p.framebuffer().expect("a frame");
    let c = fb.pixel(w / 2, hh / 2).expect("inside");
    let bg = fb.pixel(0, 0).expect("inside");
    assert_ne!(c, bg);
}

#[test]
fn pipeline_projection_switch_changes_the_matrices() {
    let mut h = harness(app(Lang::En));
    let m = h.state().panels.pipeline.matrices().expect("matrices");
    let rows = cg_core::render::transform::rows;
    // T_P with n = 0.5, f = 20: (n+f)/(n(n−f)) = 20.5/(−9.75) = −2.1026, 2f/(n−f) = −2.0513,
    // and the last row (0, 0, −1/n, 0).
    let tp = rows(&m.clip_from_view);
    cg_core::assert_close!(tp[2][2], -2.102_564, 1e-5);
    cg_core::assert_close!(tp[2][3], -2.051_282, 1e-5);
    assert_eq!(tp[3], [0.0, 0.0, -2.0, 0.0]);
    assert!(shown(&h, "-2.1026"));
    assert!(shown(&h, "-2.0513"));
    let tv = m.view_from_world;

    click_radio(&mut h, "Orthographic");
    let m = h.state().panels.pipeline.matrices().expect("matrices");
    let to = rows(&m.clip_from_view);
    // T_O of the box [−b/2, b/2] × [−1.5, 1.5] × [−20, −0.5]: the corrected z row
    // (0, 0, −2/Δz, 2z_min/Δz + 1) = (0, 0, −0.1026, −1.0513), and w = 1.
    let [w, hh] = m.viewport;
    let b = 3.0 * f64::from(w) / f64::from(hh);
    cg_core::assert_close!(to[0][0], 2.0 / b, 1e-12);
    cg_core::assert_close!(to[1][1], 2.0 / 3.0, 1e-12);
    cg_core::assert_close!(to[2][2], -(2.0 / 19.5), 1e-12);
    cg_core::assert_close!(to[2][3], (2.0 * -20.0 / 19.5 + 1.0), 1e-12);
    assert_eq!(to[3], [0.0, 0.0, 0.0, 1.0]);
    assert!(shown(&h, "-0.1026"));
    assert!(shown(&h, "-1.0513"));
    assert!(!shown(&h, "-2.1026"));
    assert!(shown(&h, "0.6667"));
    // The viewing transform does not depend on the projection.
    assert_eq!(m.view_from_world, tv);
    // The frame is still drawn, orthographically.
    assert!(
        h.state()
            .panels
            .pipeline
            .frame()
            .is_some_and(|f| f.stats.covered_pixels > 0)
    );
}

#[test]
fn pipeline_drag_orbits_the_camera() {
    let mut h = harness(app(Lang::En));
    let before = h.state().panels.pipeline.input.orbit;
    let eye_before = h.state().panels.pipeline.input.camera().eye;
    let tv_before = h
        .state()
        .panels
        .pipeline
        .matrices()
        .expect("matrices")
        .view_from_world;
    let [w, hh] = viewport(&h);
    let from = h
        .state()
        .panels
        .pipeline
        .screen_of_pixel(f64::from(w) / 2.0, f64::from(hh) / 2.0)
        .expect("a view");
    h.hover_at(from);
    h.run_steps(1);
    h.drag_at(from);
    h.run_steps(1);
    for k in 1..=5 {
        h.hover_at(from + egui::vec2(20.0 * k as f32, -6.0 * k as f32));
        h.run_steps(1);
    }
    h.drop_at(from + egui::vec2(100.0, -30.0));
    h.run_steps(3);
    let after = h.state().panels.pipeline.input.orbit;
    // 0.01 rad per point: about 100 points to the right turn the camera by about −1 rad.
    assert!(
        (after.yaw - before.yaw + 1.0).abs() < 0.15,
        "{before:?} → {after:?}"
    );
    assert!(after.pitch < before.pitch);
    assert_eq!(after.distance, before.distance);
    let eye = h.state().panels.pipeline.input.camera().eye;
    cg_core::assert_close!(eye.length(), eye_before.length(), 1e-9);
    assert!(eye.distance(eye_before) > 1.0);
    let tv = h
        .state()
        .panels
        .pipeline
        .matrices()
        .expect("matrices")
        .view_from_world;
    assert_ne!(tv, tv_before);
    // No click: nothing was picked.
    assert!(h.state().panels.pipeline.pick().is_none());
}

#[test]
fn pipeline_click_traces_a_vertex_and_a_pixel() {
    let mut h = harness(cube_app(Lang::En));
    let [w, hh] = viewport(&h);
    let cam = h.state().panels.pipeline.input.camera();
    // Where the cube's corner (1, 1, 1) lands; click a little inside the front face.
    let corner = trace_vertex(&VertexInput {
        point: DVec3::ONE,
        camera: cam,
        viewport: [w, hh],
        ..VertexInput::default()
    })
    .expect("a trace")
    .raster
    .expect("in front");
    let (px, py) = ((corner.x - 6.0).floor(), (corner.y + 6.0).floor());
    let pos = h
        .state()
        .panels
        .pipeline
        .screen_of_pixel(px, py)
        .expect("a view");
    click_at(&mut h, pos);

    let p = &h.state().panels.pipeline;
    let pick = p.pick().expect("a pick");
    assert_eq!(pick.pixel, [px as u32, py as u32]);
    // The nearest vertex of the front face is the corner (1, 1, 1).
    let (item, v) = pick.vertex.expect("a vertex");
    let scene = p.scene().expect("a scene");
    assert_eq!(
        scene.meshes[scene.items[item].mesh].positions[v as usize],
        Vec3::ONE
    );
    let vt = p.vertex_trace().expect("a vertex trace");
    // WC = MC (the cube needs no fitting), VC = (1, 1, 1 − 4), w = −z_VC/n = 3/0.5 = 6.
    assert!(vt.world.abs_diff_eq(DVec3::ONE, 1e-12));
    assert!(vt.view.abs_diff_eq(DVec3::new(1.0, 1.0, -3.0), 1e-12));
    cg_core::assert_close!(vt.clip.w, 6.0, 1e-12);
    let r = vt.raster.expect("in front");
    assert!((r.x - corner.x).abs() < 1e-9 && (r.y - corner.y).abs() < 1e-9);
    assert_eq!(vt.trace.table.rows.len(), 6);

    // The pixel trace: its colour and depth are the framebuffer's, the winner lies on the
    // front face (triangles 8 and 9 of the cube).
    let pt = p.pixel_trace().expect("a pixel trace");
    let fb = p.framebuffer().expect("a frame");
    let (x, y) = (px as u32, py as u32);
    assert_eq!(Some(pt.colour), fb.pixel(x, y));
    assert_eq!(pt.depth, fb.depth[(y * w + x) as usize]);
    let win = &pt.fragments[pt.winner.expect("covered")];
    assert!([8, 9].contains(&win.triangle), "{win:?}");
    assert!(win.passed);

    // The bottom area shows the vertex trace; step through it, then switch to the pixel.
    assert_eq!(p.input.trace_kind, TraceKind::Vertex);
    let steps = vt.trace.steps.len();
    h.key_press(egui::Key::End);
    h.run_steps(2);
    assert_eq!(h.state().panels.pipeline.player.step, steps - 1);
    click_radio(&mut h, "pixel");
    assert_eq!(h.state().panels.pipeline.input.trace_kind, TraceKind::Pixel);
    assert_eq!(h.state().panels.pipeline.player.step, 0);
    assert!(shown(&h, "Fragments at the pixel"));
}

#[test]
fn pipeline_culling_switch() {
    let mut h = harness(cube_app(Lang::En));
    let stats = h.state().panels.pipeline.frame().expect("a frame").stats;
    // From the front only the +z face of the cube faces the eye: 10 of 12 triangles are back
    // faces or edge-on; culling drops the back faces.
    assert!(stats.culled >= 6, "{stats:?}");
    h.get_by_label("back-face culling").click();
    h.run_steps(3);
    assert!(!h.state().panels.pipeline.input.cull);
    let off = h.state().panels.pipeline.frame().expect("a frame").stats;
    assert_eq!(off.culled, 0);
    // The hidden back face is now rasterised too and loses the depth test.
    assert!(off.fragments > stats.fragments, "{stats:?} vs {off:?}");
    assert_eq!(off.covered_pixels, stats.covered_pixels);
}

#[test]
fn pipeline_language_switch_and_snapshots() {
    let mut h = harness(app(Lang::De));
    assert!(shown(&h, "4.1  3D-Pipeline"));
    assert!(shown(&h, "Projektion"));
    assert!(shown(&h, "Matrizen"));
    let [w, hh] = viewport(&h);
    let pos = h
        .state()
        .panels
        .pipeline
        .screen_of_pixel(f64::from(w) / 2.0, f64::from(hh) / 2.0)
        .expect("a view");
    click_at(&mut h, pos);
    assert!(h.state().panels.pipeline.vertex_trace().is_some());
    assert!(shown(&h, "Koordinaten in jedem Raum"));
    h.key_press(egui::Key::ArrowRight);
    h.key_press(egui::Key::ArrowRight);
    h.run_steps(3);
    h.snapshot("pipeline_de");
    h.get_by_label("EN").click();
    h.run_steps(3);
    assert_eq!(h.state().settings.lang, Lang::En);
    assert!(shown(&h, "4.1  3D pipeline"));
    assert!(shown(&h, "Projection"));
    assert!(shown(&h, "Coordinates in each space"));
    click_radio(&mut h, "pixel");
    h.run_steps(3);
    h.snapshot("pipeline_en");
}

#[test]
fn pipeline_scene_choice() {
    let mut h = harness(app(Lang::En));
    h.state_mut().panels.pipeline.input.orbit.yaw = 2.0;
    h.run_steps(2);
    h.get_by_role(egui::accesskit::Role::ComboBox).click();
    h.run_steps(3);
    h.get_by_label("Cube").click();
    h.run_steps(3);
    let p = &h.state().panels.pipeline;
    assert_eq!(p.input.scene, "cube");
    // A new scene starts from the default camera.
    assert_eq!(p.input.orbit, Orbit::default());
    assert_eq!(p.frame().expect("a frame").stats.triangles, 12);
    // The teapot's grid: n = 3 gives 32·2·9 − 24 triangles.
    h.state_mut().panels.pipeline.input.scene = "teapot".into();
    h.state_mut().panels.pipeline.input.teapot_subdivisions = 3;
    h.run_steps(3);
    assert_eq!(
        h.state()
            .panels
            .pipeline
            .frame()
            .expect("a frame")
            .stats
            .triangles,
        552
    );
}

#[test]
fn pipeline_view_hover_tells_the_render_time() {
    let mut h = harness(app(Lang::En));
    let [w, hh] = viewport(&h);
    let at = h
        .state()
        .panels
        .pipeline
        .screen_of_pixel(f64::from(w) / 2.0, f64::from(hh) / 2.0)
        .expect("a view");
    h.hover_at(at);
    // Past the tooltip delay of half a second.
    for _ in 0..50 {
        h.run_steps(1);
    }
    let want = format!("ms for {w} × {hh} px on ");
    let tip = h
        .query_all(By::new().label_contains(&want))
        .next()
        .and_then(|n| n.accesskit_node().label())
        .expect("the render time on hover");
    assert!(tip.starts_with("core render "), "{tip}");
    assert!(tip.contains(", overlay "), "{tip}");
    // The figure itself: a positive number of milliseconds.
    let ms: f64 = tip["core render ".len()..]
        .split(' ')
        .next()
        .and_then(|x| x.parse().ok())
        .expect("a number");
    assert!(ms >= 0.0, "{tip}");
}

#[test]
fn pipeline_headlight_lights_the_side_in_view() {
    // The sphere seen from the side away from the fixed light at (3, 3, 3): the centre of the
    // image gets ambient light only. With the light at the camera it is lit.
    let mut app = app(Lang::En);
    app.panels.pipeline.input.scene = "sphere".into();
    app.panels.pipeline.input.orbit = Orbit {
        yaw: -0.75 * std::f64::consts::PI,
        pitch: 0.0,
        distance: 4.0,
        target: [0.0; 3],
    };
    let mut h = harness(app);
    let centre = |h: &Harness<'static, WorkbenchApp>| {
        let fb = h.state().panels.pipeline.framebuffer().expect("a frame");
        let [r, g, b, _] = fb.pixel(fb.width() / 2, fb.height() / 2).expect("inside");
        u32::from(r) + u32::from(g) + u32::from(b)
    };
    let fixed = centre(&h);
    let light_before = h
        .state()
        .panels
        .pipeline
        .scene()
        .expect("a scene")
        .lights
        .clone();
    assert_eq!(
        light_before[0].kind,
        Light::white_point(Vec3::splat(3.0)).kind
    );
    h.get_by_role_and_label(egui::accesskit::Role::CheckBox, "light at the camera")
        .click();
    h.run_steps(3);
    assert!(h.state().panels.pipeline.input.headlight);
    let lit = centre(&h);
    assert!(lit > fixed + 150, "headlight {lit}, fixed light {fixed}");
    // The scene's light is where the panel says, and the pixel trace sees the same light.
    let at = h
        .state()
        .panels
        .pipeline
        .input
        .headlight_position()
        .expect("on");
    let lights = &h.state().panels.pipeline.scene().expect("a scene").lights;
    assert_eq!(lights.len(), 1);
    assert_eq!(lights[0].kind, Light::white_point(at.as_vec3()).kind);
    // Off again: the scene's own light is back.
    h.get_by_role_and_label(egui::accesskit::Role::CheckBox, "light at the camera")
        .click();
    h.run_steps(3);
    assert_eq!(
        h.state().panels.pipeline.scene().expect("a scene").lights,
        light_before
    );
    assert_eq!(centre(&h), fixed);
}
