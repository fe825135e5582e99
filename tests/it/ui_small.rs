//! Small windows and untrusted saved states: every panel keeps its canvas at 1000 × 650 and
//! 1366 × 768 with the lesson open (snapshots), no panel panics at random sizes from 600 × 400
//! up or with many vertices, and mutated saved states load with a notice and draw.

use cg_core::Lang;
use cg_workbench::WorkbenchApp;
use cg_workbench::panels::{MIN_CANVAS, PanelId};
use egui_kittest::Harness;
use proptest::prelude::*;
use serde_json::json;

/// The width and height of a PNG, from its header.
fn png_size(png: &[u8]) -> [u32; 2] {
    let be = |i: usize| u32::from_be_bytes([png[i], png[i + 1], png[i + 2], png[i + 3]]);
    assert_eq!(&png[1..4], b"PNG");
    [be(16), be(20)]
}

fn app(lang: Lang, panel: PanelId) -> WorkbenchApp {
    let mut app = WorkbenchApp::default();
    app.settings.lang = lang;
    app.settings.panel = panel;
    app.settings.show_lesson = true;
    app
}

/// A harness without a renderer (frames run, nothing is painted): fast enough for many sizes.
fn logic_harness(app: WorkbenchApp, size: [f32; 2]) -> Harness<'static, WorkbenchApp> {
    let mut h = Harness::builder()
        .with_size(size)
        .build_ui_state(|ui, app: &mut WorkbenchApp| app.frame_ui(ui), app);
    h.run_steps(3);
    h
}

fn name(p: PanelId) -> &'static str {
    match p {
        PanelId::Colour => "colour",
        PanelId::Phong => "phong",
        PanelId::Pipeline => "pipeline",
        PanelId::ClipLine => "clip_line",
        PanelId::ClipPolygon => "clip_polygon",
        PanelId::ClipHomogeneous => "clip_homogeneous",
        PanelId::Wtv => "wtv",
        PanelId::Bresenham => "bresenham",
        PanelId::Scanline => "scanline",
        PanelId::Vectors => "vectors",
        PanelId::Optics => "optics",
        PanelId::Transform => "transform",
        PanelId::Raytrace => "raytrace",
        PanelId::Textures => "textures",
        PanelId::Storage => "storage",
        PanelId::Blending => "blending",
    }
}

/// The canvas of `panel` keeps at least [`MIN_CANVAS`] at both laptop sizes, with the lesson
/// pane open; what it looks like is kept as snapshots (German at 1000 × 650, English at
/// 1366 × 768).
fn keeps_its_canvas(panel: PanelId, results: &mut egui_kittest::SnapshotResults) {
    for (size, lang, tag) in [
        ([1000.0, 650.0], Lang::De, "1000x650_de"),
        ([1366.0, 768.0], Lang::En, "1366x768_en"),
    ] {
        let mut h = Harness::builder().with_size(size).wgpu().build_ui_state(
            |ui, app: &mut WorkbenchApp| app.frame_ui(ui),
            app(lang, panel),
        );
        h.run_steps(4);
        if size[0] > 1000.0 {
            // At 1366 × 768 the snapshot shows the last step (see `where_am_i`).
            h.key_press(egui::Key::End);
            h.run_steps(4);
            current_is_in_view(&h, panel, size);
        }
        let png = h
            .state()
            .shown_canvas_png()
            .unwrap_or_else(|| panic!("{panel:?} at {size:?} drew no canvas"));
        let [w, hh] = png_size(png);
        assert!(
            w as f32 >= MIN_CANVAS.x && hh as f32 >= MIN_CANVAS.y,
            "{panel:?} at {size:?}: canvas {w}×{hh} is smaller than {MIN_CANVAS:?}"
        );
        h.snapshot(format!("small_{}_{tag}", name(panel)));
        results.extend_harness(&mut h);
    }
}

/// Every current pseudocode line and every table's current row of the last frame lies in its
/// view (scrolled there, not cut off); a panel with a trace shows its current line.
fn current_is_in_view(h: &Harness<'static, WorkbenchApp>, panel: PanelId, size: [f32; 2]) {
    let shown = cg_workbench::widgets::trace_view::current_shown(&h.ctx);
    let Some(c) = shown else {
        assert!(
            matches!(panel, PanelId::Pipeline),
            "{panel:?} at {size:?} drew no trace view"
        );
        return;
    };
    assert!(
        c.lines.0 >= 1,
        "{panel:?} at {size:?}: no current line ({c:?})"
    );
    assert_eq!(
        c.lines.0, c.lines.1,
        "{panel:?} at {size:?}: current line out of view ({c:?})"
    );
    assert_eq!(
        c.rows.0, c.rows.1,
        "{panel:?} at {size:?}: current row out of view ({c:?})"
    );
}

/// Where am I: at 1500 × 940, in German, at the last step, the current pseudocode line and
/// the current row of every trace table are in view; kept as a snapshot.
fn where_am_i(panel: PanelId, results: &mut egui_kittest::SnapshotResults) {
    let mut h = crate::common::harness(app(Lang::De, panel));
    crate::common::last_step(&mut h);
    h.run_steps(2);
    current_is_in_view(&h, panel, [1500.0, 940.0]);
    h.snapshot(format!("last_{}_1500x940_de", name(panel)));
    results.extend_harness(&mut h);
}

macro_rules! keeps_canvas_tests {
    ($($test:ident: $panel:ident),* $(,)?) => {
        $(
            #[test]
            fn $test() {
                let mut results = egui_kittest::SnapshotResults::new();
                keeps_its_canvas(PanelId::$panel, &mut results);
                where_am_i(PanelId::$panel, &mut results);
            }
        )*
    };
}

keeps_canvas_tests! {
    colour_keeps_its_canvas: Colour,
    phong_keeps_its_canvas: Phong,
    pipeline_keeps_its_canvas: Pipeline,
    clip_line_keeps_its_canvas: ClipLine,
    clip_polygon_keeps_its_canvas: ClipPolygon,
    clip_homogeneous_keeps_its_canvas: ClipHomogeneous,
    wtv_keeps_its_canvas: Wtv,
    bresenham_keeps_its_canvas: Bresenham,
    scanline_keeps_its_canvas: Scanline,
    vectors_keeps_its_canvas: Vectors,
    optics_keeps_its_canvas: Optics,
    transform_keeps_its_canvas: Transform,
    raytrace_keeps_its_canvas: Raytrace,
    textures_keeps_its_canvas: Textures,
    storage_keeps_its_canvas: Storage,
    blending_keeps_its_canvas: Blending,
}

/// The crash of the scanline panel: 11 vertices in a 1000 × 650 window (and the panel's most,
/// 64, in the default window) drew a label with `clamp(min > max)`.
#[test]
fn scanline_with_many_vertices_in_a_small_window_draws() {
    for (n, size) in [
        (11, [1000.0, 650.0]),
        (30, [1000.0, 650.0]),
        (64, [1500.0, 940.0]),
        (64, [600.0, 400.0]),
    ] {
        let mut a = app(Lang::De, PanelId::Scanline);
        for i in 0..n {
            a.panels
                .scanline
                .add_vertex([i as i64 % 13, (i as i64 * 7) % 11]);
        }
        assert_eq!(
            a.panels.scanline.vertices.len(),
            a.panels.scanline.vertices.len().min(64)
        );
        let mut h = logic_harness(a, size);
        h.run_steps(2);
        assert!(h.state().panels.scanline.vertices.len() <= 64);
        if size[0] >= 1000.0 {
            let [w, hh] = png_size(h.state().shown_canvas_png().expect("a canvas"));
            assert!(
                w as f32 >= MIN_CANVAS.x && hh as f32 >= MIN_CANVAS.y,
                "{n} vertices: {w}×{hh}"
            );
        }
    }
}

/// The panel takes no more vertices than it supports, however often one is added.
#[test]
fn scanline_stops_adding_vertices_at_its_limit() {
    let mut a = app(Lang::En, PanelId::Scanline);
    for i in 0..200 {
        a.panels.scanline.add_vertex([i % 40, (i * 3) % 17]);
    }
    assert_eq!(a.panels.scanline.vertices.len(), 64);
    assert_eq!(a.panels.scanline.colours.len(), 64);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Every panel draws at any size from 600 × 400 up, lesson open or closed, in either
    /// language, without a panic.
    #[test]
    fn every_panel_draws_at_random_sizes(
        w in 600.0f32..1900.0,
        h in 400.0f32..1250.0,
        lesson in any::<bool>(),
        de in any::<bool>(),
    ) {
        for panel in PanelId::ALL {
            let mut a = app(if de { Lang::De } else { Lang::En }, panel);
            a.settings.show_lesson = lesson;
            let mut harness = logic_harness(a, [w, h]);
            harness.run_steps(1);
        }
    }
}

/// A valid saved state as a JSON value, to mutate.
fn state_value() -> serde_json::Value {
    serde_json::from_str(&WorkbenchApp::default().state_text()).expect("the state is JSON")
}

/// Damaged and crafted saved states load (with a notice where something was reset) and every
/// panel draws one frame of them.
#[test]
fn mutated_saved_states_load_and_draw() {
    let mut cases: Vec<(String, String)> = Vec::new();
    let with = |path: &[&str], v: serde_json::Value| {
        let mut s = state_value();
        let mut at = &mut s;
        for k in &path[..path.len() - 1] {
            at = &mut at[*k];
        }
        at[path[path.len() - 1]] = v;
        s.to_string()
    };
    let many = |n: usize| json!(vec![[1, 2]; n]);
    let rationals = |n: usize| json!(vec![["1/3", "2"]; n]);
    cases.push((
        "decimals".into(),
        with(&["settings", "decimals"], json!(70_000)),
    ));
    cases.push((
        "decimals type".into(),
        with(&["settings", "decimals"], json!("four")),
    ));
    cases.push((
        "scanline 100k".into(),
        with(&["panels", "scanline", "vertices"], many(100_000)),
    ));
    cases.push((
        "scanline huge coords".into(),
        with(
            &["panels", "scanline", "vertices"],
            json!([[0, 0], [9_000_000_000_i64, 0], [0, -9_000_000_000_i64]]),
        ),
    ));
    cases.push((
        "clip subject 200k".into(),
        with(&["panels", "clip_polygon", "subject"], rationals(200_000)),
    ));
    cases.push((
        "wtv points".into(),
        with(&["panels", "wtv", "input", "points"], rationals(5000)),
    ));
    cases.push((
        "phong no lights".into(),
        with(&["panels", "phong", "input", "lights"], json!([])),
    ));
    cases.push((
        "phong tab".into(),
        with(&["panels", "phong", "light_tab"], json!(99)),
    ));
    cases.push((
        "negative size".into(),
        with(
            &["panels", "pipeline", "input", "teapot_subdivisions"],
            json!(-5),
        ),
    ));
    cases.push((
        "huge subdivisions".into(),
        with(
            &["panels", "pipeline", "input", "teapot_subdivisions"],
            json!(4_000_000_000_u64),
        ),
    ));
    cases.push((
        "NaN as null".into(),
        with(&["panels", "pipeline", "input", "fovy_deg"], json!(null)),
    ));
    cases.push((
        "far".into(),
        with(&["panels", "pipeline", "input", "far"], json!(1e308)),
    ));
    cases.push((
        "scene".into(),
        with(
            &["panels", "pipeline", "input", "scene"],
            json!("x".repeat(10_000)),
        ),
    ));
    cases.push((
        "speed".into(),
        with(&["panels", "bresenham", "player", "speed"], json!(1e30)),
    ));
    cases.push((
        "step".into(),
        with(&["panels", "bresenham", "player", "step"], json!(u64::MAX)),
    ));
    cases.push((
        "bresenham far".into(),
        with(
            &["panels", "bresenham", "input", "to"],
            json!([i64::MAX, i64::MIN]),
        ),
    ));
    cases.push((
        "colour value".into(),
        with(
            &["panels", "colour", "input", "value"],
            json!(vec![0.5; 100_000]),
        ),
    ));
    cases.push((
        "colour orbit".into(),
        with(&["panels", "colour", "orbit"], json!([1e38, -1e38])),
    ));
    cases.push((
        "panel".into(),
        with(&["settings", "panel"], json!("Nonexistent")),
    ));
    cases.push((
        "wrong type panel".into(),
        with(&["panels", "scanline"], json!(17)),
    ));
    let full = state_value().to_string();
    cases.push(("truncated".into(), full[..full.len() / 2].to_string()));
    cases.push(("empty".into(), String::new()));
    cases.push(("garbage".into(), "\u{0}\u{1}garbage ]]]".into()));
    cases.push(("array".into(), "[1,2,3]".into()));
    for (what, text) in &cases {
        let loaded = WorkbenchApp::from_state_text(Some(text));
        assert!(loaded.settings.decimals <= 12, "{what}");
        assert!(loaded.panels.scanline.vertices.len() <= 64, "{what}");
        assert!(loaded.panels.clip_polygon.subject.len() <= 64, "{what}");
        assert!(loaded.panels.wtv.input.points.len() <= 12, "{what}");
        assert!(
            (1..=4).contains(&loaded.panels.phong.input.lights.len()),
            "{what}"
        );
        assert!(
            loaded.panels.phong.light_tab < loaded.panels.phong.input.lights.len(),
            "{what}"
        );
        assert!(loaded.pending_notice_count() >= 1, "{what}: no notice");
        let state = loaded.state_text();
        assert_eq!(
            WorkbenchApp::from_state_text(Some(&state)).pending_notice_count(),
            0,
            "{what}: the bounded state loads again without a notice"
        );
        let mut h = logic_harness(loaded, [1200.0, 800.0]);
        for panel in PanelId::ALL {
            h.state_mut().settings.panel = panel;
            h.run_steps(2);
        }
    }
}

/// The label placer on every preset of every panel, in both languages at 1500 × 940, at the
/// first and the last step: no label had to overlap another (each found a free place near its
/// anchor, or its reserved place).
fn labels_never_overlap(panel: PanelId) {
    let mut found = Vec::new();
    for lang in [Lang::De, Lang::En] {
        let mut h = logic_harness(app(lang, panel), [1500.0, 940.0]);
        let _ = cg_workbench::canvas::take_label_collisions();
        let count = cg_workbench::panels::preset_count(&h.ctx).unwrap_or(0);
        for i in 0..count.max(1) {
            if count > 0 {
                cg_workbench::panels::request_preset(&h.ctx, i);
            }
            h.run_steps(3);
            let first = cg_workbench::canvas::take_label_collisions();
            h.key_press(egui::Key::End);
            h.run_steps(3);
            let last = cg_workbench::canvas::take_label_collisions();
            for (at, texts) in [("first", first), ("last", last)] {
                let mut texts = texts;
                texts.sort();
                texts.dedup();
                if !texts.is_empty() {
                    found.push(format!("{lang:?} preset {i} {at} step: {texts:?}"));
                }
            }
        }
    }
    assert!(found.is_empty(), "{panel:?}:\n{}", found.join("\n"));
}

macro_rules! label_tests {
    ($($test:ident: $panel:ident),* $(,)?) => {
        $(
            #[test]
            fn $test() {
                labels_never_overlap(PanelId::$panel);
            }
        )*
    };
}

label_tests! {
    colour_labels_never_overlap: Colour,
    phong_labels_never_overlap: Phong,
    pipeline_labels_never_overlap: Pipeline,
    clip_line_labels_never_overlap: ClipLine,
    clip_polygon_labels_never_overlap: ClipPolygon,
    clip_homogeneous_labels_never_overlap: ClipHomogeneous,
    wtv_labels_never_overlap: Wtv,
    bresenham_labels_never_overlap: Bresenham,
    scanline_labels_never_overlap: Scanline,
    vectors_labels_never_overlap: Vectors,
    optics_labels_never_overlap: Optics,
    transform_labels_never_overlap: Transform,
    raytrace_labels_never_overlap: Raytrace,
    textures_labels_never_overlap: Textures,
    storage_labels_never_overlap: Storage,
    blending_labels_never_overlap: Blending,
}
