//! The browser's start: eframe's web runner paints the workbench into the page's canvas
//! `cg_workbench_canvas` with WebGL2 (glow), the state in the local storage, the log in the
//! console. `index.html` (in `web/`) loads the module that `scripts/build-web.sh` builds.

use wasm_bindgen::JsCast as _;

/// The id of the page's canvas.
pub const CANVAS_ID: &str = "cg_workbench_canvas";

/// Starts the workbench in the page; a failure is logged and shown in the page's loading text.
/// `#panel` in the address opens that panel (see [`crate::panels::PanelId::from_field_name`]);
/// with `?bench` the desktop's `bench` scene is timed first (see [`bench`]).
pub fn start() {
    crate::platform::mark_start();
    // A second logger (a reload of the module) is refused; the first one stays.
    let _ = eframe::WebLogger::init(log::LevelFilter::Info);
    let search = web_sys::window()
        .and_then(|w| w.location().search().ok())
        .unwrap_or_default();
    if search.split(['?', '&']).any(|p| p == "bench") {
        bench();
    }
    wasm_bindgen_futures::spawn_local(async {
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            log::error!("cg-workbench: no document");
            return;
        };
        let Some(canvas) = document
            .get_element_by_id(CANVAS_ID)
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            log::error!("cg-workbench: the page has no canvas #{CANVAS_ID}");
            return;
        };
        let runner = eframe::WebRunner::new();
        let started = runner
            .clone()
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(|cc| {
                    let mut app = crate::app::create(cc);
                    if let Some(panel) = panel_of_address() {
                        app.settings.panel = panel;
                    }
                    Ok(Box::new(app))
                }),
            )
            .await;
        let loading = document.get_element_by_id("loading");
        match started {
            Ok(()) => {
                if let Some(l) = loading {
                    l.remove();
                }
                save_when_hidden(runner);
            }
            Err(e) => {
                log::error!("cg-workbench: cannot start: {e:?}");
                if let Some(l) = loading {
                    l.set_text_content(Some(
                        "cg-workbench cannot start in this browser (WebGL2 is needed). \
                         cg-workbench kann in diesem Browser nicht starten (WebGL2 fehlt).",
                    ));
                }
            }
        }
    });
}

/// The panel the address names after `#` (`index.html#scanline`: a course page links to a
/// chapter's panel), if any.
fn panel_of_address() -> Option<crate::panels::PanelId> {
    let hash = web_sys::window()?.location().hash().ok()?;
    crate::panels::PanelId::from_field_name(hash.trim_start_matches('#'))
}

/// Saves the workbench's state into the local storage when the page is hidden (another tab, a
/// minimised window) or left (`pagehide`: closed, reloaded, navigated away); the browser may
/// end a hidden page without another event.
fn save_when_hidden(runner: eframe::WebRunner) {
    use wasm_bindgen::closure::Closure;
    let Some(window) = web_sys::window() else {
        return;
    };
    // Saved on every change of visibility (also when the page shows again: harmless).
    let save = Closure::<dyn FnMut()>::new(move || {
        let Some(text) = runner
            .app_mut::<crate::WorkbenchApp>()
            .map(|app| app.state_text())
        else {
            return;
        };
        if let Ok(Some(storage)) = web_sys::window().map_or(Ok(None), |w| w.local_storage()) {
            let _ = storage.set_item(crate::app::STATE_KEY, &text);
        }
    });
    let f = save.as_ref().unchecked_ref();
    let _ = window.add_event_listener_with_callback("pagehide", f);
    if let Some(document) = window.document() {
        let _ = document.add_event_listener_with_callback("visibilitychange", f);
    }
    // The listeners live as long as the page.
    save.forget();
}

/// The renderer in the browser against the desktop: the scene of `cg-workbench bench` (the
/// 75 264-triangle sphere, 1024 × 768, distance 3.6, one thread as the browser has), 20 timed
/// frames after one to warm up, logged as `cg-workbench: bench {json}` with the median and the
/// covered pixels (the same count as the desktop's `bench --threads 1 --frames 20` prints).
pub fn bench() {
    use cg_core::render::bench::{self, BenchScene};
    use cg_core::render::{Framebuffer, Mesh, Renderer, Workers};
    let frames = 20;
    let Ok(mut fb) = Framebuffer::new(1024, 768) else {
        log::error!("cg-workbench: bench: no memory for the framebuffer");
        return;
    };
    let mut scene = BenchScene::new(Mesh::bench_default(), 3.6);
    let mut renderer = Renderer::new(Workers::new(1));
    let mut ms = Vec::with_capacity(frames);
    for i in 0..=frames {
        let t = crate::platform::Instant::now();
        if let Err(e) = scene.render(&mut renderer, i, &mut fb) {
            log::error!("cg-workbench: bench: {e:?}");
            return;
        }
        if i > 0 {
            ms.push(t.elapsed().as_secs_f64() * 1e3);
        }
    }
    ms.sort_by(f64::total_cmp);
    let covered = bench::covered_pixels(&fb, glam::Vec3::new(0.2, 0.2, 0.25));
    log::info!(
        "cg-workbench: bench {}",
        serde_json::json!({
            "p50_ms": ms[ms.len() / 2],
            "min_ms": ms[0],
            "frames": frames,
            "triangles": scene.triangles(),
            "covered_pixels": covered,
            "threads": 1,
        })
    );
}
