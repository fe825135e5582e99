//! The tiny-skia drawing of every panel's canvas, pixel for pixel, without wgpu: each panel in
//! its default state at 1500 × 940 (German, light theme) draws its canvas pixmap, which must
//! equal the golden PNG in `tests/goldens/` exactly. The canvases are drawn on the CPU, so these
//! goldens hold on every machine; a refactor that changes one pixel fails here.
//! `UPDATE_GOLDENS=1` rewrites them (a change of pixels names its bug in the commit).

use cg_workbench::WorkbenchApp;
use cg_workbench::panels::PanelId;
use egui_kittest::Harness;
use std::path::PathBuf;

fn golden_path(panel: PanelId) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/goldens")
        .join(format!(
            "canvas_{}.png",
            format!("{panel:?}").to_lowercase()
        ))
}

/// The pixels (RGBA8) and size of a PNG.
fn decode(png: &[u8]) -> ([u32; 2], Vec<u8>) {
    let decoder = png::Decoder::new(std::io::Cursor::new(png));
    let mut reader = decoder.read_info().expect("a PNG header");
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).expect("a PNG frame");
    buf.truncate(info.buffer_size());
    ([info.width, info.height], buf)
}

#[test]
fn every_canvas_draws_its_golden_pixels() {
    let update = std::env::var_os("UPDATE_GOLDENS").is_some();
    let mut failures = Vec::new();
    for panel in PanelId::ALL {
        let mut app = WorkbenchApp::default();
        app.settings.panel = panel;
        let mut h = Harness::builder()
            .with_size([1500.0, 940.0])
            .build_ui_state(|ui, app: &mut WorkbenchApp| app.frame_ui(ui), app);
        h.run_steps(3);
        let png = h
            .state()
            .shown_canvas_png()
            .unwrap_or_else(|| panic!("{panel:?} drew no canvas"))
            .to_vec();
        let path = golden_path(panel);
        if update {
            std::fs::create_dir_all(path.parent().expect("a folder")).expect("goldens folder");
            std::fs::write(&path, &png).expect("golden written");
            continue;
        }
        let golden = std::fs::read(&path)
            .unwrap_or_else(|e| panic!("{}: {e} (UPDATE_GOLDENS=1 writes it)", path.display()));
        let (size, pixels) = decode(&png);
        let (golden_size, golden_pixels) = decode(&golden);
        if size != golden_size {
            failures.push(format!("{panel:?}: {size:?} instead of {golden_size:?}"));
            continue;
        }
        let differing = pixels
            .chunks(4)
            .zip(golden_pixels.chunks(4))
            .filter(|(a, b)| a != b)
            .count();
        if differing > 0 {
            let new = path.with_extension("new.png");
            let _ = std::fs::write(&new, &png);
            failures.push(format!(
                "{panel:?}: {differing} pixels differ (see {})",
                new.display()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
